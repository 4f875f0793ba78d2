# accuracy.gp - accuracy against cost: error in A/A0 (left) and P/P0 (right) against wall time,
# log-log, one colour per case; Pareto-optimal runs filled and joined in order of wall time,
# dominated runs open, runs with settle = "fast" ringed by a triangle as well. Each point is labelled "resolution dt K". Plots datadir/<name>.dat
# (validation/accuracy/accuracy_figures.cpp): block 0 the series table (pareto, dominated,
# fast, labels), then one block per series: wall_time_s, |error_A|, |error_P| (NaN where a log axis
# cannot draw it), label. Plot commands are joined with '.', not sprintf: gnuplot 5.4's sprintf
# truncates long results when the format holds '%%'.
#   gnuplot -e "datadir='D'; outdir='O'; rep='reports'; name='fig_accuracy_cost'" accuracy.gp
reset
load rep.'/common.gp'
if (!embedded) { eval pngterm; set output outdir.'/'.name.'.png' }
F = datadir.'/'.name.'.dat'
B = 0; eval readseries
set style line 101 lc rgb "#444444"
PAL = "#d62728 #1f77b4 #2ca02c #ff7f0e #9467bd #8c564b"
set multiplot title "Accuracy against cost (filled and joined: Pareto front; open: dominated)" font ",19"
set logscale xy
set xlabel 'wall time per case (s)'
set grid xtics ytics mxtics mytics lc rgb "#e5e5e5"
set key top right font ",13" opaque box lc rgb "#cccccc"
set offsets graph 0.03, graph 0.3, 0, 0
do for [p = 1:2] {
    e = p == 1 ? 'error_A' : 'error_P'
    set lmargin at screen (p == 1 ? 0.08 : 0.57)
    set rmargin at screen (p == 1 ? 0.46 : 0.95)
    set tmargin at screen 0.88; set bmargin at screen 0.10
    set ylabel sprintf('|%s|  (error of %s)', e, (p == 1 ? 'A/A0' : 'P/P0'))
    set title (p == 1 ? 'cell area' : 'cell perimeter') font ",15"
    cmd = 'plot'; sep = ' '
    do for [i = 1:NS] {
        k = nth(SK, i); ix = ' F index '.nth(SB, i).' using (column("wall_time_s")):(column("'.e.'"))'
        lc = word(PAL, (nthi(SS, i) - 1) % 6 + 1)
        if (k eq 'pareto') { cmd = cmd.sep.ix.' with linespoints pt 7 ps '.gprintf('%.2f', 2*PS).' lw 2.5 lc rgb "'.lc.'" title "'.nth(ST, i).'"' }
        if (k eq 'fast') { cmd = cmd.sep.ix.' with points pt 8 ps '.gprintf('%.2f', 2.6*PS).' lw 2 lc rgb "'.lc.'" title "'.nth(ST, i).'"' }
        if (k eq 'dominated') { cmd = cmd.sep.ix.' with points pt 6 ps '.gprintf('%.2f', 1.8*PS).' lw 2 lc rgb "'.lc.'" title "'.nth(ST, i).'"' }
        if (k eq 'labels') { cmd = cmd.sep.ix.':(strcol("label")) notitle with labels offset char 0.8, char 0.7 left font ",10" tc ls 101' }
        sep = ', '
    }
    if (NS == 0) { cmd = 'plot NaN notitle' }
    eval cmd
}
unset multiplot
if (!embedded) { unset output }
