# common.gp - settings shared by every report figure script (loaded first).
# Parameters (gnuplot -e "..."): datadir, outdir, rep (this folder), name (the figure: it plots
# datadir/<name>.dat), embedded (1: draw on the terminal already set, i.e. as a page of
# validation.pdf; 0: write outdir/<name>.png).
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

# The tables a figure file starts with (the C++ writes them; validation/figures/figure_data.hpp).
# Set F (the file) and B (the block index), then:
#   eval readseries   the series table (block,kind,title,style,mark,panel): NS rows, each column
#                     a tab separated list (SB SK ST SS SM SP), nth(SK, i) the i-th row's kind
#   C = 'note'; eval readcol    column C of block B as such a list in CL (NC rows)
# A table without rows is one NaN row, and counts none. An empty text cell is written '-'
# (gnuplot 5.4's strcol misreads empty fields): txt() reads it back as empty.
txt(s) = s eq '-' ? '' : s
readseries = 'NS = 0; SB = ""; SK = ""; ST = ""; SS = ""; SM = ""; SP = ""; set table $discard; plot F index B using (strcol("kind") eq "NaN" ? 0 : (NS = NS + 1, SB = SB.txt(strcol("block"))."\t", SK = SK.txt(strcol("kind"))."\t", ST = ST.txt(strcol("title"))."\t", SS = SS.txt(strcol("style"))."\t", SM = SM.txt(strcol("mark"))."\t", SP = SP.txt(strcol("panel"))."\t", 0)) with table; unset table'
readcol = 'NC = 0; CL = ""; set table $discard; plot F index B using (strcol(C) eq "NaN" ? 0 : (NC = NC + 1, CL = CL.txt(strcol(C))."\t", 0)) with table; unset table'
nth(L, n) = n <= 1 ? L[1:strstrt(L, "\t") - 1] : nth(L[strstrt(L, "\t") + 1:], n - 1)
nthi(L, n) = int(nth(L, n) + 0)
# Index of word w in the space separated list L (0 if absent).
widx(L, w, i) = i > words(L) ? 0 : (word(L, i) eq w ? i : widx(L, w, i + 1))
# A note's lines are joined by '|' in the file.
nl(s) = strstrt(s, "|") ? s[1:strstrt(s, "|") - 1]."\n".nl(s[strstrt(s, "|") + 1:]) : s

# Palette slots the C++ chose (figure_data.hpp): tissues by porosity level (1 dense ... 5, 0
# grey), materials (1 apple, 2 grape), resolutions (1 coarse, 2 quick, 3 paper).
VCOL = "#000000 #1f77b4 #2ca02c #ff7f0e #d62728"
VPT  = "7 5 9 11 13"
vcol(s) = s >= 1 && s <= 5 ? word(VCOL, s) : "#7f7f7f"
vpt(s)  = s >= 1 && s <= 5 ? int(word(VPT, s)) : 1
mcol(s) = s == 1 ? "#c0392b" : (s == 2 ? "#6c3483" : "#7f7f7f")
rdt(s) = s == 1 ? 2 : 1               # coarse dashed, quick and paper solid (markers differ)
rpt(s) = s >= 1 && s <= 3 ? int(word("6 4 8", s)) : 1
# Literature sources: large open markers, thick outline; digitised curves: dashed lines.
LPT = "12 4 8 6 14 10"
LCOL = "#8c564b #e377c2 #17becf #bcbd22 #7f7f7f #9467bd"
lpt(i) = int(word(LPT, (i - 1) % 6 + 1))
lcol(i) = word(LCOL, (i - 1) % 6 + 1)
CCOL = "#008080 #b8860b #4b0082 #556b2f"
ccol(i) = word(CCOL, (i - 1) % 4 + 1)

set style line 100 lc rgb "#999999" dt 3 lw 1          # y = 1 reference
set grid lc rgb "#dddddd" lw 1 dt 1
