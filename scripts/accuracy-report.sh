#!/bin/sh
# The accuracy-cost study on its own: runs (or reuses) a study and draws its
# figures, without the rest of a validation profile or the benchmarks.
#   scripts/accuracy-report.sh [STUDY] [BUILD]
#     STUDY  study file [bench/accuracy/quick.toml]; bench/accuracy/full.toml is the whole ladder (hours)
#     BUILD  build folder with app/drycell and validation/drycell-accuracy [build]
#   JOBS=N   runs at once [nproc]
# Writes reports/out/accuracy/<study name>/: the tables (accuracy_cost.csv,
# accuracy_errors.csv, accuracy_orders.csv, accuracy_table.csv,
# accuracy_summary.md), fig_accuracy_cost.png, fig_accuracy_convergence.png
# and accuracy.pdf. Runs live in runs/accuracy/<study name>/ and are reused
# while the case files and the drycell program are unchanged.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
study=${1:-$root/bench/accuracy/quick.toml}
build=${2:-$root/build}
jobs=${JOBS:-$(nproc)}
case $study in /*) ;; *) study=$PWD/$study ;; esac
case $build in /*) ;; *) build=$PWD/$build ;; esac
[ -f "$study" ] || { echo "accuracy-report.sh: $study: no such study file" >&2; exit 2; }
[ -x "$build/validation/drycell-accuracy" ] || { echo "accuracy-report.sh: $build/validation/drycell-accuracy: not built (make build)" >&2; exit 2; }
name=$(sed -n 's/^name *= *"\(.*\)"/\1/p' "$study" | head -n 1)
[ -n "$name" ] || { echo "accuracy-report.sh: $study: [study] name missing" >&2; exit 2; }
out=$root/reports/out/accuracy/$name
"$build/validation/drycell-accuracy" --study "$study" --build "$build" --root "$root" --out "$out" --jobs "$jobs"
"$root/reports/accuracy_figures.sh" "$out" "$out" "$out/accuracy.pdf"
echo "accuracy-report.sh: $out/accuracy_summary.md, fig_accuracy_cost.png, fig_accuracy_convergence.png, accuracy.pdf"
