# porosity.gp - paper Fig. 12: normalised porosity (top) and normalised mean pore area (bottom)
# against X/X0 for each porous tissue variant, apple left, grape right. Best resolution per
# variant as in metrics.gp; rows whose value is nan are left out.
#   gnuplot -e "datadir='D'; outdir='O'; rep='reports'" porosity.gp      -> fig12_porosity.png
reset
load rep.'/common.gp'
if (!embedded) { eval pngterm; set output outdir.'/fig12_porosity.png' }
sw = datadir.'/sweeps.csv'
lt = datadir.'/literature_trends.csv'
have_lt = exists_file(lt)

set multiplot title "Porosity during drying (porous tissues; paper Fig. 12)" font ",19"
set xrange [-0.02:1.03]; set xtics 0, 0.2, 1; set mxtics 2
set offsets 0, 0, graph 0.06, graph 0.06
set key left top font ",13" samplen 3 reverse Left opaque box lc rgb "#cccccc"
do for [p = 1:4] {
    m = (p - 1) % 2 == 0 ? 'apple' : 'grape'
    top = p <= 2
    col = top ? 'porosity_norm' : 'pore_A_norm'
    set lmargin at screen ((p - 1) % 2 == 0 ? 0.08 : 0.57)
    set rmargin at screen ((p - 1) % 2 == 0 ? 0.45 : 0.94)
    set tmargin at screen (top ? 0.87 : 0.40)
    set bmargin at screen (top ? 0.57 : 0.09)
    set ylabel (top ? 'porosity / fresh porosity' : 'mean pore area / fresh') offset 1, 0
    set xlabel (top ? '' : 'measured X/X0  (fluid mass / fresh fluid mass)')
    note = (top && have_lt) ? txt(lt, 'material='.m.';quantity~porosity', 'source,direction', 'experiment %s: total porosity %s') : ''
    set title sprintf("%s - %s", m, (top ? 'normalised porosity' : 'normalised pore area')) font ",15"
    # stated experimental directions (literature_trends.csv), under the panel's x axis
    if (note ne '') { set label 2 note at graph 0.5, graph -0.16 center font ",12" tc rgb "#444444" } else { unset label 2 }
    series = lst(sw, 'scene=tissue;variant!=dense;material='.m, 'variant,resolution', '-v best=1 -v need='.col)
    cmd = 'plot 1 ls 100 notitle'
    do for [t in series] {
        f = sel(sw, sprintf('scene=tissue;material=%s;variant=%s;resolution=%s', m, part(t,1), part(t,2)), '-v need='.col.' -v sortby=x_nominal')
        cmd = cmd.sprintf(', "%s" using (column("x_measured")):(column("%s")) with linespoints lc rgb "%s" pt %d ps %.2f lw 2.2 title "%s (%s)"', \
              f, col, vcol(part(t,1)), vpt(part(t,1)), 1.6*PS, part(t,1), part(t,2))
    }
    if (words(series) == 0) { set label 1 'no porous '.m.' tissue rows' at graph 0.5, 0.5 center font ",16" } else { unset label 1 }
    eval cmd
}
unset multiplot
if (!embedded) { unset output }
