#!/usr/bin/env bash
# mock_data.sh DATADIR - write plausible made-up report inputs (for testing make_report.sh and the
# .gp scripts only): every figure's data file in the layout the C++ writes (validation/figures/*.cpp;
# reports/README.md) with the figure list, one text page in the layout validation/report_pages.cpp
# writes, and the page list pages.csv. Numbers are generated here; nothing is selected from other files.
set -euo pipefail
d=${1:?usage: mock_data.sh DATADIR}
mkdir -p "$d"

# The checks the verdict matrix (fig_verdict_matrix) is made from.
cat > "$d/checks.csv" <<'EOF'
id,group,check,subject,verdict,measured,expected,tolerance,required,reason
C01,units,fresh apple cell area matches literature mean,apple_fresh_quick,PASS,19800,20000,+-20%,1,
C02,units,fresh apple perimeter matches literature mean,apple_fresh_quick,PASS,590,600,+-20%,1,
C03,trend,A/A0 falls monotonically during drying (every tissue and single cell case of both materials; states 1.0 0.8 0.6 0.4 0.3),apple_dense_quick,PASS,-0.52,<0,0,1,
C04,trend,porosity resists shrinkage: porous tissues shrink less than the dense tissue,apple,FAIL,0.47 vs 0.45,A_porous > A_dense at X/X0=0.3,0.01,1,porous20 A/A0 below dense at the last state; see fig7
C05,trend,pores shrink during drying,grape,PASS,0.61,<1,0,1,
C06,endpoint,end-of-drying A/A0 near karunasena2014a (about 0.40),apple_dense_paper,NOT APPLICABLE,,0.40,+-0.10,0,paper profile not run (quick profile); end X/X0 0.01 outside the simulated states
C07,stability,SPH consistency error within +-3 %,all cases,PASS,0.021,0,0.03,1,
C08,equilibrium,every state reached equilibrium,apple_porous10_quick,FAIL,4/5,5/5,0,1,state 0.30 stopped at max_time (pressure residual 3e-4 > 1e-4)
C09,trend,roundness trend (sources disagree: karunasena2014a +5 % mayor2005 slightly decreasing),apple,NOT APPLICABLE,-0.042,,,0,sources disagree; reported only
EOF
for i in $(seq 10 34); do
  v=PASS; [ $((i % 7)) -eq 0 ] && v=FAIL; [ $((i % 11)) -eq 0 ] && v="NOT APPLICABLE"
  echo "C$i,filler,filler check number $i to test pagination of long tables,grape_porous$(( (i % 4 + 1) * 5 ))_quick,$v,0.$i,0.5,0.1,$((i % 2)),$( [ "$v" = PASS ] || echo "made-up reason $i" )"
done >> "$d/checks.csv"

# The verdict matrix the C++ derives from the checks (validation/report_data.cpp): the worst
# verdict per case and group, checks without a case under one row.
awk -F, 'NR == 1 { print "case,group,verdict"; next }
  { g = $2; c = ($4 ~ /^(apple|grape)_/ ? $4 : "(literature_and_claims)"); k = c "," g
    if (!(k in w) || $5 == "FAIL" || ($5 == "INCONCLUSIVE" && w[k] != "FAIL") || ($5 == "PASS" && w[k] == "NOT APPLICABLE")) { if (!(k in w)) ok[++nk] = k; w[k] = $5 } }
  END { for (i = 1; i <= nk; i++) print ok[i] "," w[ok[i]] }' "$d/checks.csv" > "$d/fig_verdict_matrix.dat"

# A text page (x, y, font, colour, text; tab separated), each font and colour once.
{
  printf 'x\ty\tfont\tcolour\ttext\n'
  printf '0.03\t0.955\theading\tblack\tMock report: profile mock (made-up numbers, report test only)\n'
  printf '0.03\t0.90\tsmall\tblack\tVerdict by check group\n'
  printf '0.0384\t0.885\tsmall\tfail\ttrend         no   18   16   2   FAIL\n'
  printf '0.0384\t0.870\tsmall\tgrey\tendpoint      no   12    0   0   NOT APPLICABLE\n'
  printf '0.03\t0.84\ttext\tblack\tA line in the table font, with a # and an apostrophe'"'"'s quote\n'
} > "$d/page_mock_01.dat"

XS="1.0 0.8 0.6 0.4 0.3"
# A metrics figure file (metrics_figure.cpp): MATERIAL SHRINK TITLE; tissue variants dense and
# porous05..20 (porous10 with a state not at equilibrium), a literature source, a digitised curve.
metrics() {
  awk -v mat="$1" -v a0="$2" -v title="$3" -v xs="$XS" 'BEGIN {
    OFS = ","; ns = split(xs, x, " "); nv = split("dense porous05 porous10 porous15 porous20", v, " ")
    print "title"; print title; print ""; print ""
    print "panel,quantity,column,label,note"
    split("A/A0 D/D0 P/P0 R/R0 EL/EL0 C/C0", q, " "); split("A D P R EL C", c, " ")
    split("area|equivalent diameter|perimeter|roundness|elongation|compactness", l, "|")
    for (k = 1; k <= 6; k++) print k, q[k], c[k], l[k], (k == 1 ? "mocksource (whole run): decreasing|other (X/X0 > 0.3): steady" : (k == 4 ? "mocksource (whole run): increasing" : "-"))
    print ""; print ""
    print "block,kind,title,style,mark,panel"
    for (i = 1; i <= nv; i++) print i + 2, "tissue", v[i] " (quick)", i, 0, 0
    print -1, "interior_key", "dashed: interior cells only", 0, 0, 0
    print -1, "cross_key", "state not at equilibrium", 0, 0, 0
    print nv + 3, "curve", "mockdigitised Fig7a (digitised)", 1, 0, 0
    print nv + 4, "literature", "mocksource (experiment)", 1, 0, 0
    for (i = 1; i <= nv; i++) {
      print ""; print ""; print "x,A,D,P,R,EL,C,iA,iD,iP,iR,iEL,iC,equilibrium,band"
      p = (i - 1) * 0.05
      for (s = ns; s >= 1; s--) {
        dx = 1 - x[s]; a = a0 - 1.2 * p; A = 1 - a * dx
        print x[s] + 0.04 * dx, A, sqrt(A), 1 - 0.45 * a * dx, 1 - 0.06 * dx, 1 + 0.12 * dx, 1 - 0.04 * dx, A * 0.98 + 0.02, sqrt(A * 0.98 + 0.02), 1 - 0.45 * a * dx, 1 - 0.06 * dx, 1 + 0.12 * dx, 1 - 0.04 * dx, (s == ns && i == 3) ? 0 : 1, "NaN"
      }
    }
    print ""; print ""; print "x,A,D,P,R,EL,C,iA,iD,iP,iR,iEL,iC,equilibrium,band"
    print "0.1,0.45,NaN,NaN,NaN,NaN,NaN,NaN,NaN,NaN,NaN,NaN,NaN,1,0.05"
    print "0.4,0.6,NaN,NaN,NaN,NaN,NaN,NaN,NaN,NaN,NaN,NaN,NaN,1,0.05"
    print "0.7,0.8,NaN,NaN,NaN,NaN,NaN,NaN,NaN,NaN,NaN,NaN,NaN,1,0.04"
    print "1,1,NaN,NaN,NaN,NaN,NaN,NaN,NaN,NaN,NaN,NaN,NaN,1,NaN"
    print ""; print ""; print "x,A,D,P,R,EL,C,iA,iD,iP,iR,iEL,iC,equilibrium,band"
    print "0.2,0.42,NaN,NaN,NaN,NaN,NaN,NaN,NaN,NaN,NaN,NaN,NaN,1,NaN"
    print "0.2,NaN,NaN,NaN,1.05,NaN,NaN,NaN,NaN,NaN,NaN,NaN,NaN,1,NaN"
  }'
}
metrics apple 0.70 "Apple tissue: normalised cell metrics against moisture (mock)" > "$d/fig7_apple_tissue_metrics.dat"
metrics grape 0.85 "Grape tissue: normalised cell metrics against moisture (mock)" > "$d/fig10_grape_tissue_metrics.dat"

# Single cells: one series per material and resolution (kind cell; style material, mark resolution).
awk -v xs="$XS" 'BEGIN {
  OFS = ","; ns = split(xs, x, " ")
  print "title"; print "Single cells (apple and grape): normalised cell metrics against moisture (mock)"; print ""; print ""
  print "panel,quantity,column,label,note"
  split("A/A0 D/D0 P/P0 R/R0 EL/EL0 C/C0", q, " "); split("A D P R EL C", c, " ")
  for (k = 1; k <= 6; k++) print k, q[k], c[k], "metric " k, (k == 1 ? "apple mocksource (whole run): decreasing" : "-")
  print ""; print ""; print "block,kind,title,style,mark,panel"
  print 3, "cell", "single apple (coarse)", 1, 1, 0; print 4, "cell", "single apple (quick)", 1, 2, 0; print 5, "cell", "single grape (coarse)", 2, 1, 0
  for (b = 1; b <= 3; b++) {
    print ""; print ""; print "x,A,D,P,R,EL,C,iA,iD,iP,iR,iEL,iC,equilibrium,band"
    for (s = ns; s >= 1; s--) { dx = 1 - x[s]; a = (b == 3 ? 0.5 : 0.37) * dx; print 1 - 0.4 * dx - (b == 2 ? 0.05 : 0), 1 - a, sqrt(1 - a), 1 - a / 2, 1 - 0.03 * dx, 1 + 0.01 * dx, 1 - 0.001 * dx, 0, 0, 0, 0, 0, 0, 1, "NaN" }
  }
}' > "$d/fig_single_cell_metrics.dat"

# The two readings: five blocks per material, each headed by its title (readings.cpp).
awk 'BEGIN {
  for (m = 1; m <= 2; m++) for (b = 1; b <= 5; b++) {
    if (m + b > 2) { print ""; print "" }
    print "\"" (m == 1 ? "apple" : "grape") " series " b "\",x_measured,A_over_A0,P_over_P0,x_nominal"
    if (b == 5) { print "x,0.2,0.42,NaN,0.2"; continue }
    for (x = 1; x >= 0.29; x -= 0.35) { xm = (b % 2) ? x + 0.3 * (1 - x) : x; print "x," xm "," 1 - 0.6 * (1 - xm) "," 1 - 0.3 * (1 - xm) "," x }
  }
}' > "$d/fig_readings.dat"

# Porosity (paper Fig. 12): four panels, porous variants per panel.
awk -v xs="$XS" 'BEGIN {
  OFS = ","; ns = split(xs, x, " ")
  print "panel,material,column,note"
  print 1, "apple", "porosity_norm", "experiment mocksource: total porosity increasing|experiment other: total porosity steady"
  print 2, "grape", "porosity_norm", "-"; print 3, "apple", "pore_A_norm", "-"; print 4, "grape", "pore_A_norm", "-"
  print ""; print ""; print "block,kind,title,style,mark,panel"
  n = 0
  for (p = 1; p <= 4; p++) for (v = 2; v <= 5; v++) print ++n + 1, "tissue", "porous" sprintf("%02d", 5 * (v - 1)) " (quick)", v, 0, p
  for (p = 1; p <= 4; p++) for (v = 2; v <= 5; v++) {
    print ""; print ""; print "x_measured,value"; q = (v - 1) * 0.05
    for (s = ns; s >= 1; s--) { dx = 1 - x[s]; print x[s] + 0.04 * dx, (p <= 2 ? 1 - (0.5 - q) * dx : 1 - (0.8 - q) * dx) }
  }
}' > "$d/fig12_porosity.dat"

# Measured against nominal moisture: two panels, a case a series.
awk -v xs="$XS" 'BEGIN {
  OFS = ","; ns = split(xs, x, " ")
  print "block,kind,title,style,mark,panel"
  split("apple_x06_coarse grape_x06_coarse apple_dense_quick apple_porous10_quick grape_dense_quick", c, " ")
  for (i = 1; i <= 5; i++) print i, "case", c[i], (i <= 2 ? i : i - 2), 0, (i <= 2 ? 1 : 2)
  for (i = 1; i <= 5; i++) { print ""; print ""; print "x_nominal,x_measured"
    for (s = ns; s >= 1; s--) print x[s], x[s] + (i <= 2 ? 0.3 : 0.04) * (1 - x[s]) }
}' > "$d/fig_measured_moisture.dat"

# A tissue picture: seven hexagonal cells (walls closed per cell) with fluid dots inside.
awk 'BEGIN {
  OFS = ","; pi = atan2(0, -1); nc = 7; cx[1] = 0; cy[1] = 0
  for (k = 2; k <= nc; k++) { cx[k] = 173.2 * cos(pi / 6 + (k - 2) * pi / 3); cy[k] = 173.2 * sin(pi / 6 + (k - 2) * pi / 3) }
  print "title,fluid_points"; print "mock_hexagons   X/X0 = 0.60   (7 cells: 84 wall + 343 fluid particles),343"
  print ""; print ""; print "x_um,y_um"
  for (k = 1; k <= nc; k++) for (i = -3; i <= 3; i++) for (j = -3; j <= 3; j++) print cx[k] + 20 * i + 10 * j, cy[k] + 17.3 * j
  print ""; print ""; print "x_um,y_um"
  for (k = 1; k <= nc; k++) { if (k > 1) print ""
    for (i = 0; i <= 12; i++) { a = (i % 12) * pi / 6; print cx[k] + 95 * cos(a), cy[k] + 95 * sin(a) } }
}' > "$d/fig_tissue_mock_hexagons_0.60.dat"

cat > "$d/fig_stability_map.dat" <<'EOF2'
label,case,material,style,resolution,source_profile,lowest_listed,lowest_reached,first_failure,failure,paper_limit
apple_dense_quick (mock),apple_dense_quick,apple,1,quick,mock,0.3,0.3,NaN,-,0.3
apple_porous20_quick (mock),apple_porous20_quick,apple,1,quick,mock,0.3,0.4,0.3,max_time,0.3
grape_dense_paper (stability (unfinished)),grape_dense_paper,grape,2,paper,stability (unfinished),0.1,0.6,0.4,unstable: wall stretch,0.3
EOF2

cat > "$d/fig_settling.dat" <<'EOF2'
block,kind,title,style,mark,panel
1,states,apple prescribed moisture,1,1,1
2,states,apple turgor-controlled,1,2,1
3,states,grape prescribed moisture,2,1,2
4,states,grape turgor-controlled,2,2,2


steps,within_1e3,x_nominal
68600,7000,0.8
250000,132000,0.6
565000,457000,0.4


steps,within_1e3,x_nominal
41400,1000,0.8
26800,3000,0.6


steps,within_1e3,x_nominal
48200,12000,0.8
407800,300000,0.6


steps,within_1e3,x_nominal
NaN,NaN,NaN
EOF2

cat > "$d/fig_accuracy_cost.dat" <<'EOF2'
block,kind,title,style,mark,panel
1,pareto,apple_x03 Pareto,1,0,0
2,dominated,apple_x03 dominated,1,0,0
3,labels,-,0,0,0


wall_time_s,error_A,error_P,label
1.2,0.12,0.06,4 dt=1e-08 K=2e+06
2.1,0.08,0.041,4 dt=5e-09 K=2e+06
9.5,0.03,0.02,6 dt=5e-09 K=2e+06
120,0.01,0.006,12 dt=2.5e-09 K=2e+06


wall_time_s,error_A,error_P,label
12,0.045,0.03,6 dt=5e-09 K=8e+06
19,0.029,0.021,6 dt=2.5e-09 K=2e+06


wall_time_s,error_A,error_P,label
1.2,0.12,0.06,4 dt=1e-08 K=2e+06
2.1,0.08,0.041,4 dt=5e-09 K=2e+06
9.5,0.03,0.02,6 dt=5e-09 K=2e+06
120,0.01,0.006,12 dt=2.5e-09 K=2e+06
12,0.045,0.03,6 dt=5e-09 K=8e+06
19,0.029,0.021,6 dt=2.5e-09 K=2e+06
300,NaN,NaN,24 dt=1e-09 K=2e+06
EOF2
cat > "$d/fig_accuracy_convergence.dat" <<'EOF2'
block,kind,title,style,mark,panel
1,scene,apple_x03,1,0,0


resolution,error_A,error_area_um2,error_pressure
4,0.12,0.2,0.01
6,0.03,0.06,0.004
12,0.01,0.015,0.001
EOF2

cat > "$d/figures.csv" <<'EOF2'
name,script,section,title
fig7_apple_tissue_metrics,metrics.gp,replica,Apple tissue: normalised cell metrics against moisture (paper Fig. 7)
fig10_grape_tissue_metrics,metrics.gp,replica,Grape tissue: normalised cell metrics against moisture (paper Fig. 10)
fig_readings,readings.gp,replica,The two drying readings: A/A0 against measured moisture, with the literature
fig12_porosity,porosity.gp,replica,Porosity and pore area against moisture (paper Fig. 12)
fig_single_cell_metrics,metrics.gp,replica,Single cells: normalised cell metrics against moisture
fig_measured_moisture,moisture.gp,replica,Measured against nominal moisture
fig_tissue_mock_hexagons_0.60,tissue.gp,replica,Tissue picture: mock_hexagons at X/X0 = 0.60
fig_stability_map,stability.gp,replica,Stability map: lowest moisture each tissue sweep reached
fig_settling,settling.gp,replica,Where each dried state's steps go
fig_accuracy_cost,accuracy.gp,replica,Accuracy against cost (wall time)
fig_accuracy_convergence,convergence.gp,replica,Convergence with resolution
fig_verdict_matrix,verdicts.gp,summary,Verdict matrix: case by check group
EOF2
echo "fig_tissue_apple_missing_quick_0.30: no snapshot (made-up skip)" > "$d/figures_skipped.txt"
# The PDF's pages: the text page, then the figures in their list's order.
{ echo "name,script,kind"; echo "page_mock_01,text_page.gp,text"
  tail -n +2 "$d/figures.csv" | while IFS=, read -r name script _; do echo "$name,$script,figure"; done; } > "$d/pages.csv"
echo "mock data written to $d" >&2
