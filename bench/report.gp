# report.gp - benchmark figures from the tables scripts/bench.sh writes.
#   gnuplot -e "indir='D'; outdir='O'; fmt='png'|'pdf'; nhist=N; rev='R'; when='T'; foreign='F'" bench/report.gp
# fmt png: bench_effect_cost.png, bench_speedup.png, bench_history.png
# fmt pdf: bench_report.pdf, one figure a page
if (!exists("indir")) indir = 'reports/out/bench'
if (!exists("outdir")) outdir = indir
if (!exists("fmt")) fmt = 'png'
if (!exists("nhist")) nhist = 0
if (!exists("rev")) rev = 'unknown'
if (!exists("when")) when = ''
if (!exists("foreign")) foreign = '?'

set datafile separator "\t"
set datafile missing "nan"
set datafile columnheaders
set termoption noenhanced
set encoding utf8
set grid ytics lc rgb "#dddddd" lw 1 dt 1
set key top right opaque box

if (fmt eq 'pdf') {
  set terminal pdfcairo size 13.333in,8.333in noenhanced font "DejaVu Sans,14" linewidth 1.4
  set output outdir.'/bench_report.pdf'
} else {
  set terminal pngcairo size 1600,1000 noenhanced font "DejaVu Sans,15" linewidth 1.4
}
page(name) = (fmt eq 'pdf') ? '' : sprintf("set output '%s/%s.png'", outdir, name)
foot = sprintf("drycell %s, %s, other processes %s CPU cores during the run", rev, when, foreign)

ec = indir.'/effect_cost.tsv'
su = indir.'/speedup.tsv'
hi = indir.'/history.tsv'
neff = int(system(sprintf("awk 'NR > 1' '%s' 2>/dev/null | wc -l", ec)))
ncase = int(system(sprintf("awk 'NR > 1' '%s' 2>/dev/null | wc -l", su)))
stepus = real(system(sprintf("awk -F'\t' 'NR == 2 { v = $6 } END { print v + 0 }' '%s' 2>/dev/null", ec)))
stepthr = int(system(sprintf("awk -F'\t' 'NR == 2 { v = $7 } END { print v + 0 }' '%s' 2>/dev/null", ec)))

# ------------------------------------------------------------- per-effect cost
eval page('bench_effect_cost')
set title sprintf("Per-effect cost, apple_dense_paper (full step %.0f us at %d thread%s; no blue bar: the effect cannot be removed, others need it)\n%s", stepus, stepthr, stepthr == 1 ? "" : "s", foot)
set ylabel "microseconds per step"
set style data histograms
set style histogram clustered gap 1
set style fill solid 0.85 border -1
set boxwidth 0.9
set xtics rotate by -35 left nomirror
set xrange [*:*]
set yrange [*:*]
set xzeroaxis lt -1
unset label
if (neff > 0) {
  plot ec using 2:xticlabels(1) title "step - step without it (every consequence, noisy)" lc rgb "#1f77b4", \
       '' using 3 title "apply() alone" lc rgb "#ff7f0e"
} else {
  set label 1 "no per-effect data (StepWithout/Effect benchmarks not run)" at graph 0.5, 0.5 center
  unset key
  plot 2 notitle lc rgb "#ffffff"
  unset label 1
  set key
}
unset style data
set xtics norotate
set xzeroaxis

# ------------------------------------------------------------- thread speed-up
eval page('bench_speedup')
set multiplot layout 1, 2 title sprintf("OpenMP speed-up of Simulation::step\n%s", foot)
set title "particle-steps/s (millions)"
set ylabel "million particle-steps/s"
set style data histograms
set style histogram clustered gap 1
set style fill solid 0.85 border -1
set xtics rotate by -25 left nomirror
ratemax = real(system(sprintf("awk -F'\t' 'NR > 1 && $1 != \"ceiling_parallel_compute\" { for (k = 3; k <= NF; k += 2) if ($k + 0 > m) m = $k + 0 } END { print m / 1e6 + 0 }' '%s' 2>/dev/null", su)))
set yrange [0:(ratemax > 0 ? 1.4 * ratemax : 10)]  # room for the key above the bars
if (ncase > 0) {
  # The ceiling loop's rate is not particle-steps: its bars only on the right.
  rate(c) = (strcol(1) eq 'ceiling_parallel_compute') ? NaN : column(c) / 1e6
  plot su using (rate(3)):xticlabels(1) title "1 thread" lc rgb "#7f7f7f", \
       '' using (rate(5)) title "2 threads" lc rgb "#1f77b4", \
       7.5 with lines dt 2 lc rgb "#d62728" lw 2 title "target 7.5 M (paper tissue, 2 threads)"
  set title "speed-up over 1 thread"
  set ylabel "speed-up"
  set yrange [0:2.3]
  plot su using 6:xticlabels(1) title "2 threads / 1 thread" lc rgb "#1f77b4", \
       1.8 with lines dt 2 lc rgb "#d62728" lw 2 title "target 1.8x", \
       2.0 with lines dt 3 lc rgb "#555555" lw 1 title "ideal 2x"
} else {
  set label 1 "no Step benchmarks in this run" at graph 0.5, 0.5 center
  unset key
  plot 2 notitle lc rgb "#ffffff"
  unset label 1
  plot 2 notitle lc rgb "#ffffff"
}
unset multiplot
unset style data
set xtics norotate

# ------------------------------------------------------------- history
eval page('bench_history')
set title sprintf("History: Step/apple_dense_paper, particle-steps/s (best repetition per run)\n%s", foot)
set ylabel "million particle-steps/s"
set xlabel "run (UTC)"
set xdata time
set timefmt "%Y%m%dT%H%M%SZ"
set format x "%Y-%m-%d\n%H:%M"
set yrange [0:*]
set xrange [*:*]
if (!exists("busy_limit")) busy_limit = 0.25
if (nhist > 0) {
  set offsets graph (nhist == 1 ? 0.1 : 0.03), graph (nhist == 1 ? 0.1 : 0.03), 0, 0
  plot hi using 1:($3/1e6) with linespoints pt 7 lc rgb "#1f77b4" title "2 threads", \
       '' using 1:($2/1e6) with linespoints pt 5 lc rgb "#7f7f7f" title "1 thread", \
       '' using 1:($4 > busy_limit ? $3/1e6 : 1/0) with points pt 6 ps 3 lw 2 lc rgb "#d62728" \
          title sprintf("busy machine (other processes > %.2f cores)", busy_limit), \
       '' using 1:($4 > busy_limit ? $2/1e6 : 1/0) with points pt 6 ps 3 lw 2 lc rgb "#d62728" notitle, \
       '' using 1:(7.5) with lines dt 2 lc rgb "#d62728" lw 2 title "target 7.5 M (2 threads)"
  set offsets 0, 0, 0, 0
} else {
  unset xdata
  set format x "%g"
  unset xtics
  set xrange [0:1]
  set yrange [0:1]
  set label 1 "no history yet: each run of scripts/bench.sh adds one point" at graph 0.5, 0.5 center
  unset key
  plot 2 notitle lc rgb "#ffffff"
  unset label 1
  set key
}
unset output
