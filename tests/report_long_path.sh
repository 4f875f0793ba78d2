#!/usr/bin/env bash
# report_long_path.sh SOURCE_DIR - draws the report from a fixed data set (tests/fixtures/report_data)
# with the scripts and data under folders of several path lengths (9 to ~340 characters).
# Guards against gnuplot command strings being cut short: gnuplot 5.4's sprintf truncates some
# results when the format holds '%%', depending on the length of the strings it formats, so a
# report that draws here could fail under CI's checkout path. (The old accuracy.gp failed at 3 of
# these 6 lengths.) Fails if make_report.sh or gnuplot fails or a figure of the fixture's list
# (figures.csv) is missing. The fixture is the smoke profile's data folder as drycell-validate
# writes it, text pages and page list (pages.csv) included (no grape tissue: the C++ lists that
# figure as skipped).
set -euo pipefail
src=$1
# Without gnuplot there is nothing to draw: ctest reports the test skipped (exit 77, SKIP_RETURN_CODE),
# not failed. `make test` installs gnuplot (scripts/install-deps.sh), so there it always runs.
command -v gnuplot > /dev/null || { echo "report_long_path: skipped, gnuplot not found on PATH"; exit 77; }
base=$(mktemp -d "${TMPDIR:-/tmp}/drycell_longpath.XXXXXX")
trap 'rm -rf "$base"' EXIT
for len in 9 23 37 51 65 340; do
    deep="$base/p"
    while [ ${#deep} -lt "$len" ]; do deep="${deep}x"; [ $(( ${#deep} % 60 )) -eq 0 ] && deep="$deep/"; done
    mkdir -p "$deep/data" "$deep/out"
    cp -r "$src/reports" "$deep/reports"
    cp "$src"/tests/fixtures/report_data/* "$deep/data/"
    if ! bash "$deep/reports/make_report.sh" "$deep/data" "$deep/out" 2> "$base/err" || grep -q 'gnuplot failed' "$base/err"; then
        cat "$base/err" >&2; echo "report_long_path: the report failed under a ${#deep}-character path" >&2; exit 1
    fi
    for f in $(tail -n +2 "$src/tests/fixtures/report_data/figures.csv" | cut -d, -f1) validation; do
        ext=png; [ $f = validation ] && ext=pdf
        [ -s "$deep/out/$f.$ext" ] || { ls "$deep/out" >&2; echo "report_long_path: $f.$ext missing under a ${#deep}-character path" >&2; exit 1; }
    done
    rm -rf "$base/p"
done
echo "report_long_path: report drawn under paths of 9 to 340 characters"
