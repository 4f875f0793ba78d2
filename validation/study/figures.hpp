#pragma once
// A study's figures as data (reports/study_ensemble.gp, study_tornado.gp):
// one ensemble figure per material and resolution, one tornado per material;
// write_report writes them with the list (figures.csv) study_figures.sh draws.
#include <string>
#include <vector>

#include "validation/figures/figure_data.hpp"

namespace drycell::study {

// One row of ensemble.csv: a level's mean curves at one dryness state.
struct EnsemblePoint {
  std::string material, level;
  int resolution = 0;
  double x_measured = 0;       // ensemble mean
  double mean[4], lo[4], hi[4];  // A/A0, P/P0, porosity/porosity0, pore A/A0 (95 % band)
};

// One bar of a tornado: a row of sensitivity.csv, in its (tornado) order.
struct TornadoBar {
  std::string material, level, parameter, output;
  double elasticity = 0;
};

validation::FigureSet study_figures(const std::vector<EnsemblePoint>& ensemble, const std::vector<TornadoBar>& bars);

}  // namespace drycell::study
