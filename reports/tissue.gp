# tissue.gp - one snapshot (paper Figs. 5, 8, 11): cell walls as closed lines, fluid as dots,
# equal aspect, micrometres.
#   gnuplot -e "datadir='D'; outdir='O'; rep='reports'; xyz='path/final.xyz'; case='apple_dense_quick'; xstate='0.30'" tissue.gp
#   -> fig_tissue_<case>_<x>.png
reset
load rep.'/common.gp'
if (!embedded) { eval pngterm; set output sprintf('%s/fig_tissue_%s_%s.png', outdir, case, xstate) }
set datafile separator whitespace
set datafile nocolumnheaders
walls = sprintf("< awk -f '%s/ring.awk' '%s'", rep, xyz)
fluid = sprintf("< awk -f '%s/ring.awk' -v what=fluid '%s'", rep, xyz)
# joined with '.', not sprintf: gnuplot 5.4's sprintf truncates long results when the format holds '%%'
info = system("awk 'NR>2{n[$1]++; if(!($5 in c)){c[$5]=1; k++}} END{printf \"%d cells, %d wall + %d fluid particles\", k, n[\"W\"], n[\"F\"]}' '".xyz."'")
set title sprintf("%s   X/X0 = %s   (%s)", case, xstate, info) font ",18"
set size ratio -1
set xlabel 'x (um)'
set ylabel 'y (um)'
set key outside top center horizontal font ",13"
set grid lc rgb "#eeeeee"
set offsets graph 0.03, graph 0.03, graph 0.03, graph 0.03
nf = int(system(sprintf("awk 'NR>2 && $1==\"F\"{n++} END{print n+0}' '%s'", xyz)))
plot fluid using 1:2 with points pt 7 ps (nf < 1000 ? 0.8 : 0.45)*PS lc rgb "#6baed6" title 'fluid (SPH particles)', \
     walls using 1:2 with lines lc rgb "#000000" lw 1.6 title 'cell walls (DEM particles, closed per cell)'
if (!embedded) { unset output }
