# moisture.gp - measured X/X0 (fluid-mass based) against nominal X/X0 for every case, single
# cells left, tissues right, with the y = x line (how much water each reading keeps).
# Plots datadir/<name>.dat (validation/figures/sweep_figures.cpp): block 0 the series table
# (one case a row; panel 1 single cells, 2 tissues; style: its place in the panel), then per
# case its states (x_nominal, x_measured).
#   gnuplot -e "datadir='D'; outdir='O'; rep='reports'; name='fig_measured_moisture'" moisture.gp
reset
load rep.'/common.gp'
if (!embedded) { eval pngterm; set output outdir.'/'.name.'.png' }
F = datadir.'/'.name.'.dat'
B = 0; eval readseries
PAL = "#1f77b4 #d62728 #2ca02c #ff7f0e #9467bd #8c564b #e377c2 #17becf #bcbd22 #000000"
PTS = "7 5 9 11 13 6 4 8 10 12"

set multiplot title "Measured against nominal moisture: each case's X/X0 from its fluid mass" font ",19"
set xrange [-0.02:1.03]; set yrange [-0.02:1.03]
set xtics 0, 0.2, 1; set ytics 0, 0.2, 1
set xlabel 'nominal X/X0 (dryness state asked for)'
set ylabel 'measured X/X0 (fluid mass / fresh fluid mass)'
do for [p = 1:2] {
    set lmargin at screen (p == 1 ? 0.06 : 0.555)
    set rmargin at screen (p == 1 ? 0.32 : 0.815)
    set key at screen (p == 1 ? 0.33 : 0.825), 0.88 left top vertical Left reverse font ",11" spacing 0.95 samplen 2
    set tmargin at screen 0.88; set bmargin at screen 0.10
    set title (p == 1 ? 'single cells' : 'tissues') font ",16"
    cmd = 'plot x with lines lc rgb "#999999" dt 2 lw 1.5 title "y = x"'
    n = 0
    do for [i = 1:NS] {
        if (nthi(SP, i) == p) {
            n = n + 1; j = nthi(SS, i)
            cmd = cmd.sprintf(', F index %d using (column("x_nominal")):(column("x_measured")) with linespoints lc rgb "%s" pt %d ps %.2f lw 1.8 title "%s"', \
                  nthi(SB, i), word(PAL, (j - 1) % 10 + 1), int(word(PTS, ((j - 1) / 10) % 10 + 1)), 1.3*PS, nth(ST, i))
        }
    }
    if (n == 0) { set label 1 'no '.(p == 1 ? 'single_cell' : 'tissue').' cases' at graph 0.5, 0.5 center } else { unset label 1 }
    eval cmd
}
unset multiplot
if (!embedded) { unset output }
