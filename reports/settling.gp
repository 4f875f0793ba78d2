# settling.gp - where each dried tissue state's steps go: steps the state took (x) against the
# step from which its mean cell area stayed within 1e-3 of its end value (y), log-log, one
# point per state at equilibrium (filled: prescribed moisture, open: turgor-controlled), apple
# and grape, with y = x (every step needed) and y = x/10. Points far below y = x spent their
# steps meeting the equilibrium criteria after the area had settled; 1e3 on y: settled within
# the first samples. Plots datadir/<name>.dat (validation/settling.cpp): block 0 the series
# table (panel 1 apple, 2 grape; mark 1 prescribed, 2 turgor), then per series its states
# (steps, within_1e3, x_nominal).
#   gnuplot -e "datadir='D'; outdir='O'; rep='reports'; name='fig_settling'" settling.gp
reset
load rep.'/common.gp'
if (!embedded) { eval pngterm; set output outdir.'/'.name.'.png' }
F = datadir.'/'.name.'.dat'
B = 0; eval readseries
set multiplot layout 1, 2 title "Where each dried tissue state's steps go: the mean area within 1e-3 of its end value, against the steps taken" font ",16"
set logscale xy
set xrange [1e3:1e7]; set yrange [5e2:1e7]
set format x "%.0e"; set format y "%.0e"
set xlabel 'steps the state took'
set ylabel 'step from which A/A0 stays within 1e-3 of its end'
set grid lc rgb "#e5e5e5"
set key top left font ",11" opaque box lc rgb "#cccccc"
do for [p = 1:2] {
    set title (p == 1 ? 'apple tissues' : 'grape tissues') font ",14"
    cmd = 'plot x with lines lc rgb "#555555" dt 2 lw 1.5 title "every step needed (y = x)", x/10 with lines lc rgb "#aaaaaa" dt 3 lw 1.5 title "y = x/10"'
    do for [i = 1:NS] {
        if (nthi(SP, i) == p) {
            cmd = cmd.sprintf(', F index %d using (column("steps")):(column("within_1e3")):(column("x_nominal")) with points pt %d ps %.2f lw 2 lc palette title "%s (colour: X/X0)"', nthi(SB, i), nthi(SM, i) == 1 ? 7 : 6, 1.4*PS, nth(ST, i))
        }
    }
    set palette defined (0 "#d62728", 0.5 "#ff7f0e", 1 "#1f77b4")
    set cbrange [0:1]; set cblabel 'X/X0'
    eval cmd
}
unset multiplot
if (!embedded) { unset output }
