# metrics.gp - 2x3 panels A/A0 D/D0 P/P0 R/R0 EL/EL0 C/C0 against X/X0 (paper Figs. 7 and 10).
#   gnuplot -e "datadir='D'; outdir='O'; rep='reports'; scene='tissue'; material='apple'; name='fig7_apple_tissue_metrics'" metrics.gp
# scene='tissue': one line per tissue variant of `material`, all-cell means solid, interior-cell
#   means dashed. Resolution: per (material, variant) only the best resolution present is drawn
#   (paper > quick > coarse), named in the legend, so a profile mixing resolutions never shows
#   the same variant twice.
# scene='single_cell': material='apple|grape'; one line per (material, resolution); each dried
#   case contributes its dried row, the x=1 point is the first x=1 row of that group.
# Literature points (literature_points.csv), digitised curves (curves.csv, optional) and stated
# directions (literature_trends.csv, as the panel's note) for the same material and quantity.
reset
load rep.'/common.gp'
if (!embedded) { eval pngterm; set output outdir.'/'.name.'.png' }

sw = datadir.'/sweeps.csv'
lp = datadir.'/literature_points.csv'
lt = datadir.'/literature_trends.csv'
cv = datadir.'/curves.csv'
have_lp = exists_file(lp); have_lt = exists_file(lt); have_cv = exists_file(cv)
mw = 'material='.material

if (scene eq 'tissue') {
    series = lst(sw, 'scene=tissue;'.mw, 'variant,resolution', '-v best=1')
} else {
    series = lst(sw, 'scene=single_cell;'.mw, 'material,resolution', '')
}
litsrc = have_lp ? lst(lp, mw.';quantity~/', 'source', '') : ''
curvs  = have_cv ? lst(cv, mw, 'source,figure', '') : ''

# Style of series token t ("variant:res" or "material:res").
stitle(t) = scene eq 'tissue' ? sprintf('%s (%s)', part(t,1), part(t,2)) : sprintf('single %s (%s)', part(t,1), part(t,2))
sstyle(t) = scene eq 'tissue' ? sprintf('lc rgb "%s" pt %d ps %.2f lw 2.2 dt 1', vcol(part(t,1)), vpt(part(t,1)), 1.6*PS) \
                              : sprintf('lc rgb "%s" pt %d ps %.2f lw 2.2 dt %d', mcol(part(t,1)), rpt(part(t,2)), 1.8*PS, rdt(part(t,2)))
swhere(t) = scene eq 'tissue' ? sprintf('scene=tissue;material=%s;variant=%s;resolution=%s', material, part(t,1), part(t,2)) \
                              : sprintf('scene=single_cell;material=%s;resolution=%s', part(t,1), part(t,2))
sextra = scene eq 'tissue' ? '-v sortby=x_nominal' : '-v dedup=x_nominal -v sortby=x_nominal'

Q = "A D P R EL C"
qname(i) = i == 1 ? "area" : i == 2 ? "equivalent diameter" : i == 3 ? "perimeter" : i == 4 ? "roundness" : i == 5 ? "elongation" : "compactness"

set multiplot title figtitle font ",19"
set xrange [-0.02:1.03]
set xtics 0, 0.2, 1
set mxtics 2
set offsets 0, 0, graph 0.06, graph 0.06
set key off
do for [i = 1:6] {
    q = word(Q, i); qq = q.'/'.q.'0'
    c = (i - 1) % 3; r = (i - 1) / 3
    L = 0.075 + c * 0.325; T = r == 0 ? 0.785 : 0.365; B = r == 0 ? 0.515 : 0.09
    set lmargin at screen L; set rmargin at screen L + 0.25
    set tmargin at screen T; set bmargin at screen B
    # y label as a fixed label: gnuplot misplaces ylabel with screen margins in multiplot
    set label 3 sprintf("%s  (%s)", qq, qname(i)) at screen L - 0.06, (T + B) / 2 center rotate by 90
    set xlabel (r == 1 ? 'measured X/X0  (fluid mass / fresh fluid mass)' : '')
    note = have_lt ? txt(lt, mw.';quantity='.qq, (scene eq 'tissue' ? 'source,x_range,direction' : 'material,source,x_range,direction'), (scene eq 'tissue' ? '%s (%s): %s' : '%s %s (%s): %s')) : ''
    set title note font ",12" textcolor rgb "#444444"
    cmd = 'plot 1 ls 100 notitle'
    do for [t in series] {
        f = sel(sw, swhere(t), sextra)
        cmd = cmd.sprintf(', "%s" using (column("x_measured")):(column("%s")) with linespoints %s notitle', f, q, sstyle(t))
        # states that did not reach equilibrium: a black cross over the point
        cmd = cmd.sprintf(', "%s" using (column("x_measured")):(column("equilibrium") == 0 ? column("%s") : NaN) with points pt 2 ps %.2f lw 2 lc rgb "#000000" notitle', f, q, 2.6*PS)
        if (scene eq 'tissue') {
            cmd = cmd.sprintf(', "%s" using (column("x_measured")):(column("i%s")) with lines lc rgb "%s" lw 1.3 dt 2 notitle', f, q, vcol(part(t,1)))
        }
    }
    j = 0
    do for [cc in curvs] {
        j = j + 1
        wh = sprintf('%s;quantity=%s;source=%s;figure=%s', mw, qq, part(cc,1), part(cc,2))
        if (cnt(cv, wh, '') > 0) {
            f = sel(cv, wh, '-v sortby=x_over_x0')
            cmd = cmd.sprintf(', "%s" using (column("x_over_x0")):(column("value")) with lines lc rgb "%s" lw 2.5 dt 4 notitle', f, ccol(j))
            fb = sel(cv, wh.';band~[0-9]', '-v sortby=x_over_x0')
            if (cnt(cv, wh.';band~[0-9]', '') > 0) {
                cmd = cmd.sprintf(', "%s" using (column("x_over_x0")):(column("value")):(column("band")) with yerrorbars lc rgb "%s" pt 1 ps %.2f lw 1.5 notitle', fb, ccol(j), PS)
            }
        }
    }
    j = 0
    do for [s in litsrc] {
        j = j + 1
        wh = sprintf('%s;quantity=%s;source=%s', mw, qq, s)
        if (cnt(lp, wh, '') > 0) {
            cmd = cmd.sprintf(', "%s" using (column("x_over_x0")):(column("value")) with points lc rgb "%s" pt %d ps %.2f lw 3 notitle', sel(lp, wh, ''), lcol(j), lpt(j), 3.5*PS)
        }
    }
    eval cmd
}

# Shared legend strip under the figure title.
unset title; unset xlabel; unset label 3; unset border; unset tics; unset grid
set lmargin at screen 0.02; set rmargin at screen 0.98
set tmargin at screen 0.945; set bmargin at screen 0.845
set xrange [0:1]; set yrange [0:1]; set offsets 0, 0, 0, 0
set key inside center center horizontal width 0 samplen 3 reverse Left font ",13"
cmd = 'plot'
sep = ' '
do for [t in series] { cmd = cmd.sep.sprintf('-1 with linespoints %s title "%s"', sstyle(t), stitle(t)); sep = ', ' }
if (scene eq 'tissue') { cmd = cmd.sep.'-1 with lines lc rgb "#000000" lw 1.3 dt 2 title "dashed: interior cells only"'; sep = ', ' }
if (cnt(sw, (scene eq 'tissue' ? 'scene=tissue;' : 'scene=single_cell;').mw.';equilibrium=0', (scene eq 'tissue' ? '-v best=1' : '')) > 0) {
    cmd = cmd.sep.sprintf('-1 with points pt 2 ps %.2f lw 2 lc rgb "#000000" title "state not at equilibrium"', 2.2*PS); sep = ', '
}
j = 0
do for [cc in curvs] { j = j + 1; cmd = cmd.sep.sprintf('-1 with lines lc rgb "%s" lw 2.5 dt 4 title "%s %s (digitised)"', ccol(j), part(cc,1), part(cc,2)); sep = ', ' }
j = 0
do for [s in litsrc] { j = j + 1; cmd = cmd.sep.sprintf('-1 with points lc rgb "%s" pt %d ps %.2f lw 3 title "%s (experiment)"', lcol(j), lpt(j), 3*PS, s); sep = ', ' }
if (words(series) == 0) { set label 1 'no rows for this figure in sweeps.csv' at screen 0.5, 0.5 center font ",20" }
if (sep eq ' ') { cmd = 'plot -1 notitle' }
eval cmd
unset multiplot
if (!embedded) { unset output }
