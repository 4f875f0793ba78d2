# study_ensemble.gp - a study's ensemble curves: mean A/A0, porosity/porosity0 and pore A/A0
# against the mean MEASURED X/X0, one line per porosity level with its 95 % confidence band
# (Student t over the level's random layouts), for one material and resolution.
# Plots datadir/<name>.dat (validation/study/figures.cpp): block 0 the plot title, block 1 the series table (panel 1
# A/A0, 2 porosity, 3 pore area; one row per level with values), then per series x, mean, lo, hi.
#   gnuplot -e "datadir='D'; outdir='O'; rep='reports'; name='fig_study_ensemble_apple_k6'" study_ensemble.gp
reset
load rep.'/common.gp'
if (!embedded) { eval pngterm; set output outdir.'/'.name.'.png' }
F = datadir.'/'.name.'.dat'
B = 0; C = 'title'; eval readcol; figtitle = nth(CL, 1)
B = 1; eval readseries
LCOL = "#000000 #1f77b4 #2ca02c #ff7f0e #d62728 #9467bd #8c564b #e377c2"
lcol(i) = word(LCOL, (i - 1) % 8 + 1)
set multiplot layout 1, 3 title figtitle font ",18"
set xrange [*:1.01]
set format x "%.2f"
set xtics rotate by -30
set xlabel 'X/X0 measured (ensemble mean)'
set key left top font ",12" opaque box lc rgb "#cccccc"
set style fill transparent solid 0.18 noborder
do for [p = 1:3] {
    set ylabel word("A/A0 porosity/porosity0 pore_A/A0", p)
    set title word("cell_area porosity pore_area", p)
    cmd = 'plot 1 lc rgb "#bbbbbb" dt 3 notitle'
    do for [i = 1:NS] {
        if (nthi(SP, i) == p) {
            b = nthi(SB, i); c = lcol(nthi(SS, i))
            cmd = cmd.sprintf(', F index %d using (column("x")):(column("lo")):(column("hi")) with filledcurves lc rgb "%s" notitle', b, c)
            cmd = cmd.sprintf(', F index %d using (column("x")):(column("mean")) with linespoints lc rgb "%s" pt 7 ps %.2f lw 2 title "%s"', b, c, PS, nth(ST, i))
        }
    }
    eval cmd
}
unset multiplot
