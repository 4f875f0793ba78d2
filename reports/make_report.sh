#!/usr/bin/env bash
# make_report.sh DATADIR OUTDIR - the validation report: one PNG per figure and validation.pdf,
# in the order a researcher reads: verdict by check group and findings (page 1), contents,
# the paper-figure replicas, the verdict matrix, then the check and run tables as an appendix.
# Inputs: see reports/README.md. The text (findings.txt) and tables come from the C++; this
# script only lays them out.
# Missing optional inputs skip their figure (message on stderr). Exit status is non-zero only
# if gnuplot itself failed (the rest of the report is still written).
set -euo pipefail
[ $# -eq 2 ] || { echo "usage: $0 DATADIR OUTDIR" >&2; exit 2; }
command -v gnuplot >/dev/null || { echo "make_report: gnuplot not found" >&2; exit 1; }
rep=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$2"
data=$(cd "$1" 2>/dev/null && pwd) || { echo "make_report: no data folder $1 (continuing; figures will be skipped)" >&2; data=$1; }
out=$(cd "$2" && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/drycell_report.XXXXXX")
trap 'rm -rf "$work"' EXIT
case "$data$out$rep" in *"'"*) echo "make_report: paths must not contain single quotes" >&2; exit 2 ;; esac

failed=0
skipped=()
made=()
pdfnames=()                                                  # figures in PDF page order
root=$(dirname "$rep")                                       # the project root
rel() { case "$1" in "$root"/*) printf '%s' "${1#"$root"/}" ;; *) printf '%s' "$1" ;; esac; }
skip() { echo "make_report: skipping $1: $2" >&2; skipped+=("$1: ${2//"$root/"/}"); }
sel() { awk -f "$rep/csvsel.awk" "$@"; }                 # sel -v where=... FILE
rows() { [ -r "$2" ] && sel -v where="$1" -v count=1 ${3:+-v need="$3"} "$2" || echo 0; }
common="datadir='$data'; outdir='$out'; rep='$rep'"
pdfjobs="$work/pdf_figures.gp"; : > "$pdfjobs"

# fig SCRIPT PNGNAME "gnuplot assignments": PNG now, and the same figure queued for the PDF.
fig() {
    if gnuplot -e "$common; embedded=0; $3" "$rep/$1" 2> "$work/err"; then
        made+=("$2"); pdfnames+=("$2")
        printf '%s\nload "%s/%s"\n' "$3" "$rep" "$1" >> "$pdfjobs"
    else
        failed=1; echo "make_report: gnuplot failed on $2:" >&2
    fi
    grep -v -e 'Skipping data file with no valid points' -e '^ *$' "$work/err" >&2 || true
}

# Contents titles: one fixed string per figure name.
title_of() {
    case $1 in
        fig7_apple_tissue_metrics) echo "Apple tissue: normalised cell metrics against moisture (paper Fig. 7)" ;;
        fig10_grape_tissue_metrics) echo "Grape tissue: normalised cell metrics against moisture (paper Fig. 10)" ;;
        fig_readings) echo "The two drying readings: A/A0 against measured moisture, with the literature" ;;
        fig12_porosity) echo "Porosity and pore area against moisture (paper Fig. 12)" ;;
        fig_single_cell_metrics) echo "Single cells: normalised cell metrics against moisture" ;;
        fig_measured_moisture) echo "Measured against nominal moisture" ;;
        fig_tissue_*) local t=${1#fig_tissue_}; echo "Tissue picture: ${t%_*} at X/X0 = ${t##*_}" ;;
        fig_stability_map) echo "Stability map: lowest moisture each tissue sweep reached" ;;
        fig_accuracy_cost) echo "Accuracy against cost (wall time)" ;;
        fig_accuracy_convergence) echo "Convergence with resolution" ;;
        fig_verdict_matrix) echo "Verdict matrix: case by check group" ;;
        *) echo "$1" ;;
    esac
}

# ---- figures, in the PDF's order ----------------------------------------------------------
sw="$data/sweeps.csv"
[ -r "$sw" ] || skip "all sweep figures" "sweeps.csv missing"
if [ -r "$sw" ]; then
    for m in apple grape; do
        [ $m = apple ] && n=fig7_apple_tissue_metrics fig="paper Fig. 7" || { n=fig10_grape_tissue_metrics; fig="paper Fig. 10"; }
        if [ "$(rows "scene=tissue;material=$m" "$sw")" -gt 0 ]; then
            fig metrics.gp $n "scene='tissue'; material='$m'; name='$n'; figtitle='${m^} tissue: normalised cell metrics against moisture ($fig; solid: mean over all cells)'"
        else skip $n "no $m tissue rows in sweeps.csv"; fi
    done
fi

if [ -r "$data/readings.dat" ]; then fig readings.gp fig_readings ""
else skip fig_readings "readings.dat missing"; fi

if [ -r "$sw" ]; then
    if [ "$(rows "scene=tissue;variant!=dense" "$sw" porosity_norm)" -gt 0 ]; then
        fig porosity.gp fig12_porosity ""
    else skip fig12_porosity "no porous tissue rows with a porosity_norm value"; fi
    if [ "$(rows "scene=single_cell" "$sw")" -gt 0 ]; then
        fig metrics.gp fig_single_cell_metrics "scene='single_cell'; material='apple|grape'; name='fig_single_cell_metrics'; figtitle='Single cells (apple, grape): normalised cell metrics against moisture'"
    else skip fig_single_cell_metrics "no single-cell rows in sweeps.csv"; fi
    if [ "$(rows "" "$sw" x_nominal,x_measured)" -gt 0 ]; then
        fig moisture.gp fig_measured_moisture ""
    else skip fig_measured_moisture "no rows with x_nominal and x_measured"; fi
fi

pc="$data/pictures.csv"
if [ -r "$pc" ]; then
    # one line per picture: case <TAB> x (2 decimals) <TAB> path (relative paths: to DATADIR)
    sel -v cols=case,x_nominal,xyz -v fmt='%s\t%s\t%s' "$pc" | while IFS=$'\t' read -r c x p; do
        printf '%s\t%s\t%s\n' "$c" "$(awk -v x="$x" 'BEGIN { printf "%.2f", x }')" "$p"
    done > "$work/pictures.tsv"
    while IFS=$'\t' read -r c x p; do
        n="fig_tissue_${c}_${x}"
        case "$p" in /*) ;; *) p="$data/$p" ;; esac
        case "$p$c" in *"'"*) skip "$n" "quote in path or case"; continue ;; esac
        if [ -r "$p" ]; then fig tissue.gp "$n" "xyz='$p'; case='$c'; xstate='$x'"
        else skip "$n" "snapshot $p not found"; fi
    done < "$work/pictures.tsv"
else skip "tissue pictures" "pictures.csv missing"; fi

smap="$data/stability_map.csv"
if [ "$(rows "" "$smap" lowest_reached)" -gt 0 ]; then fig stability.gp fig_stability_map ""
else skip fig_stability_map "stability_map.csv missing or without tissue sweeps"; fi
ac="$data/accuracy_cost.csv"
if [ "$(rows "error_A~[1-9]" "$ac" wall_time_s,error_A)" -gt 0 ]; then fig accuracy.gp fig_accuracy_cost ""
else skip fig_accuracy_cost "accuracy_cost.csv missing or without non-zero error_A"; fi
if [ "$(rows "ladder=resolution;reference!=1;error_A~[1-9]" "$ac" resolution,error_A)" -gt 0 ]; then fig convergence.gp fig_accuracy_convergence ""
else skip fig_accuracy_convergence "accuracy_cost.csv missing or without resolution-ladder errors"; fi
nfig=${#pdfnames[@]}                                         # the replicas; the matrix follows them

vm="$data/verdict_matrix.csv"
if [ "$(rows "" "$vm" verdict)" -gt 0 ]; then fig verdicts.gp fig_verdict_matrix ""
else skip fig_verdict_matrix "verdict_matrix.csv missing or empty"; fi

# ---- text pages -------------------------------------------------------------------------
ck="$data/checks.csv"; rn="$data/runs.csv"; gv="$data/group_verdicts.csv"; fd="$data/findings.txt"
profile=$( [ -r "$data/profile.txt" ] && head -n 1 "$data/profile.txt" | tr -d '\r' || echo "(no profile.txt)")
about=$( [ -r "$data/profile.txt" ] && sed -n 2p "$data/profile.txt" | tr -d '\r' || true)
rev=$(git -C "$rep" rev-parse --short HEAD 2>/dev/null || echo unknown)
pages() { sed -n 's/^# pages //p' "$1" | tail -n 1; }      # pages a table.awk script draws

# Page 1: verdict by check group (group_verdicts.csv) and the findings (findings.txt).
{
    echo "DryCell validation report: profile $profile"
    [ -z "$about" ] || echo "$about"
    echo "Made $(date -u '+%Y-%m-%d %H:%M UTC') from git revision $rev (the report scripts' checkout); data: $(rel "$data")"
    if [ -r "$rn" ]; then
        awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) h[$i] = i; next }
            { n++; w += $h["wall_time_s"]; r += ($h["reused"] + 0 == 1) }
            END { printf "Runs: %d cases, %d reused from earlier runs, total wall time %.0f s (%.2f h).\n", n, r, w, w / 3600 }' "$rn"
    fi
    echo ""
    echo "Verdict by check group (required groups fail the profile; the others are findings about the model)"
    if [ -r "$gv" ]; then
        printf '  %-28s %-8s %7s %6s %6s %13s %15s   %s\n' group required checks PASS FAIL INCONCLUSIVE "NOT APPLICABLE" verdict
        tr -d '\r' < "$gv" | tail -n +2 | while IFS=, read -r g rq n p f i na v; do
            [ "$rq" = 1 ] && rq=yes || rq=no
            printf '  %-28s %-8s %7s %6s %6s %13s %15s   %s\n' "$g" "$rq" "$n" "$p" "$f" "$i" "$na" "$v"
        done
    else echo "  (group_verdicts.csv missing)"; fi
    echo ""
    echo "Findings"
    if [ -r "$fd" ]; then tr -d '\r' < "$fd" | while IFS= read -r l; do [ -z "$l" ] || echo "  - $l"; done
    else echo "  (findings.txt missing)"; fi
    if [ ${#skipped[@]} -gt 0 ]; then
        echo ""; echo "Figures skipped (missing inputs):"
        for s in "${skipped[@]}"; do echo "    $s"; done
    fi
    echo ""
    echo "Normalised metrics: A/A0 etc. against each case's fresh equilibrium; X/X0 on the figures is the nominal state"
    echo "(fig_measured_moisture shows the measured one). Tissue figures draw the best resolution per variant (paper > quick > coarse)."
} > "$work/title.txt"
awk -f "$rep/table.awk" -v mode=text -v lpp=56 -v fs=10 "$work/title.txt" > "$work/title.gp"

# Appendix tables. The id column is as wide as the longest id (ids are never broken).
if [ -r "$ck" ]; then
    idw=$(awk -F, 'NR > 1 && length($1) > m { m = length($1) } END { print (m < 4 ? 4 : m) }' "$ck")
    awk -f "$rep/table.awk" -v title="Appendix A: checks  ($(rel "$ck"))" -v cols=id,check,subject,verdict,measured,expected,tolerance,required \
        -v widths="$idw,$((idw > 26 ? 36 : 62 - idw)),24,14,22,18,14,3" -v extra=reason -v colour=verdict -v summary=1 -v lpp=44 "$ck" > "$work/checks.gp"
else printf 'Appendix A: checks\nchecks.csv missing\n' | awk -f "$rep/table.awk" -v mode=text > "$work/checks.gp"; fi
if [ -r "$rn" ]; then
    awk -f "$rep/table.awk" -v title="Appendix B: runs  ($(rel "$rn"))" -v cols=case,particles,cells,states,steps,wall_time_s,reused \
        -v widths=40,10r,6r,6r,12r,12r,6r -v lpp=44 "$rn" > "$work/runs.gp"
else printf 'Appendix B: runs\nruns.csv missing\n' | awk -f "$rep/table.awk" -v mode=text > "$work/runs.gp"; fi

# Contents: page numbers follow the order of the pages below (page 1 and the contents, the
# figures one page each, the appendix). Its own length does not depend on the numbers, so a
# first pass with placeholders gives the number of contents pages.
contents() {   # contents FIRST_FIGURE_PAGE
    local p=$1 f i=0
    echo "Contents"
    echo ""
    printf '  %5s   %s\n' 1 "Verdict by check group and findings"
    for f in "${pdfnames[@]}"; do
        [ $i -eq "$nfig" ] && { echo ""; }
        printf '  %5s   %-84s %s.png\n' "$p" "$(title_of "$f")" "$f"
        p=$((p + 1)); i=$((i + 1))
    done
    echo ""
    printf '  %5s   %s\n' "$p" "Appendix A: the full check table"
    printf '  %5s   %s\n' "$((p + $(pages "$work/checks.gp")))" "Appendix B: the run table"
}
contents 0 | awk -f "$rep/table.awk" -v mode=text -v lpp=44 > "$work/contents.gp"
first=$(( $(pages "$work/title.gp") + $(pages "$work/contents.gp") + 1 ))
contents "$first" | awk -f "$rep/table.awk" -v mode=text -v lpp=44 > "$work/contents.gp"

{
    echo "$common; embedded=1"
    echo "load '$rep/common.gp'"
    echo "eval pdfterm"
    echo "set output '$out/validation.pdf'"
    echo "load '$work/title.gp'"
    echo "load '$work/contents.gp'"
    cat "$pdfjobs"
    echo "load '$work/checks.gp'"
    echo "load '$work/runs.gp'"
    echo "unset output"
} > "$work/pdf.gp"
if gnuplot "$work/pdf.gp" 2> "$work/err"; then made+=(validation.pdf)
else failed=1; echo "make_report: gnuplot failed writing validation.pdf:" >&2; fi
grep -v -e 'Skipping data file with no valid points' -e '^ *$' "$work/err" >&2 || true

echo "make_report: wrote ${#made[@]} files to $out (${#skipped[@]} skipped)" >&2
exit $failed
