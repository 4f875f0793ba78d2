# verdicts.gp - the verdict matrix: datadir/<name>.dat (case,group,verdict, one row per cell,
# validation/report_data.cpp verdict_matrix_csv):
# one row per case, one column per check group, each cell coloured by its verdict.
#   gnuplot -e "datadir='D'; outdir='O'; rep='reports'; name='fig_verdict_matrix'" verdicts.gp     -> fig_verdict_matrix.png
reset
load rep.'/common.gp'
if (!embedded) { eval pngterm; set output outdir.'/'.name.'.png' }
vm = datadir.'/'.name.'.dat'
# The case and group names in order of first appearance (names hold no spaces).
addw(L, w) = strstrt(' '.L.' ', ' '.w.' ') ? L : (L eq '' ? w : L.' '.w)
CASES = ''; GROUPS = ''
set xrange [-1:1]; set yrange [-1:1]
set table $unused
plot vm using (CASES = addw(CASES, strcol("case")), GROUPS = addw(GROUPS, strcol("group")), 0):(0) with points
unset table
nc = words(CASES); ng = words(GROUPS)
vcolour(v) = v eq "PASS" ? 0x2ca02c : (v eq "FAIL" ? 0xd62728 : (v eq "INCONCLUSIVE" ? 0xf0b428 : 0xc8c8c8))
set title "Verdict matrix: case by check group (the worst verdict of the group's checks on the case)" font ",17"
set xrange [0.5:ng + 0.5]
set yrange [nc + 0.5:0.5]
set xtics () rotate by 35 right font ",11" nomirror scale 0
yfont = nc > 30 ? ",8" : ",11"
set ytics () font yfont nomirror scale 0
do for [i = 1:ng] { set xtics add (word(GROUPS, i) i) }
do for [i = 1:nc] { set ytics add (word(CASES, i) i) }
unset grid
set bmargin 11
set lmargin 34
set key outside top right font ",12"
set style fill solid 1.0 border lc rgb "#ffffff"
plot vm using (widx(GROUPS, strcol("group"), 1)):(widx(CASES, strcol("case"), 1)):(0.5):(0.5):(vcolour(strcol("verdict"))) \
        with boxxyerror lc rgb variable notitle, \
     NaN with boxes lc rgb "#2ca02c" title "PASS", NaN with boxes lc rgb "#d62728" title "FAIL", \
     NaN with boxes lc rgb "#f0b428" title "INCONCLUSIVE", NaN with boxes lc rgb "#c8c8c8" title "NOT APPLICABLE"
if (!embedded) { unset output }
