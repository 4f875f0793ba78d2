# study_tornado.gp - a study's sensitivities: the normalised elasticity (dy/y)/(dp/p) of A/A0
# (left) and P/P0 (right) at the driest state to each varied parameter, largest on top, for one
# material (one bar per parameter and porosity level).
#   gnuplot -e "datadir='D'; outdir='O'; rep='reports'; mat='apple'" study_tornado.gp
#   -> O/fig_study_tornado_<mat>.png   (datadir holds sensitivity.csv from drycell-study)
reset
load rep.'/common.gp'
if (!embedded) { eval pngterm; set output sprintf('%s/fig_study_tornado_%s.png', outdir, mat) }
f = datadir.'/sensitivity.csv'
set multiplot layout 1, 2 title sprintf("Sensitivity at the driest state: %s", mat) font ",18"
set style fill solid 0.7 border lc rgb "#333333"
set grid xtics lc rgb "#dddddd"
set xzeroaxis
set yzeroaxis lt -1
do for [c = 1:2] {
    out = word("A/A0 P/P0", c)
    n = cnt(f, sprintf('material=%s;output=%s', mat, out), '-v need=elasticity')
    set title out.' elasticity'
    set xlabel '(dy/y) / (dp/p)'
    set yrange [-n - 0.5:0.5]
    set ytics () font ",12"
    if (n > 0) {
        s = sel(f, sprintf('material=%s;output=%s', mat, out), '-v need=elasticity')
        stats s using (abs(column("elasticity"))) nooutput
        m = STATS_max > 0 ? 1.2 * STATS_max : 1
        set xrange [-m:m]
        set format x "%.2g"
        plot s using (column("elasticity") / 2):(-$0):(abs(column("elasticity")) / 2):(0.35):ytic(sprintf("%s (%s)", strcol("parameter"), strcol("level"))) \
             with boxxyerror lc rgb (c == 1 ? "#1f77b4" : "#d62728") notitle
    } else {
        set label 1 'no varied parameter' at graph 0.5, 0.5 center
        plot 0 notitle
        unset label 1
    }
}
unset multiplot
