# table.awk - turn a CSV table (or plain text) into gnuplot commands drawing paginated
# monospace pages with labels (one label per text line). Output is a gnuplot script for
# the terminal already set (validation.pdf). mawk compatible.
#
#   -v title='Checks'                  page heading ("(page i/n)" is appended)
#   -v cols='id,check,subject'         columns to show, in order
#   -v widths='8,50,24r'               column widths in characters ("r": right aligned);
#                                      longer text wraps at spaces (or is cut) onto more lines
#   -v extra='reason'                  optional column printed on an indented line below the row
#   -v colour='verdict'                optional column: FAIL red, PASS black, other grey
#   -v summary=1                       count the values of the colour column on page 1
#   -v mode=text                       input is plain text: line 1 = heading, the rest verbatim
#                                      (wrapped at the page width)
#   -v lpp=52                          text lines per page (for font 13 on the 13.3 x 8.3 in page)
#   -v fs=13                           monospace font size
# The last output line is "# pages N" (the number of pages drawn). In text mode a line ending
# in " FAIL" is drawn red.
function trim(s) { gsub(/^[ \t\r]+|[ \t\r]+$/, "", s); return s }
function q(s) { gsub(/'/, "''", s); return "'" s "'" }
function rep(c, n,   s) { s = ""; while (n-- > 0) s = s c; return s }
function pad(s, w, right) { if (length(s) > w) s = substr(s, 1, w); return right ? rep(" ", w - length(s)) s : s rep(" ", w - length(s)) }
# wrap s to width w into W[1..n]; returns n
function wrap(s, w,   n, cut, i) {
    n = 0; s = trim(s)
    if (s == "") { W[1] = ""; return 1 }
    while (length(s) > w) {
        cut = 0
        for (i = w + 1; i > w / 2; i--) if (substr(s, i, 1) == " ") { cut = i; break }
        if (cut) { W[++n] = substr(s, 1, cut - 1); s = trim(substr(s, cut + 1)) }
        else { W[++n] = substr(s, 1, w); s = substr(s, w + 1) }
    }
    W[++n] = s
    return n
}
function addline(txt, col) { L[++nl] = txt; LC[nl] = col }
function endrow() { R[++nr] = nl }            # rows end after line nl (rows never split)
BEGIN {
    FS = ","; nl = 0; nr = 0; width = int(170 * 13 / (fs ? fs : 13))
    if (lpp == 0) lpp = 52
    if (mode != "text") {
        nc = split(cols, C, ","); split(widths, Wd, ",")
        hdr = ""; rule = ""
        for (i = 1; i <= nc; i++) {
            right[i] = (Wd[i] ~ /r$/); w[i] = Wd[i] + 0
            hdr = hdr (i > 1 ? "  " : "") pad(C[i], w[i], right[i]); rule = rule (i > 1 ? "  " : "") rep("-", w[i])
        }
        width = length(rule)
    }
}
{ sub(/\r$/, "") }
mode == "text" {
    if (NR == 1) { title = $0; next }
    ind = match($0, /^ +/) ? RLENGTH : 0
    n = wrap($0, width - ind - 4)
    tcol = ($0 ~ / FAIL *$/) ? "#c0392b" : "#000000"     # a line ending in FAIL (a group's verdict): red
    for (i = 1; i <= n; i++) { addline(rep(" ", ind + (i > 1 ? 4 : 0)) W[i], tcol); endrow() }
    next
}
NR == 1 { for (i = 1; i <= NF; i++) H[trim($i)] = i; next }
/^[ \t]*$/ { next }
{
    for (i = 1; i <= NF; i++) $i = trim($i)
    col = "#000000"
    if (colour != "" && (colour in H)) {
        v = $(H[colour]); CNT[v]++; if (!(v in seenv)) { seenv[v] = 1; vals[++nv] = v }
        col = (v == "FAIL") ? "#c0392b" : (v == "PASS") ? "#000000" : "#777777"
    }
    maxn = 1
    for (i = 1; i <= nc; i++) {
        t = (C[i] in H) ? $(H[C[i]]) : ""
        n = wrap(t, w[i]); cell_n[i] = n
        for (k = 1; k <= n; k++) cell[i, k] = W[k]
        if (n > maxn) maxn = n
    }
    for (k = 1; k <= maxn; k++) {
        s = ""
        for (i = 1; i <= nc; i++) s = s (i > 1 ? "  " : "") pad(k <= cell_n[i] ? cell[i, k] : "", w[i], right[i])
        addline(s, col)
    }
    if (extra != "" && (extra in H) && $(H[extra]) != "") {
        n = wrap(extra ": " $(H[extra]), width - 12)
        for (k = 1; k <= n; k++) addline(pad("", 10, 0) W[k], col)
    }
    endrow()
}
END {
    sumline = ""
    if (summary && nv) {
        for (i = 1; i <= nv; i++) sumline = sumline (i > 1 ? ",  " : "") vals[i] ": " CNT[vals[i]]
        sumline = sumline "   (" nr " rows)"
    }
    body = lpp - (mode == "text" ? 0 : 2) - (sumline != "" ? 2 : 0)
    # paginate: pagestart[p] = first row index
    np = 1; used = 0; first[1] = 1; prev = 0
    for (r = 1; r <= nr; r++) {
        h = R[r] - prev; prev = R[r]
        if (used + h > body && used > 0) { np++; first[np] = r; used = 0 }
        used += h
    }
    first[np + 1] = nr + 1
    if (nr == 0) { first[1] = 1; first[2] = 1 }
    mono = "font \"DejaVu Sans Mono," (fs ? fs : 13) "\""
    dy = 0.84 / lpp
    for (p = 1; p <= np; p++) {
        print "reset"; print "set termoption noenhanced"; print "unset border; unset tics; unset key"
        print "set lmargin at screen 0; set rmargin at screen 1; set tmargin at screen 1; set bmargin at screen 0"
        print "set xrange [0:1]; set yrange [0:1]"
        print "set label 1 " q(title (np > 1 ? "   (page " p "/" np ")" : "")) " at screen 0.03, 0.955 left font \"DejaVu Sans,22\""
        y = 0.90; id = 10
        if (p == 1 && sumline != "") { print "set label " id++ " " q(sumline) " at screen 0.03, " y " left " mono; y -= 2 * dy }
        if (mode != "text") {
            print "set label " id++ " " q(hdr) " at screen 0.03, " y " left " mono; y -= dy
            print "set label " id++ " " q(rule) " at screen 0.03, " y " left " mono; y -= dy
        }
        if (nr == 0) print "set label " id++ " '(no rows)' at screen 0.03, " y " left " mono
        lo = (first[p] == 1) ? 1 : R[first[p] - 1] + 1
        hi = (first[p + 1] - 1 >= 1) ? R[first[p + 1] - 1] : 0
        for (k = lo; k <= hi; k++) {
            print "set label " id++ " " q(L[k]) " at screen 0.03, " y " left " mono " tc rgb \"" LC[k] "\""
            y -= dy
        }
        print "plot -1 notitle"
    }
    print "# pages " np                      # make_report.sh numbers the pages from this line
}
