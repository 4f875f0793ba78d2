# accuracy.gp - accuracy against cost (accuracy_cost.csv): error in A/A0 (left) and P/P0 (right)
# against wall time, log-log, one colour per case; Pareto-optimal runs (pareto = 1) filled and
# joined in order of wall time, dominated runs open. Each point is labelled "resolution dt K".
# Errors <= 0 cannot be drawn on a log axis and are left out. Plot commands are joined with '.',
# not sprintf: gnuplot 5.4's sprintf truncates long results when the format holds '%%'.
#   gnuplot -e "datadir='D'; outdir='O'; rep='reports'" accuracy.gp      -> fig_accuracy_cost.png
reset
load rep.'/common.gp'
if (!embedded) { eval pngterm; set output outdir.'/fig_accuracy_cost.png' }
ac = datadir.'/accuracy_cost.csv'
pos(v) = v > 0 ? v : NaN
set style line 101 lc rgb "#444444"
PAL = "#d62728 #1f77b4 #2ca02c #ff7f0e #9467bd #8c564b"
cases = lst(ac, '', 'case', '')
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
    cmd = 'plot'; sep = ' '; j = 0
    do for [c in cases] {
        j = j + 1; lc = word(PAL, (j - 1) % 6 + 1)
        cmd = cmd.sep.'"'.sel(ac, 'pareto=1;case='.c, '-v sortby=wall_time_s').'" using (column("wall_time_s")):(pos(abs(column("'.e.'")))) with linespoints pt 7 ps '.gprintf('%.2f', 2*PS).' lw 2.5 lc rgb "'.lc.'" title "'.c.' Pareto"'
        sep = ', '
        if (cnt(ac, 'pareto!=1;case='.c, '') > 0) {
            cmd = cmd.sep.'"'.sel(ac, 'pareto!=1;case='.c, '').'" using (column("wall_time_s")):(pos(abs(column("'.e.'")))) with points pt 6 ps '.gprintf('%.2f', 1.8*PS).' lw 2 lc rgb "'.lc.'" title "'.c.' dominated"'
        }
    }
    cmd = cmd.sep.'"'.sel(ac, '', '').'" using (column("wall_time_s")):(pos(abs(column("'.e.'")))):(sprintf("%s dt=%s K=%s", strcol("resolution"), strcol("dt_s"), strcol("K_Pa"))) notitle with labels offset char 0.8, char 0.7 left font ",10" tc ls 101'
    eval cmd
}
unset multiplot
if (!embedded) { unset output }
