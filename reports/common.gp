# common.gp - settings shared by every report figure script (loaded first).
# Parameters (gnuplot -e "..."): datadir, outdir, rep (this folder), embedded (1: draw on the
# terminal already set, i.e. as a page of validation.pdf; 0: write outdir/<name>.png).
if (!exists("datadir")) datadir = '.'
if (!exists("outdir")) outdir = '.'
if (!exists("embedded")) embedded = 0
if (!exists("rep")) rep = system("dirname '".ARG0."'")

set datafile separator comma
set datafile columnheaders
set termoption noenhanced         # case names contain underscores; labels are plain text
set encoding utf8

# PNG terminal (figure scripts: if (!embedded) { eval pngterm; set output ... })
pngterm = 'set terminal pngcairo size 1600,1000 noenhanced font "DejaVu Sans,15" linewidth 1.4'
pdfterm = 'set terminal pdfcairo size 13.333in,8.333in noenhanced font "DejaVu Sans,15" linewidth 1.4'
# pdfcairo draws points about 1.4x larger than pngcairo at these sizes: scale every "ps" by PS.
PS = embedded ? 0.7 : 1.0

# Filtered CSV streams (see csvsel.awk for the arguments).
sel(f, w, extra) = sprintf("< awk -f '%s/csvsel.awk' -v where='%s' %s '%s'", rep, w, extra, f)
lst(f, w, cols, extra) = system(sprintf("awk -f '%s/csvsel.awk' -v where='%s' -v uniq='%s' %s '%s'", rep, w, cols, extra, f))
cnt(f, w, extra) = int(system(sprintf("awk -f '%s/csvsel.awk' -v where='%s' -v count=1 %s '%s'", rep, w, extra, f)))
txt(f, w, cols, fmt) = system(sprintf("awk -f '%s/csvsel.awk' -v where='%s' -v cols='%s' -v fmt='%s' '%s'", rep, w, cols, fmt, f))
exists_file(f) = int(system(sprintf("test -r '%s' && echo 1 || echo 0", f)))

# Index of word w in the space separated list L (0 if absent).
widx(L, w, i) = i > words(L) ? 0 : (word(L, i) eq w ? i : widx(L, w, i + 1))
# Part n (1-based) of a token "a:b:c".
part(t, n) = n == 1 ? (strstrt(t, ":") ? t[1:strstrt(t, ":") - 1] : t) : part(strstrt(t, ":") ? t[strstrt(t, ":") + 1:] : "", n - 1)

# Tissue variants: fixed colour and point type so every figure reads the same.
VARS = "dense porous05 porous10 porous15 porous20"
VCOL = "#000000 #1f77b4 #2ca02c #ff7f0e #d62728"
VPT  = "7 5 9 11 13"
vcol(v) = widx(VARS, v, 1) ? word(VCOL, widx(VARS, v, 1)) : "#7f7f7f"
vpt(v)  = widx(VARS, v, 1) ? int(word(VPT, widx(VARS, v, 1))) : 1
# Materials and resolutions (single cells, moisture plot).
mcol(m) = m eq "apple" ? "#c0392b" : (m eq "grape" ? "#6c3483" : "#7f7f7f")
RES = "coarse quick paper"
rdt(r) = r eq "coarse" ? 2 : 1               # coarse dashed, quick and paper solid (markers differ)
rpt(r) = widx(RES, r, 1) ? int(word("6 4 8", widx(RES, r, 1))) : 1
# Literature sources: large open markers, thick outline; digitised curves: dashed lines.
LPT = "12 4 8 6 14 10"
LCOL = "#8c564b #e377c2 #17becf #bcbd22 #7f7f7f #9467bd"
lpt(i) = int(word(LPT, (i - 1) % 6 + 1))
lcol(i) = word(LCOL, (i - 1) % 6 + 1)
CCOL = "#008080 #b8860b #4b0082 #556b2f"
ccol(i) = word(CCOL, (i - 1) % 4 + 1)

set style line 100 lc rgb "#999999" dt 3 lw 1          # y = 1 reference
set grid lc rgb "#dddddd" lw 1 dt 1
