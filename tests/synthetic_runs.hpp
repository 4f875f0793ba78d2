// Synthetic sweep results for the check tests: tissues whose every metric
// follows X/X0 by a stated law, so a test can break one number on purpose
// and know what each check should say.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "validation/checks.hpp"

namespace drycell::test {

// One equilibrium state: A/A0 as given, D and P its square root, R, EL and
// C moving the paper's way, porosity falling, the pores shrinking as the cells.
inline validation::StateRow synthetic_row(double x, double A, bool eq = true) {
  validation::StateRow r;
  r.x_nominal = x;
  r.x_measured = x;
  r.A = A, r.D = std::sqrt(A), r.P = std::sqrt(A), r.R = 1 - 0.1 * (1 - x), r.EL = 1 + 0.1 * (1 - x), r.C = 1 - 0.05 * (1 - x);
  r.iA = r.A, r.iD = r.D, r.iP = r.P, r.iR = r.R, r.iEL = r.EL, r.iC = r.C;
  r.porosity_norm = 1 - 0.2 * (1 - x);
  r.pore_A_norm = A;
  r.equilibrium = eq;
  r.stop_reason = eq ? "equilibrium" : "max_time";
  r.cell_consistency = {0.001, -0.002};
  return r;
}

// A quick tissue swept 1.0, 0.6, 0.3 with A/A0 = 1 - shrink (1 - X/X0).
inline validation::CaseRun synthetic_tissue(const std::string& mat, const std::string& variant, double shrink) {
  validation::CaseRun c;
  c.name = mat + "_" + variant + "_quick";
  c.material = mat, c.scene = "tissue", c.variant = variant, c.resolution = "quick";
  c.expected_states = 3;
  for (double x : {1.0, 0.6, 0.3}) c.states.push_back(synthetic_row(x, 1 - shrink * (1 - x)));
  // A measured, tight scatter (39 cells, 10 pores, +-0.002 about each mean:
  // margins of some 1e-3): with none a claim has no noise to be judged by
  // and is INCONCLUSIVE whatever the difference (judge()).
  for (auto& r : c.states) {
    const std::pair<const char*, double> cell_metrics[] = {{"A/A0", r.A},   {"D/D0", r.D},     {"P/P0", r.P},
                                                           {"R/R0", r.R},   {"EL/EL0", r.EL},  {"C/C0", r.C}};
    for (const auto& [name, mean] : cell_metrics) {
      auto& v = r.cell_norm[name];
      for (int k = 0; k < 39; ++k) v.push_back(mean + ((k % 2) ? 0.002 : -0.002));
    }
    for (int k = 0; k < 10; ++k) r.pore_A_norm_each.push_back(r.pore_A_norm + ((k % 2) ? 0.002 : -0.002));
  }
  return c;
}

// Dense, 5 % and 20 % porous tissues of both materials: porous tissue
// shrinks less, grape more than apple (the paper's claims 1 and 4).
inline std::vector<validation::CaseRun> synthetic_healthy() {
  return {synthetic_tissue("apple", "dense", 0.5), synthetic_tissue("apple", "porous05", 0.45),
          synthetic_tissue("apple", "porous20", 0.40), synthetic_tissue("grape", "dense", 0.7),
          synthetic_tissue("grape", "porous05", 0.65), synthetic_tissue("grape", "porous20", 0.6)};
}

// The first result of a group whose subject contains the text (nullptr if none).
inline const validation::CheckResult* find_check(const std::vector<validation::CheckResult>& cs,
                                                 const std::string& group, const std::string& subject) {
  for (const auto& c : cs)
    if (c.group == group && c.subject.find(subject) != std::string::npos) return &c;
  return nullptr;
}

}  // namespace drycell::test
