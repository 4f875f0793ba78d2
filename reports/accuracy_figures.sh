#!/bin/sh
# The accuracy-cost figures from a study's data (drycell-accuracy writes fig_accuracy_cost.dat
# and fig_accuracy_convergence.dat beside its tables):
#   reports/accuracy_figures.sh DATADIR OUTDIR PDF
# writes OUTDIR/fig_accuracy_cost.png (Pareto plot), OUTDIR/fig_accuracy_convergence.png
# and both as pages of PDF (drawn to PDF.tmp, then renamed, so a failed gnuplot
# leaves the previous PDF whole). Used by scripts/bench.sh and scripts/accuracy-report.sh.
set -eu
[ $# -eq 3 ] || { echo "usage: accuracy_figures.sh DATADIR OUTDIR PDF" >&2; exit 2; }
rep=$(cd "$(dirname "$0")" && pwd)
common="datadir='$1'; outdir='$2'; rep='$rep'"
gnuplot -e "$common; embedded=0; name='fig_accuracy_cost'" "$rep/accuracy.gp"
gnuplot -e "$common; embedded=0; name='fig_accuracy_convergence'" "$rep/convergence.gp"
gnuplot -e "$common; embedded=1; load '$rep/common.gp'; eval pdfterm; set output '$3.tmp'; name='fig_accuracy_cost'; load '$rep/accuracy.gp'; name='fig_accuracy_convergence'; load '$rep/convergence.gp'; unset output"
mv "$3.tmp" "$3"
