# stability.gp - the stability map (stability_map.csv): for every tissue sweep, the lowest
# X/X0 reached in order with equilibrium and no instability (bar), the lowest state the case
# lists (open marker) and the paper's limit 0.3 (dashed). Lower is better.
#   gnuplot -e "datadir='D'; outdir='O'; rep='reports'" stability.gp     -> fig_stability_map.png
reset
load rep.'/common.gp'
if (!embedded) { eval pngterm; set output outdir.'/fig_stability_map.png' }
sm = datadir.'/stability_map.csv'
n = cnt(sm, '', '')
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
plot sel(sm, '', '') using ($0):(column("lowest_reached")):(strcol("material") eq "grape" ? 0x6c3483 : 0xc0392b):xtic(sprintf("%s (%s)", strcol("case"), strcol("source_profile"))) with boxes lc rgb variable title "lowest reached (red apple, purple grape)", \
     '' using ($0):(column("lowest_listed")) with points pt 6 ps 2.2*PS lw 2 lc rgb "#000000" title "lowest state listed"
if (!embedded) { unset output }
