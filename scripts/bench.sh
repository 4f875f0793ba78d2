#!/usr/bin/env bash
# Runs the DryCell benchmarks, compares them with a stored baseline and draws
# the benchmark report (bench/README.md).
#
#   scripts/bench.sh [BUILD_DIR]          # default BUILD_DIR: build (make bench passes it)
#
# Writes reports/out/bench/ (OUT):
#   bench.json            this run (Google Benchmark JSON, every repetition)
#   bench.txt             the console output
#   history/<UTC>.json    a copy of bench.json per run
#   compare.tsv           name, baseline, now, ratio, status (particle_steps_per_s)
#   summary.txt           the comparison table, the user targets and the notes printed
#   effect_cost.tsv, speedup.tsv, history.tsv   the data of the figures
#   bench_report.pdf, bench_effect_cost.png, bench_speedup.png, bench_history.png
#
# Environment (defaults in brackets):
#   THRESHOLD [0.25]  fail if a benchmark's particle_steps_per_s is below
#                     (1 - THRESHOLD) x baseline. 0.25 because a single run on
#                     the shared 2-core development VM scatters by up to ~15 %
#                     on the step benchmarks even when it is quiet (bench/README.md
#                     "Noise"); 25 % stays clear of that and still catches a
#                     real slow-down of a pass.
#   BASELINE [auto]   "auto": a baseline of this machine (same CPU model and CPU
#                     count): bench/baseline.json if it was taken on it, else
#                     OUT/baselines/<cpu>.json, else the newest such file in
#                     OUT/history; with none, nothing is compared and this run is
#                     recorded as OUT/baselines/<cpu>.json, the first baseline of
#                     this machine. Or a Google Benchmark JSON of an earlier run:
#                     compared as given; a file of another machine is shown, never
#                     gated (a run is not slower for being on another CPU)
#   REPS [3]  MIN_TIME [0.2]   repetitions (interleaved at random) and seconds per repetition;
#                     the best repetition of each benchmark is compared
#   FILTER []         --benchmark_filter regex (default: every benchmark)
#   OUT [reports/out/bench]
#   GATE_MIN_US [5]   benchmarks faster than this per iteration (the sub-microsecond
#                     serial effects) are compared but not gated: their best-of-3
#                     still scatters by ~20 % and they are < 0.1 % of a step
#   BUSY_LIMIT [0.25] CPU cores other processes may use during the run before the
#                     comparison is flagged as taken on a busy machine
#   BUSY_GATE [serial]  on a busy machine gate only the serial benchmarks (omp_threads 1,
#                     or at most 2000 particles: below the solver's OpenMP thresholds).
#                     Parallel ones scatter by 2x to 1000x there (OpenMP threads wait
#                     for a core at every barrier) and are shown but not gated.
#                     "all": gate everything regardless
#   UPDATE_BASELINE [0]  1: copy this run to BASELINE after the comparison
#   NO_RUN [0]        1: skip the benchmark run, re-use OUT/bench.json (report only)
#   ACCURACY [bench/accuracy/quick.toml]  the accuracy-cost study run after the timings
#   NO_ACCURACY [0]   1: skip the study
#
# Exit status: 0 no benchmark slower than the threshold; 1 a benchmark slower
# than the threshold, a benchmark that failed, or a figure that could not be drawn.
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-build}
case "$build" in /*) ;; *) build="$PWD/$build" ;; esac
THRESHOLD=${THRESHOLD:-0.25}
BASELINE=${BASELINE:-auto}
REPS=${REPS:-3}
MIN_TIME=${MIN_TIME:-0.2}
FILTER=${FILTER:-}
OUT=${OUT:-$root/reports/out/bench}
BUSY_LIMIT=${BUSY_LIMIT:-0.25}
GATE_MIN_US=${GATE_MIN_US:-5}
BUSY_GATE=${BUSY_GATE:-serial}
UPDATE_BASELINE=${UPDATE_BASELINE:-0}
NO_RUN=${NO_RUN:-0}
ACCURACY=${ACCURACY:-$root/bench/accuracy/quick.toml}
NO_ACCURACY=${NO_ACCURACY:-0}
awkj="$root/bench/benchjson.awk"
exe="$build/bench/drycell_bench"

mkdir -p "$OUT/history"
json="$OUT/bench.json"

# CPU seconds of this shell's finished children (bash `times`, second line);
# `times` must run in this shell, not in a $( ) subshell: it writes a file.
child_cpu() {
  awk 'NR == 2 {
    s = 0
    for (i = 1; i <= 2; i++) { t = $i; m = t; sub(/m.*/, "", m); sec = t; sub(/^[0-9]+m/, "", sec); sub(/s$/, "", sec); s += m * 60 + sec }
    printf "%.3f\n", s }' "$OUT/.times"
}
# Busy CPU seconds of the whole machine since boot (/proc/stat; steal counts as busy).
machine_busy() {
  awk -v hz="$(getconf CLK_TCK)" '/^cpu / { printf "%.3f\n", ($2 + $3 + $4 + $7 + $8 + $9) / hz; exit }' /proc/stat
}

if [ "$NO_RUN" != 1 ]; then
  [ -x "$exe" ] || { echo "bench.sh: $exe not found: build first (make build BUILD=$1)" >&2; exit 1; }
  load_before=$(cut -d' ' -f1-3 /proc/loadavg)
  cpu_model=$(awk -F': *' '/^model name/ { gsub(/,/, " ", $2); print $2; exit }' /proc/cpuinfo)
  echo "bench.sh: load average before the run: $load_before ($(nproc) CPUs, ${cpu_model:-unknown CPU})"
  t0=$(date +%s.%N); b0=$(machine_busy); times > "$OUT/.times"; c0=$(child_cpu)
  args=(--benchmark_out="$json.tmp" --benchmark_out_format=json
        --benchmark_repetitions="$REPS" --benchmark_enable_random_interleaving=true
        --benchmark_min_time="$MIN_TIME" --benchmark_display_aggregates_only=true
        --benchmark_context="load_before=$load_before,cpu_model=${cpu_model:-unknown},omp_wait_policy=${OMP_WAIT_POLICY:-default}")
  [ -n "$FILTER" ] && args+=(--benchmark_filter="$FILTER")
  "$exe" "${args[@]}" | tee "$OUT/bench.txt"
  t1=$(date +%s.%N); b1=$(machine_busy); times > "$OUT/.times"; c1=$(child_cpu); rm -f "$OUT/.times"
  foreign=$(awk -v w="$t0 $t1" -v b="$b0 $b1" -v c="$c0 $c1" 'BEGIN {
    split(w, W, " "); split(b, B, " "); split(c, C, " ")
    f = ((B[2] - B[1]) - (C[2] - C[1])) / (W[2] - W[1]); if (f < 0) f = 0; printf "%.2f", f }')
  load_after=$(cut -d' ' -f1-3 /proc/loadavg)
  # Record what else ran into the JSON context (a string field after "context": {).
  awk -v f="$foreign" -v la="$load_after" '{ print } /^[ \t]*"context"[ \t]*:[ \t]*{/ && !done {
      printf "    \"foreign_load_cores\": \"%s\",\n    \"load_after\": \"%s\",\n", f, la; done = 1 }' \
    "$json.tmp" > "$json"
  rm -f "$json.tmp"
  stamp=$(date -u +%Y%m%dT%H%M%SZ)
  cp "$json" "$OUT/history/$stamp.json"
  echo "bench.sh: wrote $json and history/$stamp.json"
  echo "bench.sh: load average after: $load_after; other processes used $foreign CPU cores on average during the run"
fi
[ -r "$json" ] || { echo "bench.sh: no $json" >&2; exit 1; }
ctx() { awk -v mode=context -f "$awkj" "$1" | awk -F'\t' -v k="$2" '$1 == k { print $2; exit }'; }
foreign=$(ctx "$json" foreign_load_cores); foreign=${foreign:-0}
busy=$(awk -v f="$foreign" -v l="$BUSY_LIMIT" 'BEGIN { print (f > l) ? 1 : 0 }')

# Time to solution (Equilibrium/* rows): steps and the best wall time of one
# state to equilibrium, against the baseline's where it has them. Steps are
# deterministic, so a change in them is a change of the path the code takes
# (shown, not gated); the wall time is gated with the other rows through
# particle_steps_per_s.
time_to_equilibrium() {
  local base=$1
  awk -v mode=counter -v key=steps -f "$awkj" "$json" | grep -q . || return 0
  echo
  echo "time to equilibrium (one state from set-up, 1 thread):"
  { [ -n "$base" ] && awk -v mode=counter -v key=steps -f "$awkj" "$base" | sed 's/^/B\t/'
    awk -v mode=counter -v key=steps -f "$awkj" "$json" | sed 's/^/N\t/'; } |
  awk -F'\t' '{ k = $3; if (!(k in seen)) { seen[k] = 1; order[++n] = k }
      if ($1 == "B") { bs[k] = $5; if (!(k in bt) || $6 < bt[k]) bt[k] = $6 }
      else { ns[k] = $5; if (!(k in nt) || $6 < nt[k]) nt[k] = $6 } }
    END { printf "%-52s %12s %12s %10s %10s  %s\n", "benchmark", "steps base", "steps now", "s base", "s now", ""
      for (i = 1; i <= n; i++) { k = order[i]; if (!(k in ns)) continue
        b = (k in bs) ? sprintf("%d", bs[k]) : "-"; bw = (k in bt) ? sprintf("%.1f", bt[k] / 1e6) : "-"
        note = ((k in bs) && bs[k] != ns[k]) ? "steps changed: the path changed" : ""
        printf "%-52s %12s %12d %10s %10.1f  %s\n", k, b, ns[k], bw, nt[k] / 1e6, note } }'
}

status=0
# Everything from here on is also written to OUT/summary.txt.
exec 4>&1 > >(tee "$OUT/summary.txt")
teepid=$!
# ---------------------------------------------------------------- comparison
first_baseline=""
if [ "$BASELINE" = auto ]; then
  nmod=$(ctx "$json" cpu_model); ncpu=$(ctx "$json" num_cpus)
  slug=$(printf '%s-%scpu' "$nmod" "$ncpu" | tr -c 'A-Za-z0-9.-' '_')
  BASELINE=/nonexistent
  for f in "$root/bench/baseline.json" "$OUT/baselines/$slug.json" $(ls -1 "$OUT"/history/*.json 2>/dev/null | sort -r); do
    [ -r "$f" ] || continue
    cmp -s "$f" "$json" && continue  # this run's own copy
    if [ "$(ctx "$f" cpu_model)" = "$nmod" ] && [ "$(ctx "$f" num_cpus)" = "$ncpu" ]; then BASELINE=$f; break; fi
  done
  if [ "$BASELINE" = /nonexistent ]; then
    echo "bench.sh: no baseline of this machine yet ($nmod, $ncpu CPUs): nothing compared"
    first_baseline="$OUT/baselines/$slug.json"
  else
    echo "bench.sh: baseline of this machine: $BASELINE"
  fi
fi
awk -v mode=best -f "$awkj" "$json" | cut -f2- | sort -t$'\t' -k1,1 > "$OUT/now.tsv"
awk -v mode=runs -f "$awkj" "$json" | awk -F'\t' '$8 != "" { print $2 "\t" $8 }' | sort -u > "$OUT/errors.tsv"
if [ ! -s "$OUT/now.tsv" ]; then
  echo "bench.sh: no benchmark ran (case files missing? a FILTER that matches nothing?)"
  status=1
fi
if [ -s "$OUT/errors.tsv" ]; then
  echo "bench.sh: benchmarks that failed:"; sed 's/^/  /' "$OUT/errors.tsv"
  status=1
fi
if [ -r "$BASELINE" ]; then
  awk -v mode=best -f "$awkj" "$BASELINE" | cut -f2- | sort -t$'\t' -k1,1 > "$OUT/baseline.tsv"
  bcpu=$(ctx "$BASELINE" num_cpus); ncpu=$(ctx "$json" num_cpus)
  bmod=$(ctx "$BASELINE" cpu_model); nmod=$(ctx "$json" cpu_model)
  other=0
  if [ "$bcpu" != "$ncpu" ] || [ "$bmod" != "$nmod" ]; then
    other=1
    echo "bench.sh: note: the baseline was taken on another machine ($bcpu CPUs, $bmod; now $ncpu CPUs, $nmod): ratios compare machines, shown but not gated"
  fi
  # name baseline now ratio status; rows of now first (its order), then baseline-only rows.
  awk -F'\t' -v OFS='\t' -v thr="$THRESHOLD" -v minus="$GATE_MIN_US" -v busy="$busy" -v bgate="$BUSY_GATE" -v other="$other" '
    FNR == NR { base[$1] = $3; bthr[$1] = $8; bpart[$1] = $7; next }
    { seen[$1] = 1
      if (!($1 in base)) { print $1, "-", $3, "-", "new"; next }
      r = base[$1] > 0 ? $3 / base[$1] : 0
      st = "ok"
      if ($8 != bthr[$1]) st = "threads differ"
      else if ($7 != bpart[$1]) st = "particles differ"
      else if (r < 1 - thr) {
        st = "SLOWER"
        if (other) st = "slower, not gated (another machine)"
        else if ($6 < minus) st = "slower, not gated (< " minus " us)"
        else if (busy && bgate != "all" && $8 > 1 && $7 > 2000) st = "slower, not gated (busy machine, parallel)"
      }
      else if (r > 1 + thr) st = "faster"
      print $1, base[$1], $3, sprintf("%.3f", r), st }
    END { for (n in base) if (!(n in seen)) print n, base[n], "-", "-", "missing" }' \
    "$OUT/baseline.tsv" "$OUT/now.tsv" | sort -t$'\t' -k1,1 > "$OUT/compare.tsv"
  echo
  nrep=$(awk -F'\t' '$2 > m { m = $2 } END { print m + 0 }' "$OUT/now.tsv")
  echo "particle_steps_per_s, best of $nrep repetitions, against $(basename "$BASELINE") (fail below $(awk -v t="$THRESHOLD" 'BEGIN { printf "%.0f %%", (1 - t) * 100 }')):"
  awk -F'\t' 'function h(x) { if (x == "-") return "-"; if (x >= 1e9) return sprintf("%.3g G", x / 1e9); if (x >= 1e6) return sprintf("%.3g M", x / 1e6); if (x >= 1e3) return sprintf("%.3g k", x / 1e3); return sprintf("%.3g", x) }
    BEGIN { printf "%-46s %12s %12s %7s  %s\n", "benchmark", "baseline", "now", "ratio", "" }
    { printf "%-46s %12s %12s %7s  %s\n", $1, h($2), h($3), $4, ($5 == "ok" ? "" : $5) }' "$OUT/compare.tsv"
  nslow=$(awk -F'\t' '$5 == "SLOWER"' "$OUT/compare.tsv" | wc -l)
  if [ "$nslow" -gt 0 ]; then
    echo "bench.sh: $nslow benchmark(s) slower than the baseline by more than $(awk -v t="$THRESHOLD" 'BEGIN { printf "%.0f %%", t * 100 }')"
    [ "$busy" = 1 ] && echo "bench.sh: the machine was busy (other processes: $foreign cores > BUSY_LIMIT $BUSY_LIMIT): this may be noise; run again on a quiet machine"
    status=1
  fi
  time_to_equilibrium "$BASELINE"
else
  time_to_equilibrium ""
  if [ -n "$first_baseline" ]; then
    mkdir -p "$(dirname "$first_baseline")"
    cp "$json" "$first_baseline.tmp" && mv "$first_baseline.tmp" "$first_baseline"
    echo "bench.sh: recorded this run as the first baseline of this machine: $first_baseline"
  else
    echo "bench.sh: no baseline at $BASELINE: nothing compared (UPDATE_BASELINE=1 stores this run)"
  fi
  : > "$OUT/compare.tsv"
fi
[ "$busy" = 1 ] && echo "bench.sh: warning: other processes used $foreign CPU cores during the run: timings are disturbed"

# ---------------------------------------------------------------- user targets (reported, not gated)
awk -F'\t' '
  $1 == "Step/apple_dense_paper/threads:1" { r1 = $3 }
  $1 == "Step/apple_dense_paper/threads:2" { r2 = $3 }
  $1 == "Ceiling/parallel_compute/threads:1" { c1 = $3 }
  $1 == "Ceiling/parallel_compute/threads:2" { c2 = $3 }
  END {
    if (r2 > 0) printf "target: paper tissue, every effect, 2 threads: %.2f M particle-steps/s (target >= 7.5 M): %s\n", r2 / 1e6, (r2 >= 7.5e6 ? "met" : "NOT met")
    if (r1 > 0 && r2 > 0) printf "target: speed-up 1 -> 2 threads: %.2fx (target >= 1.8x): %s\n", r2 / r1, (r2 / r1 >= 1.8 ? "met" : "NOT met")
    if (c1 > 0 && c2 > 0) printf "machine ceiling: an ideal parallel loop speeds up %.2fx from 1 to 2 threads here%s\n", c2 / c1, (r1 > 0 && r2 > 0) ? sprintf("; the step reaches %.0f %% of it", 100 * (r2 / r1 - 1) / (c2 / c1 - 1)) : ""
  }' "$OUT/now.tsv"

# ---------------------------------------------------------------- figure data
# Per-effect cost on the paper tissue: Step - StepWithout (same thread count)
# and the effect's apply() alone; microseconds per step and percent of the step.
awk -F'\t' -v OFS='\t' '
  { us[$1] = $6; thr[$1] = $8 }
  END {
    print "effect", "cost_us", "isolated_us", "cost_pct", "isolated_pct", "step_us", "threads"
    for (n in us) {
      e = n; sub(/\/threads:[0-9]+$/, "", e)
      # Effect/* runs at every thread count; the breakdown is the 1-thread one
      # (StepWithout/* runs only there).
      if (e ~ /^Effect\// && substr(n, length(e) + 1) == "/threads:1") eff[substr(e, 8)] = "/threads:1"
      if (e ~ /^StepWithout\//) eff[substr(e, 13)] = substr(n, length(e) + 1)
    }
    for (e in eff) {
      w = "StepWithout/" e eff[e]; i = "Effect/" e eff[e]
      t = (w in thr) ? thr[w] : ((i in thr) ? thr[i] : 0)
      s = "Step/apple_dense_paper/threads:" t
      st = (s in us) ? us[s] : 0
      c = (w in us && st > 0) ? st - us[w] : "nan"
      iso = (i in us) ? us[i] : "nan"
      printf "%s\t%s\t%s\t%s\t%s\t%s\t%d\n", e, c, iso, (c != "nan" && st > 0) ? 100 * c / st : "nan", (iso != "nan" && st > 0) ? 100 * iso / st : "nan", st, t
    }
  }' "$OUT/now.tsv" | { read -r h; echo "$h"; sort -t$'\t' -k3,3gr; } > "$OUT/effect_cost.tsv"
# Thread speed-up of every Step case, and of the machine ceiling (an ideal
# parallel loop): rate at N threads over the rate at 1.
awk -F'\t' -v OFS='\t' '
  $1 ~ /^(Step|Ceiling)\/.*\/threads:[0-9]+$/ {
    c = $1; sub(/^Step\//, "", c); sub(/^Ceiling\//, "ceiling_", c); t = c; sub(/\/threads:.*/, "", c); sub(/.*threads:/, "", t)
    if (!(c in seen)) { seen[c] = 1; order[++n] = c }
    rate[c, t] = $3; part[c] = $7; if (t + 0 > tmax) tmax = t + 0
  }
  END {
    printf "case\tparticles"; for (t = 1; t <= tmax; t++) printf "\trate_%d\tspeedup_%d", t, t; printf "\n"
    for (k = 1; k <= n; k++) {
      c = order[k]; printf "%s\t%d", c, part[c]
      for (t = 1; t <= tmax; t++) {
        r = ((c, t) in rate) ? rate[c, t] : "nan"
        s = (r != "nan" && ((c, 1) in rate) && rate[c, 1] > 0) ? r / rate[c, 1] : "nan"
        printf "\t%s\t%s", r, s
      }
      printf "\n"
    }
  }' "$OUT/now.tsv" | { read -r h; echo "$h"; sort -t$'\t' -k2,2n; } > "$OUT/speedup.tsv"
# History of the paper tissue step (every history file; the file name is the UTC time).
{
  printf "stamp\trate_t1\trate_t2\tforeign_load\tgit\n"
  for f in "$OUT"/history/*.json; do
    [ -e "$f" ] || continue
    s=$(basename "$f" .json)
    fl=$(ctx "$f" foreign_load_cores); g=$(ctx "$f" drycell_git_revision)
    awk -v mode=best -f "$awkj" "$f" | awk -F'\t' -v s="$s" -v fl="${fl:-nan}" -v g="${g:-unknown}" '
      $2 == "Step/apple_dense_paper/threads:1" { r1 = $4 }
      $2 == "Step/apple_dense_paper/threads:2" { r2 = $4 }
      END { if (r1 != "" || r2 != "") printf "%s\t%s\t%s\t%s\t%s\n", s, (r1 != "" ? r1 : "nan"), (r2 != "" ? r2 : "nan"), fl, g }'
  done
} > "$OUT/history.tsv"

# ---------------------------------------------------------- accuracy study
# The short accuracy-cost study (after the timings, so it does not disturb
# them); its runs are shared with make validate and reused while unchanged.
acc_ok=0
if [ "$NO_ACCURACY" != 1 ]; then
  if "$build/validation/drycell-accuracy" --study "$ACCURACY" --build "$build" --root "$root" --out "$OUT/accuracy" >&2; then
    acc_ok=1
    echo ""
    echo "Accuracy-cost study ($ACCURACY): orders and the error/cost table"
    sed -n '/^### /,$p' "$OUT/accuracy/accuracy_summary.md"
  else
    echo "bench.sh: accuracy study failed" >&2
    status=1
  fi
fi

# ---------------------------------------------------------------- figures
if command -v gnuplot >/dev/null; then
  nhist=$(($(wc -l < "$OUT/history.tsv") - 1))
  gp() { gnuplot -e "indir='$OUT'; outdir='$OUT'; fmt='$1'; nhist=$nhist; busy_limit=$BUSY_LIMIT; rev='$(ctx "$json" drycell_git_revision)'; when='$(ctx "$json" date)'; foreign='$foreign'" "$root/bench/report.gp"; }
  if gp png && gp pdf; then
    echo "bench.sh: report: $OUT/bench_report.pdf (+ bench_effect_cost.png, bench_speedup.png, bench_history.png)"
  else
    echo "bench.sh: gnuplot failed" >&2
    status=1
  fi
  if [ "$acc_ok" = 1 ]; then
    # Pareto plot and convergence figure: PNGs, and pages appended to the PDF.
    if "$root/reports/accuracy_figures.sh" "$OUT/accuracy" "$OUT" "$OUT/bench_accuracy.pdf"; then
      if command -v pdfunite >/dev/null && pdfunite "$OUT/bench_report.pdf" "$OUT/bench_accuracy.pdf" "$OUT/bench_all.pdf"; then
        mv "$OUT/bench_all.pdf" "$OUT/bench_report.pdf"
      fi
      echo "bench.sh: accuracy figures: $OUT/fig_accuracy_cost.png, $OUT/fig_accuracy_convergence.png (also in bench_report.pdf)"
    else
      echo "bench.sh: gnuplot failed on the accuracy figures" >&2
      status=1
    fi
  fi
else
  echo "bench.sh: gnuplot not installed: no figures (scripts/install-deps.sh installs gnuplot-nox)" >&2
  status=1
fi

if [ "$UPDATE_BASELINE" = 1 ]; then
  [ "$BASELINE" = /nonexistent ] && BASELINE=$first_baseline
  cp "$json" "$BASELINE"
  echo "bench.sh: stored this run as the baseline $BASELINE"
fi
exec >&4 4>&-
wait "$teepid" 2>/dev/null || true
exit $status
