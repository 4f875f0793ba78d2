#pragma once
// The accuracy study's two figures as data (reports/accuracy.gp,
// reports/convergence.gp): accuracy against cost and convergence with
// resolution, from the rows of accuracy_cost.csv.
#include <string>
#include <vector>

#include "validation/figures/figure_data.hpp"

namespace drycell::accuracy {

// One run of the study at its driest state (a row of accuracy_cost.csv).
struct CostPoint {
  std::string scene, ladder;
  int resolution = 0;
  double dt_s = 0, K_Pa = 0, wall_time = 0;
  double error_A = 0, error_P = 0, error_area = 0, error_pressure = 0;
  bool reference = false, pareto = false;
  std::string settle = "dynamics";
};

// fig_accuracy_cost and fig_accuracy_convergence, always both (an empty one
// draws empty axes); `drawable` says whether each has a point to draw.
std::vector<validation::Figure> accuracy_figures(const std::vector<CostPoint>& points, std::vector<bool>& drawable);

}  // namespace drycell::accuracy
