#!/usr/bin/env bash
# make_report.sh DATADIR OUTDIR - the validation report: one PNG per figure and validation.pdf,
# in the order a researcher reads: verdict by check group and findings (page 1), contents,
# the paper-figure replicas, the verdict matrix, then the check and run tables as an appendix.
# Inputs: see reports/README.md. Which figures exist, their data, the text (findings.txt) and
# the tables all come from the C++ (figures.csv lists the figures); this script only lays them
# out: one gnuplot call per figure, then the text pages.
# A figure the C++ skipped (figures_skipped.txt) or whose data file is missing is listed on
# page 1. Exit status is non-zero only if gnuplot itself failed (the rest is still written).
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
titles=()                                                    # their contents lines
sections=()                                                  # replica | summary (blank line between)
root=$(dirname "$rep")                                       # the project root
rel() { case "$1" in "$root"/*) printf '%s' "${1#"$root"/}" ;; *) printf '%s' "$1" ;; esac; }
skip() { echo "make_report: skipping $1: $2" >&2; skipped+=("$1: ${2//"$root/"/}"); }
common="datadir='$data'; outdir='$out'; rep='$rep'"
pdfjobs="$work/pdf_figures.gp"; : > "$pdfjobs"

# fig SCRIPT NAME: PNG now, and the same figure queued for the PDF.
fig() {
    local ok=0
    if gnuplot -e "$common; embedded=0; name='$2'" "$rep/$1" 2> "$work/err"; then
        made+=("$2"); pdfnames+=("$2")
        printf "name='%s'\nload '%s/%s'\n" "$2" "$rep" "$1" >> "$pdfjobs"
    else
        ok=1; failed=1; echo "make_report: gnuplot failed on $2:" >&2
    fi
    grep -v -e 'Skipping data file with no valid points' -e '^ *$' "$work/err" >&2 || true
    return $ok
}

# ---- figures: the C++'s list (figures.csv: name,script,section,title), in the PDF's order --
if [ -r "$data/figures.csv" ]; then
    while IFS=, read -r name script section title; do
        case "$name$script" in *"'"*|"") skip "${name:-?}" "quote in name or script"; continue ;; esac
        if [ ! -r "$data/$name.dat" ]; then skip "$name" "$name.dat missing"; continue; fi
        if fig "$script" "$name"; then titles+=("$title"); sections+=("$section"); fi
    done < <(tail -n +2 "$data/figures.csv" | tr -d '\r')
else skip "all figures" "figures.csv missing"; fi
# the figures the C++ found nothing to draw for, with its reason
if [ -r "$data/figures_skipped.txt" ]; then
    while IFS= read -r l; do [ -z "$l" ] || skip "${l%%: *}" "${l#*: }"; done < <(tr -d '\r' < "$data/figures_skipped.txt")
fi

# ---- text pages -------------------------------------------------------------------------
ck="$data/checks.csv"; rn="$data/runs.csv"; gv="$data/group_verdicts.csv"; fd="$data/findings.txt"
profile=$( [ -r "$data/profile.txt" ] && head -n 1 "$data/profile.txt" | tr -d '\r' || echo "(no profile.txt)")
about=$( [ -r "$data/profile.txt" ] && sed -n 2p "$data/profile.txt" | tr -d '\r' || true)
runsline=$( [ -r "$data/profile.txt" ] && sed -n 3p "$data/profile.txt" | tr -d '\r' || true)   # "Runs: ..."
rev=$(git -C "$rep" rev-parse --short HEAD 2>/dev/null || echo unknown)
pages() { sed -n 's/^# pages //p' "$1" | tail -n 1; }      # pages a table.awk script draws

# Page 1: verdict by check group (group_verdicts.csv) and the findings (findings.txt).
{
    echo "DryCell validation report: profile $profile"
    [ -z "$about" ] || echo "$about"
    echo "Made $(date -u '+%Y-%m-%d %H:%M UTC') from git revision $rev (the report scripts' checkout); data: $(rel "$data")"
    [ -z "$runsline" ] || echo "$runsline"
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
    local p=$1 i last=""
    echo "Contents"
    echo ""
    printf '  %5s   %s\n' 1 "Verdict by check group and findings"
    for i in "${!pdfnames[@]}"; do
        [ -n "$last" ] && [ "${sections[$i]}" != "$last" ] && echo ""
        last=${sections[$i]}
        printf '  %5s   %-84s %s.png\n' "$p" "${titles[$i]}" "${pdfnames[$i]}"
        p=$((p + 1))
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
