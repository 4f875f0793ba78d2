#!/bin/sh
# The figures of a study from its report folder (drycell-study writes ensemble.csv and
# sensitivity.csv there): one ensemble figure per material and resolution, one tornado per
# material, PNG each and all as pages of study.pdf (drawn to a temporary file, then renamed).
#   reports/study_figures.sh REPORTDIR
set -eu
[ $# -eq 1 ] || { echo "usage: study_figures.sh REPORTDIR" >&2; exit 2; }
rep=$(cd "$(dirname "$0")" && pwd)
d=$1
common="datadir='$d'; outdir='$d'; rep='$rep'"
pages=""
for mr in $(awk -f "$rep/csvsel.awk" -v uniq='material,resolution' "$d/ensemble.csv"); do
  m=${mr%%:*}; k=${mr##*:}
  gnuplot -e "$common; embedded=0; mat='$m'; res='$k'" "$rep/study_ensemble.gp"
  pages="$pages mat='$m'; res='$k'; load '$rep/study_ensemble.gp';"
done
for m in $(awk -f "$rep/csvsel.awk" -v uniq='material' "$d/sensitivity.csv"); do
  gnuplot -e "$common; embedded=0; mat='$m'" "$rep/study_tornado.gp"
  pages="$pages mat='$m'; load '$rep/study_tornado.gp';"
done
[ -n "$pages" ] || exit 0
gnuplot -e "$common; embedded=1; load '$rep/common.gp'; eval pdfterm; set output '$d/study.pdf.tmp'; $pages unset output"
mv "$d/study.pdf.tmp" "$d/study.pdf"
