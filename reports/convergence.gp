# convergence.gp - error against resolution (accuracy_cost.csv, resolution ladder only):
# |error| of A/A0, of the mean cell area itself (relative) and of the equilibrium pressure at the driest state against wall
# particles a hexagon side, log-log, one colour per case; the reference (finest) run has
# error 0 and is not drawn. Observed orders: accuracy_orders.csv (summary.md).
#   gnuplot -e "datadir='D'; outdir='O'; rep='reports'" convergence.gp   -> fig_accuracy_convergence.png
reset
load rep.'/common.gp'
if (!embedded) { eval pngterm; set output outdir.'/fig_accuracy_convergence.png' }
ac = datadir.'/accuracy_cost.csv'
pos(v) = v > 0 ? v : NaN
PAL = "#d62728 #1f77b4 #2ca02c #ff7f0e #9467bd #8c564b"
cases = lst(ac, 'ladder=resolution', 'case', '')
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
    cmd = 'plot'; sep = ' '; j = 0
    do for [c in cases] {
        j = j + 1; lc = word(PAL, (j - 1) % 6 + 1)
        cmd = cmd.sep.sprintf('"%s" using (column("resolution")):(pos(abs(column("%s")))) with linespoints pt 7 ps %.2f lw 2.5 lc rgb "%s" title "%s"', sel(ac, 'ladder=resolution;reference!=1;case='.c, '-v sortby=resolution'), e, 1.6*PS, lc, c)
        sep = ', '
    }
    eval cmd
}
unset multiplot
if (!embedded) { unset output }
