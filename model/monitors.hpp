#pragma once
// Watches a run: the equilibrium detector (turgor equilibrium with numeric
// criteria) and the stability guard (non-finite values, fluid outside its
// wall, cells inside each other, density or height out of a sane band).
#include <string>
#include <vector>

#include "measure.hpp"
#include "state.hpp"

namespace drycell {

struct EquilibriumCriteria {
  double window = 1e-5;       // s of simulated time between comparisons
  int windows = 2;            // consecutive windows that must all pass
  double pressure_tol = 0.01; // max over cells |P + Pi|/|Pi| (osmosis on), else change/P_T
  double mass_tol = 1e-4;     // |dM/M| between the means of consecutive windows
  double area_tol = 1e-4;     // max over cells |dA/A| between the means of consecutive windows
  double speed_tol = 2e-3;    // rms drift speed of the wall particles over one window (m/s)
};

struct EquilibriumReport {
  double pressure = 0, mass = 0, area = 0, speed = 0;  // each measure / its tolerance
  double fluid_drift = 0;  // rms fluid drift (m/s), reported, not a criterion
  double distance = 0;  // the largest: <= 1 means this window passes
  int pressure_cell = -1, area_cell = -1;  // the cells that set those two measures (where a state fails to settle)
};

class EquilibriumDetector {
 public:
  EquilibriumDetector(EquilibriumCriteria c, bool osmosis) : c_(c), osmosis_(osmosis) {}
  // Feed the metrics at time t; returns true at the end of a window, with the report filled.
  bool sample(double t, const State& s, const SystemMetrics& m, EquilibriumReport& out);
  bool reached() const { return passed_ >= c_.windows; }
  const EquilibriumReport& last() const { return last_; }
  void allow(bool yes) { allowed_ = yes; if (!yes) passed_ = 0; }
  // Everything the detector has accumulated, as numbers, for checkpoints.
  std::vector<double> save() const;
  void load(const std::vector<double>& v);

 private:
  EquilibriumCriteria c_;
  bool osmosis_;
  bool have_start_ = false, have_prev_ = false, allowed_ = true;
  double t_prev_ = 0, M_prev_ = 0;
  std::vector<double> A_prev_, P_prev_;      // previous window's means
  std::vector<double> sumA_, sumP_;          // this window's running sums
  double sumM_ = 0;
  int nsum_ = 0;
  Eigen::Matrix2Xd x_prev_;
  int passed_ = 0;
  EquilibriumReport last_{1e30, 1e30, 1e30, 1e30, 1e30};
};

struct StabilityLimits {
  double rho_low = 0.8, rho_high = 1.25;  // rho/rho0 band
  double Z_low = 0.5, Z_high = 2.0;       // Z/Z0 band
  bool check_escape = true;
  double mach_max = 0.1;  // max particle speed / sound speed: weakly compressible SPH holds below ~0.1
};

struct Diagnostic {
  bool unstable = false;
  std::string check;    // which guard fired
  long step = 0;
  double time = 0;
  int cell = -1, particle = -1;
  double value = 0;
  std::string message;  // one line with the numbers
};

Diagnostic check_stability(const State& s, const StabilityLimits& lim);

}  // namespace drycell
