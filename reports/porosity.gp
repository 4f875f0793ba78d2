# porosity.gp - paper Fig. 12: normalised porosity (top) and normalised mean pore area (bottom)
# against measured X/X0 for each porous tissue variant, apple left, grape right.
# Plots datadir/<name>.dat (validation/figures/sweep_figures.cpp): block 0 the panels (1 apple
# and 2 grape porosity, 3 apple and 4 grape pore area; note: the literature's stated
# directions), block 1 the series table (best resolution per variant, states with a value only),
# then per series x_measured, value.
#   gnuplot -e "datadir='D'; outdir='O'; rep='reports'; name='fig12_porosity'" porosity.gp
reset
load rep.'/common.gp'
if (!embedded) { eval pngterm; set output outdir.'/'.name.'.png' }
F = datadir.'/'.name.'.dat'
B = 0; C = 'material'; eval readcol; PMAT = CL
C = 'note'; eval readcol; PNOTE = CL
B = 1; eval readseries

set multiplot title "Porosity during drying (porous tissues; paper Fig. 12)" font ",19"
set xrange [-0.02:1.03]; set xtics 0, 0.2, 1; set mxtics 2
set offsets 0, 0, graph 0.06, graph 0.06
set key left top font ",13" samplen 3 reverse Left opaque box lc rgb "#cccccc"
do for [p = 1:4] {
    m = nth(PMAT, p)
    top = p <= 2
    set lmargin at screen ((p - 1) % 2 == 0 ? 0.08 : 0.57)
    set rmargin at screen ((p - 1) % 2 == 0 ? 0.45 : 0.94)
    set tmargin at screen (top ? 0.87 : 0.40)
    set bmargin at screen (top ? 0.57 : 0.09)
    set ylabel (top ? 'porosity / fresh porosity' : 'mean pore area / fresh') offset 1, 0
    set xlabel (top ? '' : 'measured X/X0  (fluid mass / fresh fluid mass)')
    note = nl(nth(PNOTE, p))
    set title sprintf("%s - %s", m, (top ? 'normalised porosity' : 'normalised pore area')) font ",15"
    # stated experimental directions (literature_trends.csv), under the panel's x axis
    if (note ne '') { set label 2 note at graph 0.5, graph -0.16 center font ",12" tc rgb "#444444" } else { unset label 2 }
    cmd = 'plot 1 ls 100 notitle'
    n = 0
    do for [i = 1:NS] {
        if (nthi(SP, i) == p) {
            n = n + 1; s = nthi(SS, i)
            cmd = cmd.sprintf(', F index %d using (column("x_measured")):(column("value")) with linespoints lc rgb "%s" pt %d ps %.2f lw 2.2 title "%s"', \
                  nthi(SB, i), vcol(s), vpt(s), 1.6*PS, nth(ST, i))
        }
    }
    if (n == 0) { set label 1 'no porous '.m.' tissue rows' at graph 0.5, 0.5 center font ",16" } else { unset label 1 }
    eval cmd
}
unset multiplot
if (!embedded) { unset output }
