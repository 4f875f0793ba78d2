#!/usr/bin/env bash
# make_report.sh DATADIR OUTDIR - the validation report: one PNG per figure and validation.pdf.
# The C++ decides everything drawn (validation/report_data.cpp, validation/report_pages.cpp):
# DATADIR/pages.csv lists the PDF's pages in reading order (name,script,kind), each drawn from
# DATADIR/<name>.dat by reports/<script> - the text pages (page 1, contents, appendix tables)
# already wrapped and paginated, and the figures, which are also written as OUTDIR/<name>.png.
# This script only calls gnuplot. A page whose data file is missing, or whose figure gnuplot
# could not draw, becomes a page saying so (missing_page.gp), so the contents' page numbers
# stay right. Exit status is non-zero if gnuplot failed or there is no pages.csv.
set -euo pipefail
[ $# -eq 2 ] || { echo "usage: $0 DATADIR OUTDIR" >&2; exit 2; }
command -v gnuplot >/dev/null || { echo "make_report: gnuplot not found" >&2; exit 1; }
rep=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$2"
data=$(cd "$1" 2>/dev/null && pwd) || { echo "make_report: no data folder $1" >&2; exit 1; }
out=$(cd "$2" && pwd)
[ -r "$data/pages.csv" ] || { echo "make_report: $data/pages.csv missing: nothing to draw" >&2; exit 1; }
case "$data$out$rep" in *"'"*) echo "make_report: paths must not contain single quotes" >&2; exit 2 ;; esac
work=$(mktemp -d "${TMPDIR:-/tmp}/drycell_report.XXXXXX")
trap 'rm -rf "$work"' EXIT

common="datadir='$data'; outdir='$out'; rep='$rep'"
failed=0
pngs=0
pdf="$work/pdf.gp"
printf "%s; embedded=1\nload '%s/common.gp'\neval pdfterm\nset output '%s/validation.pdf.tmp'\n" "$common" "$rep" "$out" > "$pdf"
page() { printf "name='%s'\nload '%s/%s'\n" "$1" "$rep" "$2" >> "$pdf"; }
not_drawn() { echo "make_report: $1: $2" >&2; printf "name='%s'; why='%s'\n" "$1" "$2" >> "$pdf"; page "$1" missing_page.gp; }
errors() { grep -v -e 'Skipping data file with no valid points' -e '^ *$' "$work/err" >&2 || true; }

while IFS=, read -r name script kind; do
    case "$name$script" in *"'"*|"") not_drawn "${name:-?}" "quote in its name or script, or none"; continue ;; esac
    if [ ! -r "$data/$name.dat" ]; then not_drawn "$name" "$name.dat missing"; continue; fi
    if [ "$kind" = figure ]; then
        if gnuplot -e "$common; embedded=0; name='$name'" "$rep/$script" 2> "$work/err"; then pngs=$((pngs + 1))
        else failed=1; errors; not_drawn "$name" "gnuplot failed on the figure"; continue; fi
        errors
    fi
    page "$name" "$script"
done < <(tail -n +2 "$data/pages.csv" | tr -d '\r')
echo "unset output" >> "$pdf"

if gnuplot "$pdf" 2> "$work/err"; then
    mv "$out/validation.pdf.tmp" "$out/validation.pdf"
    echo "make_report: wrote $pngs PNGs and validation.pdf ($(($(wc -l < "$data/pages.csv") - 1)) pages) to $out" >&2
else
    failed=1; rm -f "$out/validation.pdf.tmp"; echo "make_report: gnuplot failed writing validation.pdf:" >&2
fi
errors
exit $failed
