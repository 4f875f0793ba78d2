#!/bin/sh
# The figures of a study from its report folder: drycell-study writes each figure's data file
# and their list, figures.csv (name,script,section,title; validation/study/figures.cpp). Each is
# drawn as a PNG and all as pages of study.pdf (drawn to a temporary file, then renamed).
#   reports/study_figures.sh REPORTDIR
set -eu
[ $# -eq 1 ] || { echo "usage: study_figures.sh REPORTDIR" >&2; exit 2; }
rep=$(cd "$(dirname "$0")" && pwd)
d=$1
common="datadir='$d'; outdir='$d'; rep='$rep'"
pages=""
[ -r "$d/figures.csv" ] || { echo "study_figures: $d/figures.csv missing" >&2; exit 1; }
{
  read -r _header
  while IFS=, read -r name script _rest; do
    name=$(printf '%s' "$name" | tr -d '\r')
    gnuplot -e "$common; embedded=0; name='$name'" "$rep/$script"
    pages="$pages name='$name'; load '$rep/$script';"
  done
} < "$d/figures.csv"
[ -n "$pages" ] || exit 0
gnuplot -e "$common; embedded=1; load '$rep/common.gp'; eval pdfterm; set output '$d/study.pdf.tmp'; $pages unset output"
mv "$d/study.pdf.tmp" "$d/study.pdf"
