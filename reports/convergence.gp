# convergence.gp - error against resolution (the resolution ladder of the accuracy study):
# |error| of A/A0, of the mean cell area itself (relative) and of the equilibrium pressure at the
# driest state against wall particles a hexagon side, log-log, one colour per case; the
# reference (finest) run has error 0 and is left out. Observed orders: accuracy_orders.csv.
# Plots datadir/<name>.dat (validation/accuracy/accuracy_figures.cpp): block 0 the series table
# (one case a row), then per case resolution, |error_A|, |error_area_um2|, |error_pressure|.
#   gnuplot -e "datadir='D'; outdir='O'; rep='reports'; name='fig_accuracy_convergence'" convergence.gp
reset
load rep.'/common.gp'
if (!embedded) { eval pngterm; set output outdir.'/'.name.'.png' }
F = datadir.'/'.name.'.dat'
B = 0; eval readseries
PAL = "#d62728 #1f77b4 #2ca02c #ff7f0e #9467bd #8c564b"
set multiplot layout 1,3 title "Convergence with resolution (error against the finest run of each ladder, driest state)" font ",19"
set logscale xy
set xlabel 'wall particles a hexagon side'
set xtics (4, 6, 8, 12, 16, 24)
set grid xtics ytics mytics lc rgb "#e5e5e5"
set key bottom left font ",12" opaque box lc rgb "#cccccc"
do for [p = 1:3] {
    e = word("error_A error_area_um2 error_pressure", p)
    set title word("A/A0 mean_cell_area_(um^2,_relative) equilibrium_pressure_(relative)", p) font ",15"
    set ylabel '|'.e.'|'
    cmd = 'plot'; sep = ' '
    do for [i = 1:NS] {
        lc = word(PAL, (nthi(SS, i) - 1) % 6 + 1)
        cmd = cmd.sep.sprintf('F index %d using (column("resolution")):(column("%s")) with linespoints pt 7 ps %.2f lw 2.5 lc rgb "%s" title "%s"', nthi(SB, i), e, 1.6*PS, lc, nth(ST, i))
        sep = ', '
    }
    if (NS == 0) { cmd = 'plot NaN notitle' }
    eval cmd
}
unset multiplot
if (!embedded) { unset output }
