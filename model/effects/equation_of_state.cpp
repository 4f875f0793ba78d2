// Tait equation of state with the cell's turgor offset (paper eq. A.13):
// P = P_T + K [(rho/rho0)^7 - 1].
#include <cmath>

#include "effects.hpp"
#include "../omp_defs.hpp"

namespace drycell::effects {
namespace {

class EquationOfState final : public Effect {
 public:
  std::string_view name() const override { return "equation_of_state"; }
  Stage stage() const override { return Stage::Thermo; }
  void apply(State& s, const Neighbours&, double) override {
    const double K = s.mat.K, rho0 = s.mat.rho0;
    auto& p = s.p;
    const int nc = static_cast<int>(s.cells.size());
    // Over cells, each a contiguous run of fluid particles with one P_T: the
    // inner loop has no lookup or branch and vectorises (twice as fast as a
    // loop over every particle that tests its kind).
#pragma omp parallel for schedule(static) if (nc > kOmpCells)
    for (int k = 0; k < nc; ++k) {
      const Cell& c = s.cells[k];
      const double PT = c.P_T;
      for (int i = c.fluid_begin; i < c.fluid_begin + c.fluid_count; ++i) {
        const double q = p.rho[i] / rho0;
        const double q2 = q * q, q3 = q2 * q;
        p.pressure[i] = PT + K * (q3 * q3 * q - 1.0);
      }
    }
  }
  // Acoustic CFL: c^2 = dP/drho = 7 K/rho0 (rho/rho0)^6.
  double dt_limit(const State& s) const override {
    double qmax = 0, vmax = 0;
    for (int i = 0; i < s.p.size(); ++i) {
      if (!s.p.is_fluid(i)) continue;
      qmax = std::max(qmax, s.p.rho[i] / s.mat.rho0);
      vmax = std::max(vmax, s.p.v.col(i).norm());
    }
    const double c = std::sqrt(7.0 * s.mat.K / s.mat.rho0 * std::pow(qmax, 6));
    return 0.25 * s.h / (c + vmax);
  }
};

}  // namespace
std::unique_ptr<Effect> make_equation_of_state() { return std::make_unique<EquationOfState>(); }
}  // namespace drycell::effects
