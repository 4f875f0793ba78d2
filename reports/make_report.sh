#!/usr/bin/env bash
# make_report.sh DATADIR OUTDIR - the validation report: one PNG per figure and validation.pdf
# (title page, check table, run table, every figure). Inputs: see reports/README.md.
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
skip() { echo "make_report: skipping $1: $2" >&2; skipped+=("$1: $2"); }
sel() { awk -f "$rep/csvsel.awk" "$@"; }                 # sel -v where=... FILE
rows() { [ -r "$2" ] && sel -v where="$1" -v count=1 ${3:+-v need="$3"} "$2" || echo 0; }
common="datadir='$data'; outdir='$out'; rep='$rep'"
pdfjobs="$work/pdf_figures.gp"; : > "$pdfjobs"

# fig SCRIPT PNGNAME "gnuplot assignments": PNG now, and the same figure queued for the PDF.
fig() {
    if gnuplot -e "$common; embedded=0; $3" "$rep/$1" 2> "$work/err"; then
        made+=("$2")
        printf '%s\nload "%s/%s"\n' "$3" "$rep" "$1" >> "$pdfjobs"
    else
        failed=1; echo "make_report: gnuplot failed on $2:" >&2
    fi
    grep -v -e 'Skipping data file with no valid points' -e '^ *$' "$work/err" >&2 || true
}

sw="$data/sweeps.csv"
if [ ! -r "$sw" ]; then
    skip "all sweep figures" "sweeps.csv missing"
else
    for m in apple grape; do
        [ $m = apple ] && n=fig7_apple_tissue_metrics fig="paper Fig. 7" || { n=fig10_grape_tissue_metrics; fig="paper Fig. 10"; }
        if [ "$(rows "scene=tissue;material=$m" "$sw")" -gt 0 ]; then
            fig metrics.gp $n "scene='tissue'; material='$m'; name='$n'; figtitle='${m^} tissue: normalised cell metrics against moisture ($fig; solid: mean over all cells)'"
        else skip $n "no $m tissue rows in sweeps.csv"; fi
    done
    if [ "$(rows "scene=single_cell" "$sw")" -gt 0 ]; then
        fig metrics.gp fig_single_cell_metrics "scene='single_cell'; material='apple|grape'; name='fig_single_cell_metrics'; figtitle='Single cells (apple, grape): normalised cell metrics against moisture'"
    else skip fig_single_cell_metrics "no single-cell rows in sweeps.csv"; fi
    if [ "$(rows "" "$sw" x_nominal,x_measured)" -gt 0 ]; then
        fig moisture.gp fig_measured_moisture ""
    else skip fig_measured_moisture "no rows with x_nominal and x_measured"; fi
    if [ "$(rows "scene=tissue;variant!=dense" "$sw" porosity_norm)" -gt 0 ]; then
        fig porosity.gp fig12_porosity ""
    else skip fig12_porosity "no porous tissue rows with a porosity_norm value"; fi
fi

if [ -r "$data/readings.dat" ]; then fig readings.gp fig_readings ""
else skip fig_readings "readings.dat missing"; fi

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

ac="$data/accuracy_cost.csv"
if [ "$(rows "error_A~[1-9]" "$ac" wall_time_s,error_A)" -gt 0 ]; then fig accuracy.gp fig_accuracy_cost ""
else skip fig_accuracy_cost "accuracy_cost.csv missing or without non-zero error_A"; fi
if [ "$(rows "ladder=resolution;reference!=1;error_A~[1-9]" "$ac" resolution,error_A)" -gt 0 ]; then fig convergence.gp fig_accuracy_convergence ""
else skip fig_accuracy_convergence "accuracy_cost.csv missing or without resolution-ladder errors"; fi
smap="$data/stability_map.csv"
if [ "$(rows "" "$smap" lowest_reached)" -gt 0 ]; then fig stability.gp fig_stability_map ""
else skip fig_stability_map "stability_map.csv missing or without tissue sweeps"; fi

# ---- text pages -------------------------------------------------------------------------
ck="$data/checks.csv"; rn="$data/runs.csv"
profile=$( [ -r "$data/profile.txt" ] && head -n 1 "$data/profile.txt" | tr -d '\r' || echo "(no profile.txt)")
rev=$(git -C "$rep" rev-parse --short HEAD 2>/dev/null || echo unknown)
{
    echo "DryCell validation report"
    echo ""
    echo "profile:       $profile"
    echo "date:          $(date -u '+%Y-%m-%d %H:%M UTC')"
    echo "git revision:  $rev (of the report scripts' checkout)"
    echo "data folder:   $data"
    echo ""
    if [ -r "$ck" ]; then
        awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) h[$i] = i; next }
            { v = $h["verdict"]; gsub(/^ +| +$/, "", v); n[v]++; t++
              r = $h["required"]; gsub(/^ +| +$/, "", r); if (v == "FAIL" && (r == "1" || r == "yes" || r == "true")) rf++ }
            END { printf "checks:        %d   PASS %d   FAIL %d (required %d)   INCONCLUSIVE %d   NOT APPLICABLE %d\n", t, n["PASS"], n["FAIL"], rf, n["INCONCLUSIVE"], n["NOT APPLICABLE"] }' "$ck"
    else echo "checks:        checks.csv missing"; fi
    if [ -r "$rn" ]; then
        awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) h[$i] = i; next }
            { n++; w += $h["wall_time_s"]; r += ($h["reused"] + 0 == 1) }
            END { printf "runs:          %d cases, %d reused from earlier runs, total wall time %.0f s (%.2f h)\n", n, r, w, w / 3600 }' "$rn"
    else echo "runs:          runs.csv missing"; fi
    echo ""
    echo "pages: this page, the check table, the run table, then the figures:"
    for f in "${made[@]}"; do echo "    $f.png"; done
    if [ ${#skipped[@]} -gt 0 ]; then
        echo ""; echo "skipped (missing inputs):"
        for s in "${skipped[@]}"; do echo "    $s"; done
    fi
    echo ""
    echo "Normalised metrics: A/A0 etc. against each case's fresh equilibrium; X/X0 on the figures is the nominal state"
    echo "(fig_measured_moisture shows the measured one). Tissue figures draw the best resolution per variant (paper > quick > coarse)."
} > "$work/title.txt"
awk -f "$rep/table.awk" -v mode=text -v lpp=34 -v fs=15 "$work/title.txt" > "$work/title.gp"
if [ -r "$ck" ]; then
    awk -f "$rep/table.awk" -v title="Checks  ($(basename "$ck"))" -v cols=id,check,subject,verdict,measured,expected,tolerance,required \
        -v widths=6,56,26,14,14,20,10,3 -v extra=reason -v colour=verdict -v summary=1 -v lpp=44 "$ck" > "$work/checks.gp"
else printf 'Checks\nchecks.csv missing\n' | awk -f "$rep/table.awk" -v mode=text > "$work/checks.gp"; fi
if [ -r "$rn" ]; then
    awk -f "$rep/table.awk" -v title="Runs  ($(basename "$rn"))" -v cols=case,particles,cells,states,steps,wall_time_s,reused \
        -v widths=40,10r,6r,6r,12r,12r,6r -v lpp=44 "$rn" > "$work/runs.gp"
else printf 'Runs\nruns.csv missing\n' | awk -f "$rep/table.awk" -v mode=text > "$work/runs.gp"; fi

{
    echo "$common; embedded=1"
    echo "load '$rep/common.gp'"
    echo "eval pdfterm"
    echo "set output '$out/validation.pdf'"
    echo "load '$work/title.gp'"
    echo "load '$work/checks.gp'"
    echo "load '$work/runs.gp'"
    cat "$pdfjobs"
    echo "unset output"
} > "$work/pdf.gp"
if gnuplot "$work/pdf.gp" 2> "$work/err"; then made+=(validation.pdf)
else failed=1; echo "make_report: gnuplot failed writing validation.pdf:" >&2; fi
grep -v -e 'Skipping data file with no valid points' -e '^ *$' "$work/err" >&2 || true

echo "make_report: wrote ${#made[@]} files to $out (${#skipped[@]} skipped)" >&2
exit $failed
