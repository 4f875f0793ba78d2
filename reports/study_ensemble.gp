# study_ensemble.gp - a study's ensemble curves: mean A/A0, porosity/porosity0 and pore A/A0
# against the mean MEASURED X/X0, one line per porosity level with its 95 % confidence band
# (Student t over the level's random layouts), for one material and resolution.
#   gnuplot -e "datadir='D'; outdir='O'; rep='reports'; mat='apple'; res='6'" study_ensemble.gp
#   -> O/fig_study_ensemble_<mat>_k<res>.png   (datadir holds ensemble.csv from drycell-study)
reset
load rep.'/common.gp'
if (!embedded) { eval pngterm; set output sprintf('%s/fig_study_ensemble_%s_k%s.png', outdir, mat, res) }
f = datadir.'/ensemble.csv'
levels = lst(f, sprintf('material=%s;resolution=%s', mat, res), 'level', '')
LCOL = "#000000 #1f77b4 #2ca02c #ff7f0e #d62728 #9467bd #8c564b #e377c2"
lcol(i) = word(LCOL, (i - 1) % 8 + 1)
set multiplot layout 1, 3 title sprintf("Study ensemble: %s, %s wall particles a side (mean and 95 %% band over layouts)", mat, res) font ",18"
set xrange [*:1.01]
set format x "%.2f"
set xtics rotate by -30
set xlabel 'X/X0 measured (ensemble mean)'
set key left top font ",12" opaque box lc rgb "#cccccc"
set style fill transparent solid 0.18 noborder
do for [c = 1:3] {
    col = word("A porosity_norm pore_A_norm", c)
    set ylabel word("A/A0 porosity/porosity0 pore_A/A0", c)
    set title word("cell_area porosity pore_area", c)
    cmd = 'plot 1 lc rgb "#bbbbbb" dt 3 notitle'
    i = 0
    do for [l in levels] {
        i = i + 1
        w = sprintf('material=%s;resolution=%s;level=%s', mat, res, l)
        if (cnt(f, w, '-v need=x_measured_mean,'.col.'_mean') == 0) { continue }
        s = sel(f, w, '-v need=x_measured_mean,'.col.'_mean')
        cmd = cmd.sprintf(', "%s" using (column("x_measured_mean")):(column("%s_lo")):(column("%s_hi")) with filledcurves lc rgb "%s" notitle', s, col, col, lcol(i))
        cmd = cmd.sprintf(', "%s" using (column("x_measured_mean")):(column("%s_mean")) with linespoints lc rgb "%s" pt 7 ps %.2f lw 2 title "%s"', s, col, lcol(i), PS, l)
    }
    eval cmd
}
unset multiplot
