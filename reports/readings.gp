# readings.gp - the two drying readings side by side (issue 13): A/A0 against the measured X/X0 of
# the single cells and dense tissues, turgor-controlled (open markers, dashed) and prescribed moisture
# (filled, solid), with the literature's A/A0 points; apple left, grape right.
# Data: datadir/<name>.dat (fig_readings.dat), written by the validation (validation/readings.cpp): five blocks per material
# (single cell turgor, single cell prescribed, tissue turgor, tissue prescribed, literature), each
# headed by its title. This script only plots.
#   gnuplot -e "datadir='D'; outdir='O'; rep='reports'; name='fig_readings'" readings.gp      -> fig_readings.png
reset
load rep.'/common.gp'
if (!embedded) { eval pngterm; set output outdir.'/'.name.'.png' }
f = datadir.'/'.name.'.dat'

set multiplot layout 1,2 title "Two drying readings on measured moisture: cell area A/A0 against the X/X0 the cells hold" font ",19"
set xrange [-0.02:1.03]; set yrange [0:1.1]
set xtics 0, 0.2, 1; set ytics 0, 0.2, 1.2
set xlabel 'measured X/X0 (fluid mass / fresh fluid mass)'
set ylabel 'A/A0'
set key left top font ",12" spacing 1.1 samplen 2.5
do for [m = 0:1] {
    set title (m == 0 ? 'apple' : 'grape') font ",16"
    b = 5 * m
    plot x with lines lc rgb "#bbbbbb" dt 3 lw 1 title 'A/A0 = X/X0', \
         f index b + 0 using 2:3 with linespoints lc rgb "#1f77b4" dt 2 pt 6 ps 1.6*PS lw 2 title columnheader(1), \
         f index b + 1 using 2:3 with linespoints lc rgb "#1f77b4" dt 1 pt 7 ps 1.6*PS lw 2 title columnheader(1), \
         f index b + 2 using 2:3 with linespoints lc rgb "#d62728" dt 2 pt 4 ps 1.6*PS lw 2 title columnheader(1), \
         f index b + 3 using 2:3 with linespoints lc rgb "#d62728" dt 1 pt 5 ps 1.6*PS lw 2 title columnheader(1), \
         f index b + 4 using 2:3 with points lc rgb "#000000" pt 12 ps 3*PS lw 3 title columnheader(1)
}
unset multiplot
if (!embedded) { unset output }
