# ring.awk - walls of an extended-XYZ snapshot as closed polylines in micrometres.
# Input: line 1 count, line 2 header, then "kind x y z cell ..." (kind W or F). Wall particles
# of a cell are consecutive and in ring order; each ring is closed by repeating its first
# point and ended by a blank line (gnuplot breaks the line there).
# -v what=walls (default) | fluid (print "x y cell pressure" of the fluid particles)
function close_ring() { if (n > 0) { print fx, fy; print "" } ; n = 0 }
NR <= 2 { next }
what == "fluid" { if ($1 == "F") print $2 * 1e6, $3 * 1e6, $5, $8; next }
$1 == "W" {
    if (n > 0 && $5 != cell) close_ring()
    x = $2 * 1e6; y = $3 * 1e6
    if (n == 0) { fx = x; fy = y; cell = $5 }
    print x, y; n++
    next
}
{ close_ring() }
END { close_ring() }
