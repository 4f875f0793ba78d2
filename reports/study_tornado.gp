# study_tornado.gp - a study's sensitivities: the normalised elasticity (dy/y)/(dp/p) of A/A0
# (left) and P/P0 (right) at the driest state to each varied parameter, largest on top, for one
# material (one bar per parameter and porosity level). Plots datadir/<name>.dat
# (validation/study/figures.cpp): block 0 the plot title, block 1 the panels (output, bars, x
# limit), blocks 2 and 3 the bars in order (label, elasticity).
#   gnuplot -e "datadir='D'; outdir='O'; rep='reports'; name='fig_study_tornado_apple'" study_tornado.gp
reset
load rep.'/common.gp'
if (!embedded) { eval pngterm; set output outdir.'/'.name.'.png' }
F = datadir.'/'.name.'.dat'
B = 0; C = 'title'; eval readcol; figtitle = nth(CL, 1)
B = 1; C = 'output'; eval readcol; POUT = CL
C = 'bars'; eval readcol; PBARS = CL
C = 'limit'; eval readcol; PLIM = CL
set multiplot layout 1, 2 title figtitle font ",18"
set style fill solid 0.7 border lc rgb "#333333"
set grid xtics lc rgb "#dddddd"
set xzeroaxis
set yzeroaxis lt -1
do for [c = 1:2] {
    n = nthi(PBARS, c)
    set title nth(POUT, c).' elasticity'
    set xlabel '(dy/y) / (dp/p)'
    set yrange [-n - 0.5:0.5]
    set ytics () font ",12"
    if (n > 0) {
        m = nth(PLIM, c) + 0
        set xrange [-m:m]
        set format x "%.2g"
        plot F index (c + 1) using (column("elasticity") / 2):(-$0):(abs(column("elasticity")) / 2):(0.35):ytic(strcol("label")) \
             with boxxyerror lc rgb (c == 1 ? "#1f77b4" : "#d62728") notitle
    } else {
        set label 1 'no varied parameter' at graph 0.5, 0.5 center
        plot 0 notitle
        unset label 1
    }
}
unset multiplot
