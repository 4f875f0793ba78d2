# stability.gp - the stability map: for every tissue sweep, the lowest X/X0 reached in order
# with equilibrium and no instability (bar), the lowest state the case lists (open marker) and
# the paper's limit 0.3 (dashed). Lower is better. Plots datadir/<name>.dat
# (validation/figures/stability_figure.cpp: one row per sweep, the sweeps already chosen).
#   gnuplot -e "datadir='D'; outdir='O'; rep='reports'; name='fig_stability_map'" stability.gp
reset
load rep.'/common.gp'
if (!embedded) { eval pngterm; set output outdir.'/'.name.'.png' }
F = datadir.'/'.name.'.dat'
stats F using (column("lowest_reached")) nooutput
n = STATS_records
set title "Stability map: lowest X/X0 reached with equilibrium and no instability (paper's tissues: 0.3)" font ",17"
set yrange [0:1.05]
set ylabel 'X/X0 reached'
set xrange [-0.6:n - 0.4]
set xtics rotate by -40 left font ",11" nomirror
set grid ytics lc rgb "#e5e5e5"
set boxwidth 0.7
set style fill solid 0.75 border lc rgb "#333333"
set key top right font ",12" opaque box lc rgb "#cccccc"
set arrow from graph 0, first 0.3 to graph 1, first 0.3 nohead dt 2 lw 2.5 lc rgb "#444444" front
set label "paper: 0.3" at graph 0.01, first 0.33 font ",12" tc rgb "#444444"
set bmargin 10
plot F using ($0):(column("lowest_reached")):(column("style") == 2 ? 0x6c3483 : 0xc0392b):xtic(strcol("label")) with boxes lc rgb variable title "lowest reached (red apple, purple grape)", \
     '' using ($0):(column("lowest_listed")) with points pt 6 ps 2.2*PS lw 2 lc rgb "#000000" title "lowest state listed"
if (!embedded) { unset output }
