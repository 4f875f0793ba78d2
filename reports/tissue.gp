# tissue.gp - one snapshot (paper Figs. 5, 8, 11): cell walls as closed lines, fluid as dots,
# equal aspect, micrometres. Plots datadir/<name>.dat (validation/figures/tissue_picture.cpp):
# block 0 the title and the number of fluid points, block 1 the fluid particles, block 2 the
# walls (one closed ring per cell, rings apart by a blank line).
#   gnuplot -e "datadir='D'; outdir='O'; rep='reports'; name='fig_tissue_apple_dense_quick_0.30'" tissue.gp
reset
load rep.'/common.gp'
if (!embedded) { eval pngterm; set output outdir.'/'.name.'.png' }
F = datadir.'/'.name.'.dat'
B = 0; C = 'title'; eval readcol; info = nth(CL, 1)
C = 'fluid_points'; eval readcol; nf = nthi(CL, 1)
set title info font ",18"
set size ratio -1
set xlabel 'x (um)'
set ylabel 'y (um)'
set key outside top center horizontal font ",13"
set grid lc rgb "#eeeeee"
set offsets graph 0.03, graph 0.03, graph 0.03, graph 0.03
plot F index 1 using (column("x_um")):(column("y_um")) with points pt 7 ps (nf < 1000 ? 0.8 : 0.45)*PS lc rgb "#6baed6" title 'fluid (SPH particles)', \
     F index 2 using (column("x_um")):(column("y_um")) with lines lc rgb "#000000" lw 1.6 title 'cell walls (DEM particles, closed per cell)'
if (!embedded) { unset output }
