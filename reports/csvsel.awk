# csvsel.awk - filter a CSV file (header row, comma separated) by column name.
# Used by the report scripts inside gnuplot's  plot "< awk -f csvsel.awk ..."  and system().
# mawk compatible (no gawk extensions).
#
#   -v where='col=v1|v2;col!=v;col~regex'  conditions, all must hold (values trimmed)
#   -v need='c1,c2'    drop rows where any of these is empty, nan, -nan or inf
#   -v best=1          keep only the best resolution (paper > quick > coarse > other)
#                      per (material,scene,variant) among rows passing `where`
#   -v dedup='c1,c2'   keep only the first row per distinct tuple of these columns
#   -v sortby=col      output rows sorted numerically by this column (header stays first)
#   -v uniq='c1,c2'    instead of rows, print the distinct tuples "v1:v2" (sorted,
#                      space separated, one line); prints nothing if there are none
#   -v count=1         instead of rows, print the number of matching rows
#   -v cols='c1,c2' -v fmt='%s: %s'   instead of rows, printf these columns (up to 4) per row
function trim(s) { gsub(/^[ \t\r]+|[ \t\r]+$/, "", s); return s }
function rank(r) { return r == "paper" ? 3 : (r == "quick" ? 2 : (r == "coarse" ? 1 : 0)) }
function bad(v) { v = tolower(trim(v)); return v == "" || v ~ /nan/ || v ~ /inf/ }
function splitrow(line,   n, i) {
    n = split(line, F, ",")
    for (i = 1; i <= n; i++) F[i] = trim(F[i])
    return n
}
function ok(   i, c, op, p, col, val, k, alts, m, hit) {
    for (i = 1; i <= nc; i++) {
        c = cond[i]
        if ((p = index(c, "!=")) > 0) { op = "!="; col = substr(c, 1, p - 1); val = substr(c, p + 2) }
        else if ((p = index(c, "~")) > 0) { op = "~"; col = substr(c, 1, p - 1); val = substr(c, p + 1) }
        else { p = index(c, "="); op = "="; col = substr(c, 1, p - 1); val = substr(c, p + 1) }
        if (!(col in H)) return 0
        k = F[H[col]]
        if (op == "~") { if (k !~ val) return 0; continue }
        m = split(val, alts, "|"); hit = 0
        for (p = 1; p <= m; p++) if (k == alts[p]) hit = 1
        if (op == "=" && !hit) return 0
        if (op == "!=" && hit) return 0
    }
    for (i = 1; i <= nn; i++) if (!(needc[i] in H) || bad(F[H[needc[i]]])) return 0
    return 1
}
function key(list, n,   i, s) {
    s = ""
    for (i = 1; i <= n; i++) s = s (i > 1 ? ":" : "") ((list[i] in H) ? F[H[list[i]]] : "")
    return s
}
function readheader(line,   n, i) {
    n = splitrow(line)
    for (i = 1; i <= n; i++) H[F[i]] = i
    return n
}
BEGIN {
    nc = (where == "") ? 0 : split(where, cond, ";")
    nn = (need == "") ? 0 : split(need, needc, ",")
    nd = (dedup == "") ? 0 : split(dedup, dedupc, ",")
    nu = (uniq == "") ? 0 : split(uniq, uniqc, ",")
    gk[1] = "material"; gk[2] = "scene"; gk[3] = "variant"
    if (best && ARGC > 1) {            # first pass: best resolution per group
        first = 1
        while ((getline line < ARGV[1]) > 0) {
            sub(/\r$/, "", line)
            if (line ~ /^[ \t]*$/) continue
            if (first) { readheader(line); first = 0; continue }
            splitrow(line)
            if (!ok()) continue
            g = key(gk, 3); r = rank(F[H["resolution"]])
            if (!(g in B) || r > B[g]) B[g] = r
        }
        close(ARGV[1])
    }
    nrow = 0; nout = 0
}
{ sub(/\r$/, "") }
/^[ \t]*$/ { next }
FNR == 1 {
    header = $0; readheader($0)
    if (sortby != "" && (sortby in H) && !nu && !count && cols == "") sortcmd = "sort -t, -g -k" H[sortby] "," H[sortby]
    if (!nu && !count && cols == "") { print header; fflush() }
    next
}
{
    splitrow($0)
    if (!ok()) next
    if (best && rank(F[H["resolution"]]) != B[key(gk, 3)]) next
    if (nd) { d = key(dedupc, nd); if (d in seen) next; seen[d] = 1 }
    nrow++
    if (nu) { u = key(uniqc, nu); if (!(u in U)) { U[u] = 1; ulist[++nout] = u } ; next }
    if (count) next
    if (cols != "") { ncol = split(cols, cc, ","); for (i = 1; i <= 4; i++) cv[i] = (i <= ncol && (cc[i] in H)) ? F[H[cc[i]]] : ""
                      printf fmt "\n", cv[1], cv[2], cv[3], cv[4]; next }
    if (sortcmd != "") print $0 | sortcmd; else print $0
}
END {
    if (count) { print nrow; exit }
    if (nu) {
        for (i = 2; i <= nout; i++) {    # insertion sort (mawk has no asort)
            v = ulist[i]
            for (j = i - 1; j >= 1 && ulist[j] > v; j--) ulist[j + 1] = ulist[j]
            ulist[j + 1] = v
        }
        s = ""
        for (i = 1; i <= nout; i++) s = s (i > 1 ? " " : "") ulist[i]
        if (nout) print s
        exit
    }
    if (sortcmd != "") close(sortcmd)
}
