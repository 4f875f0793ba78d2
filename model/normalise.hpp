#pragma once
// Normalised metrics (A/A0, D/D0, P/P0, R/R0, EL/EL0, C/C0) against the fresh
// equilibrium: the mean over cells of each cell's own ratio.
#include "measure.hpp"

namespace drycell {

struct Normalised {
  double A = 0, D = 0, P = 0, R = 0, EL = 0, C = 0;
  double x_measured = 0;  // fluid mass now / fluid mass at fresh equilibrium
  int n_cells = 0;  // 0: every field NaN
};

struct MeanShape {
  double A = 0, D = 0, P = 0, R = 0, EL = 0, C = 0;
};

// Cells taken: all, or only those off the tissue boundary (interior_only).
Normalised normalise(const SystemMetrics& now, const SystemMetrics& fresh, const State& s, bool interior_only);
MeanShape mean_shape(const SystemMetrics& m);

}  // namespace drycell
