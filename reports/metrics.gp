# metrics.gp - 2x3 panels A/A0 D/D0 P/P0 R/R0 EL/EL0 C/C0 against measured X/X0 (paper Figs. 7
# and 10; the single cells). Plots datadir/<name>.dat, written by validation/figures/
# metrics_figure.cpp with the series already chosen (best resolution per tissue variant, one
# single-cell series per material and resolution) and sorted:
#   block 0 the plot title; block 1 the panels (quantity, column, label, note: the literature's
#   stated directions); block 2 the series table; then one block per series.
#   gnuplot -e "datadir='D'; outdir='O'; rep='reports'; name='fig7_apple_tissue_metrics'" metrics.gp
# Kinds: tissue (solid, all cells; dashed: interior cells), cell (single cells), curve (digitised,
# dashed, band as error bars), literature (points); states not at equilibrium crossed.
reset
load rep.'/common.gp'
if (!embedded) { eval pngterm; set output outdir.'/'.name.'.png' }
F = datadir.'/'.name.'.dat'
B = 0; C = 'title'; eval readcol; figtitle = nth(CL, 1)
B = 1; C = 'column'; eval readcol; PCOL = CL
C = 'quantity'; eval readcol; PQ = CL
C = 'label'; eval readcol; PLAB = CL
C = 'note'; eval readcol; PNOTE = CL
B = 2; eval readseries

# Style of series row i.
model(i) = nth(SK, i) eq 'tissue' || nth(SK, i) eq 'cell'
sstyle(i) = nth(SK, i) eq 'tissue' ? sprintf('lc rgb "%s" pt %d ps %.2f lw 2.2 dt 1', vcol(nthi(SS, i)), vpt(nthi(SS, i)), 1.6*PS) \
          : sprintf('lc rgb "%s" pt %d ps %.2f lw 2.2 dt %d', mcol(nthi(SS, i)), rpt(nthi(SM, i)), 1.8*PS, rdt(nthi(SM, i)))

set multiplot title figtitle font ",19"
set xrange [-0.02:1.03]
set xtics 0, 0.2, 1
set mxtics 2
set offsets 0, 0, graph 0.06, graph 0.06
set key off
do for [p = 1:6] {
    q = nth(PCOL, p)
    c = (p - 1) % 3; r = (p - 1) / 3
    L = 0.075 + c * 0.325; T = r == 0 ? 0.785 : 0.365; Bm = r == 0 ? 0.515 : 0.09
    set lmargin at screen L; set rmargin at screen L + 0.25
    set tmargin at screen T; set bmargin at screen Bm
    # y label as a fixed label: gnuplot misplaces ylabel with screen margins in multiplot
    set label 3 sprintf("%s  (%s)", nth(PQ, p), nth(PLAB, p)) at screen L - 0.06, (T + Bm) / 2 center rotate by 90
    set xlabel (r == 1 ? 'measured X/X0  (fluid mass / fresh fluid mass)' : '')
    set title nl(nth(PNOTE, p)) font ",12" textcolor rgb "#444444"
    cmd = 'plot 1 ls 100 notitle'
    do for [i = 1:NS] {
        b = nthi(SB, i); k = nth(SK, i)
        if (model(i)) {
            cmd = cmd.sprintf(', F index %d using (column("x")):(column("%s")) with linespoints %s notitle', b, q, sstyle(i))
            # states that did not reach equilibrium: a black cross over the point
            cmd = cmd.sprintf(', F index %d using (column("x")):(column("equilibrium") == 0 ? column("%s") : NaN) with points pt 2 ps %.2f lw 2 lc rgb "#000000" notitle', b, q, 2.6*PS)
        }
        if (k eq 'tissue') {
            cmd = cmd.sprintf(', F index %d using (column("x")):(column("i%s")) with lines lc rgb "%s" lw 1.3 dt 2 notitle', b, q, vcol(nthi(SS, i)))
        }
        if (k eq 'curve') {
            cmd = cmd.sprintf(', F index %d using (column("x")):(column("%s")) with lines lc rgb "%s" lw 2.5 dt 4 notitle', b, q, ccol(nthi(SS, i)))
            cmd = cmd.sprintf(', F index %d using (column("x")):(column("%s")):(column("band")) with yerrorbars lc rgb "%s" pt 1 ps %.2f lw 1.5 notitle', b, q, ccol(nthi(SS, i)), PS)
        }
        if (k eq 'literature') {
            cmd = cmd.sprintf(', F index %d using (column("x")):(column("%s")) with points lc rgb "%s" pt %d ps %.2f lw 3 notitle', b, q, lcol(nthi(SS, i)), lpt(nthi(SS, i)), 3.5*PS)
        }
    }
    eval cmd
}

# Shared legend strip under the figure title: one entry per series row with a title.
unset title; unset xlabel; unset label 3; unset border; unset tics; unset grid
set lmargin at screen 0.02; set rmargin at screen 0.98
set tmargin at screen 0.945; set bmargin at screen 0.845
set xrange [0:1]; set yrange [0:1]; set offsets 0, 0, 0, 0
set key inside center center horizontal width 0 samplen 3 reverse Left font ",13"
cmd = 'plot -1 notitle'
do for [i = 1:NS] {
    k = nth(SK, i); t = nth(ST, i)
    if (t ne '') {
        if (model(i)) { cmd = cmd.sprintf(', -1 with linespoints %s title "%s"', sstyle(i), t) }
        if (k eq 'interior_key') { cmd = cmd.sprintf(', -1 with lines lc rgb "#000000" lw 1.3 dt 2 title "%s"', t) }
        if (k eq 'cross_key') { cmd = cmd.sprintf(', -1 with points pt 2 ps %.2f lw 2 lc rgb "#000000" title "%s"', 2.2*PS, t) }
        if (k eq 'curve') { cmd = cmd.sprintf(', -1 with lines lc rgb "%s" lw 2.5 dt 4 title "%s"', ccol(nthi(SS, i)), t) }
        if (k eq 'literature') { cmd = cmd.sprintf(', -1 with points lc rgb "%s" pt %d ps %.2f lw 3 title "%s"', lcol(nthi(SS, i)), lpt(nthi(SS, i)), 3*PS, t) }
    }
}
eval cmd
unset multiplot
if (!embedded) { unset output }
