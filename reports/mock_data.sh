#!/usr/bin/env bash
# mock_data.sh DATADIR - write plausible made-up report inputs (for testing make_report.sh only).
# Snapshots: uses real final.xyz files from /tmp/sc and /tmp/tis if they exist.
set -euo pipefail
d=${1:?usage: mock_data.sh DATADIR}
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$d"
cp /work/shared/reference/literature_points.csv /work/shared/reference/literature_trends.csv "$d"/ 2>/dev/null || true
echo "mock (made-up numbers, report test only)" > "$d/profile.txt"

awk 'BEGIN {
  OFS = ","
  print "case,material,scene,variant,resolution,x_nominal,x_measured,A,D,P,R,EL,C,iA,iD,iP,iR,iEL,iC,porosity,porosity_norm,pore_A_norm,tissue_A_norm,pressure_Pa,consistency,steps,wall_time_s,equilibrium"
  ns = split("1.0 0.8 0.6 0.4 0.3", xs, " ")
  nv = split("dense porous05 porous10 porous15 porous20", vs, " ")
  for (m = 1; m <= 2; m++) {
    mat = (m == 1) ? "apple" : "grape"; a0 = (m == 1) ? 0.70 : 0.85
    for (v = 1; v <= nv; v++) {
      p = (v - 1) * 0.05
      for (rr = 1; rr <= 2; rr++) {
        res = (rr == 1) ? "quick" : "coarse"
        if (rr == 2 && !(m == 1 && v == 1)) continue      # only apple dense also has coarse
        cs = mat "_" vs[v] "_" res
        for (s = 1; s <= ns; s++) {
          x = xs[s]; dx = 1 - x; a = a0 - 1.2 * p + (rr == 2 ? 0.05 : 0)
          A = 1 - a * dx; D = sqrt(A); P = 1 - 0.45 * a * dx; R = 1 - 0.06 * dx; EL = 1 + 0.12 * dx; C = 1 - 0.04 * dx
          if (v == 1) { por = "nan"; pn = "-nan"; pa = "nan"; ta = A }
          else { por = p * (1 - (0.5 - p) * dx); pn = por / p; pa = 1 - (a + 0.1 - p) * dx; ta = A * (1 - p) + p * pa }
          print cs, mat, "tissue", vs[v], res, x, x + 0.04 * dx, A, D, P, R, EL, C, A * 0.98 + 0.02, sqrt(A * 0.98 + 0.02), P, R, EL, C, por, pn, pa, ta, 2e5 * x, 0.01 + 0.01 * dx, 40000 + 10000 * s, 30 * s, (s == 5 && v == 3) ? 0 : 1
        }
      }
    }
    nc = split("fresh x08 x06 x04 x03", cv, " ")
    for (c = 1; c <= nc; c++) for (rr = 1; rr <= 2; rr++) {
      res = (rr == 1) ? "coarse" : "quick"
      if (rr == 2 && m == 2) continue
      cs = mat "_" cv[c] "_" res
      print cs, mat, "single_cell", cv[c], res, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0, 0, 0, 0, 0, "nan", "nan", "nan", "nan", 2e5, 0.01, 68000, 2.2, 1
      if (c == 1) continue
      x = substr(cv[c], 2) / 10; dx = 1 - x; xm = 1 - 0.4 * dx - (rr == 2 ? 0.05 : 0); a = (m == 1 ? 0.37 : 0.5) * dx
      print cs, mat, "single_cell", cv[c], res, x, xm, 1 - a, sqrt(1 - a), 1 - a / 2, 1 - 0.03 * dx, 1 + 0.01 * dx, 1 - 0.001 * dx, 0, 0, 0, 0, 0, 0, "nan", "nan", "nan", "nan", 6e4, 0.016, 58000, 2.1, 1
    }
  }
}' > "$d/sweeps.csv"

# runs.csv: one row per case
awk -F, 'NR > 1 { n[$1]++; st[$1] += $26; wt[$1] += $27; sc[$1] = $3 }
  END { print "case,particles,cells,states,steps,wall_time_s,reused"
        for (c in n) printf "%s,%d,%d,%d,%d,%.1f,%d\n", c, (sc[c] == "tissue" ? 3939 : 101), (sc[c] == "tissue" ? 39 : 1), n[c], st[c], wt[c], (c ~ /coarse/) }' "$d/sweeps.csv" |
  { read -r h; echo "$h"; sort; } > "$d/runs.csv"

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

# What the C++ derives from checks.csv (validation/report_data.cpp): verdict per group, the
# verdict matrix (worst verdict per case and group; checks without a case under one row) and
# the findings sentences. Here from the made-up checks, by the same rules.
awk -F, 'NR == 1 { print "group,required,checks,pass,fail,inconclusive,not_applicable,verdict" > G
                   print "case,group,verdict" > M; next }
  { g = $2; if (!(g in t)) og[++ng] = g; t[g]++; if ($9 == 1) r[g] = 1; n[g, $5]++
    c = ($4 ~ /^(apple|grape)_/ ? $4 : "(literature_and_claims)"); k = c "," g
    if (!(k in w) || $5 == "FAIL" || ($5 == "INCONCLUSIVE" && w[k] != "FAIL") || ($5 == "PASS" && w[k] == "NOT APPLICABLE")) { if (!(k in w)) ok[++nk] = k; w[k] = $5 } }
  END { for (i = 1; i <= ng; i++) { g = og[i]
          v = n[g, "FAIL"] ? "FAIL" : n[g, "INCONCLUSIVE"] ? "INCONCLUSIVE" : n[g, "PASS"] ? "PASS" : "NOT APPLICABLE"
          print g "," (r[g] + 0) "," t[g] "," (n[g, "PASS"] + 0) "," (n[g, "FAIL"] + 0) "," (n[g, "INCONCLUSIVE"] + 0) "," (n[g, "NOT APPLICABLE"] + 0) "," v > G }
        for (i = 1; i <= nk; i++) print ok[i] "," w[ok[i]] > M }' G="$d/group_verdicts.csv" M="$d/verdict_matrix.csv" "$d/checks.csv"
cat > "$d/findings.txt" <<'EOF'
Verdict: FAIL. 34 checks (made-up): the required checks C04 and C08 fail.
Reproduces the paper: pores shrink during drying (grape; expected < 1): 0.61.
Does not reproduce the paper: porosity resists shrinkage (apple; expected A_porous > A_dense at X/X0=0.3): 0.47 vs 0.45, by 0.02 the other way.
Drying readings: a made-up sentence long enough to wrap onto a second line of the first page of the report so that the layout of wrapped findings is exercised by the mock data as well as the short ones.
EOF

# pictures.csv: real snapshots where they exist
{
  echo "case,material,variant,x_nominal,xyz"
  for f in /tmp/sc/*/state_*/final.xyz /tmp/tis/*/state_*/final.xyz; do
    [ -f "$f" ] || continue
    c=$(basename "$(dirname "$(dirname "$f")")"); x=$(basename "$(dirname "$f")"); x=${x#state_}
    case $c in apple_x03*|grape_x03*|apple_dense*) ;; *) continue ;; esac
    echo "$c,${c%%_*},$(echo "$c" | cut -d_ -f2),$x,$f"
  done
  echo "apple_missing_quick,apple,porous20,0.30,/nonexistent/final.xyz"
} > "$d/pictures.csv"

cat > "$d/accuracy_cost.csv" <<'EOF'
case,resolution,dt_s,K_Pa,wall_time_s,steps,particles,error_A,error_P,pareto
apple_x03,coarse,5e-9,2e6,2.1,58000,101,0.080,0.041,1
apple_x03,coarse,1e-8,2e6,1.2,29000,101,0.120,0.060,1
apple_x03,quick,5e-9,2e6,9.5,58000,401,0.030,0.020,1
apple_x03,quick,2.5e-9,2e6,19,116000,401,0.029,0.021,0
apple_x03,quick,5e-9,8e6,12,70000,401,0.045,0.030,0
apple_x03,paper,2.5e-9,2e6,120,232000,1601,0.010,0.006,1
apple_x03,paper,1e-9,2e6,300,580000,1601,0.0105,0.007,0
EOF

cat > "$d/curves.csv" <<'EOF'
source,figure,material,quantity,x_over_x0,value,band
mockdigitised,Fig7a,apple,A/A0,1.0,1.0,
mockdigitised,Fig7a,apple,A/A0,0.7,0.80,0.04
mockdigitised,Fig7a,apple,A/A0,0.4,0.60,0.05
mockdigitised,Fig7a,apple,A/A0,0.1,0.45,0.05
mockdigitised,Fig7b,apple,P/P0,1.0,1.0,
mockdigitised,Fig7b,apple,P/P0,0.5,0.85,
mockdigitised,Fig7b,apple,P/P0,0.1,0.75,
EOF
echo "mock data written to $d" >&2
