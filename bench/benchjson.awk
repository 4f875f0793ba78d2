# benchjson.awk - reads Google Benchmark JSON (--benchmark_out_format=json) without jq.
# It relies on the library's layout: one "key": value per line, one object per
# benchmark run inside "benchmarks": [ ... ]. Benchmark names must not contain
# double quotes (ours do not).
#
#   awk -v mode=runs    -f benchjson.awk F.json ...   one row per repetition:
#       file name rep real_us particles omp_threads rate error
#   awk -v mode=best    -f benchjson.awk F.json ...   one row per file and benchmark:
#       file name reps best_rate median_rate worst_rate best_real_us particles omp_threads
#   awk -v mode=context -f benchjson.awk F.json       key<TAB>value of the "context" object
#   awk -v mode=counter -v key=K -f benchjson.awk F.json ...   one row per repetition that has
#       counter K: file name rep value real_us
#
# Output is tab separated, no header. "name" drops the "/real_time" suffix.
# best = largest particle_steps_per_s over the repetitions (interference on a
# shared machine only ever slows a run down, so the best repetition is the
# least disturbed one); rows with error_occurred are skipped by mode=best.
BEGIN { FS = "\n"; OFS = "\t"; if (mode == "") mode = "best" }

FNR == 1 { in_ctx = 0; in_bm = 0; depth = 0 }

function unquote(s) { gsub(/^[ \t]*"|"[ \t]*,?[ \t]*$/, "", s); return s }
function key_of(line,   k) { k = line; sub(/^[ \t]*"/, "", k); sub(/".*$/, "", k); return k }
function val_of(line,   v) {
  v = line; sub(/^[ \t]*"[^"]*"[ \t]*:[ \t]*/, "", v); sub(/[ \t]*,?[ \t]*$/, "", v)
  if (v ~ /^"/) { sub(/^"/, "", v); sub(/"$/, "", v) }
  return v
}
function to_us(t, unit) {
  if (unit == "ns") return t / 1000.0
  if (unit == "ms") return t * 1000.0
  if (unit == "s") return t * 1e6
  return t
}

# The context object may hold nested objects ("caches"): keys at depth 1 only.
function nesting(line,   t, o, c) {
  t = line; gsub(/"[^"]*"/, "", t)
  o = gsub(/[{[]/, "", t); c = gsub(/[]}]/, "", t)
  return o - c
}
/^[ \t]*"context"[ \t]*:/ { in_ctx = 1; cdepth = 1; next }
in_ctx {
  if (cdepth == 1 && mode == "context" && $0 ~ /^[ \t]*"[^"]+"[ \t]*:/) print key_of($0), val_of($0)
  cdepth += nesting($0)
  if (cdepth <= 0) in_ctx = 0
  next
}

/^[ \t]*"benchmarks"[ \t]*:/ { in_bm = 1; next }
in_bm && /^[ \t]*{/ { delete r; inrec = 1; next }
in_bm && inrec && /^[ \t]*}/ {
  inrec = 0
  if (r["run_type"] == "aggregate") next
  name = r["name"]; sub(/\/real_time$/, "", name)
  rep = ("repetition_index" in r) ? r["repetition_index"] : 0
  err = (r["error_occurred"] == "true") ? r["error_message"] : ""
  us = to_us(r["real_time"] + 0, r["time_unit"])
  if (mode == "counter") {
    if (key in r && err == "") print FILENAME, name, rep, r[key] + 0, us
  } else if (mode == "runs") {
    print FILENAME, name, rep, us, r["particles"] + 0, r["omp_threads"] + 0, r["particle_steps_per_s"] + 0, err
  } else if (mode == "best" && err == "") {
    k = FILENAME SUBSEP name
    if (!(k in n)) { order[++norder] = k; fname[k] = FILENAME; bname[k] = name }
    n[k]++
    rates[k, n[k]] = r["particle_steps_per_s"] + 0
    if (!(k in bestus) || us < bestus[k]) bestus[k] = us
    part[k] = r["particles"] + 0; thr[k] = r["omp_threads"] + 0
  }
  next
}
in_bm && inrec && /^[ \t]*"[^"]+"[ \t]*:/ { r[key_of($0)] = val_of($0); next }
in_bm && /^[ \t]*\]/ { in_bm = 0; next }

END {
  if (mode != "best") exit
  for (o = 1; o <= norder; o++) {
    k = order[o]; m = n[k]
    # insertion sort of the repetitions' rates, ascending
    for (i = 1; i <= m; i++) v[i] = rates[k, i]
    for (i = 2; i <= m; i++) { x = v[i]; j = i - 1; while (j >= 1 && v[j] > x) { v[j + 1] = v[j]; j-- } v[j + 1] = x }
    med = (m % 2) ? v[(m + 1) / 2] : 0.5 * (v[m / 2] + v[m / 2 + 1])
    printf "%s\t%s\t%d\t%.6g\t%.6g\t%.6g\t%.6g\t%d\t%d\n", fname[k], bname[k], m, v[m], med, v[1], bestus[k], part[k], thr[k]
  }
}
