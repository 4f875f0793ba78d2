// The fluid's push on a cell's top and bottom faces, as a force on its wall:
// the reaction the paper's height coupling leaves out (D36, not in the paper).
//
// Under eqs. A.14-A.17 the wall's mean extension lambda sets the height
// Z = alpha(lambda) lambda Z0 and the height sets the fluid's density
// rho = rho*/Z, but no force acts back on the wall: the coupling is not the
// gradient of an energy and can do net work over a cycle. This effect adds
// -dU/dx of the fluid's internal energy U = sum m_i e(rho*_i / Z(lambda(x)))
// at fixed rho*: on every wall particle of cell c,
//   F = (S / Z) dZ/dlambda dlambda/dx,  S = sum_i m_i P_i / rho_i  (P times volume),
// with lambda = (1/n) sum_e L_e / L0_e, so each element carries a tension
// S Z0 (alpha lambda)' / (Z n L0_e) along itself.
#include <cmath>

#include "../neo_hookean.hpp"
#include "../omp_defs.hpp"
#include "effects.hpp"

namespace drycell::effects {
namespace {

// Change of the internal energy a unit mass of fluid at rho* stores under the
// Tait law with the turgor offset (eq. A.13), e(rho) = int P/rho^2 drho, when
// the height goes from Zr to Z: e = -(P_T - K) Z/rho* + K rho*^6 / (6 rho0^7 Z^6).
// Written as (Z - Zr) times a bracket, not as a difference of two energies of
// some 2e4 J/kg each, so a change of Z by 1e-9 is not lost in their rounding.
double specific_energy_change(double rho_star, double Z, double Zr, double P_T, double K, double rho0) {
  double sum = 0;  // (Zr^6 - Z^6) / (Zr - Z) = sum_k Zr^k Z^(5-k)
  for (int k = 0; k < 6; ++k) sum += std::pow(Zr, k) * std::pow(Z, 5 - k);
  const double r = rho_star / rho0, r2 = r * r, r6 = r2 * r2 * r2;
  return (Z - Zr) * (-(P_T - K) / rho_star - K * r6 / (6.0 * rho0) * sum / std::pow(Z * Zr, 6));
}

class CellHeightReaction final : public Effect {
 public:
  std::string_view name() const override { return "cell_height_reaction"; }
  void apply(State& s, const Neighbours&, double) override {
    auto& p = s.p;
    const int nc = static_cast<int>(s.cells.size());
#pragma omp parallel for schedule(static) if (nc > kOmpCells)
    for (int k = 0; k < nc; ++k) {
      const Cell& c = s.cells[k];
      double S = 0;  // sum of P times volume over the cell's fluid (J)
      for (int i = c.fluid_begin; i < c.fluid_begin + c.fluid_count; ++i) S += p.mass[i] * p.pressure[i] / p.rho[i];
      const double tension = S * s.mat.Z0 * neo_hookean::height_ratio_slope(c.lambda_mean) / (c.Z * c.wall_count);
      for (int e = 0; e < c.wall_count; ++e) {
        const int a = c.wall(e), b = c.wall(e + 1);
        const Eigen::Vector2d d = p.x.col(b) - p.x.col(a);
        const Eigen::Vector2d F = tension / (c.L0[e] * d.norm()) * d;  // dL/dx_b = d/|d|
        p.f.col(b) += F;
        p.f.col(a) -= F;
      }
    }
  }
  // The fluid's internal energy with Z taken from the wall as it stands now
  // (rho* held), less its value at the height cell_height last set (a
  // constant while the tests move particles): moving a wall particle changes
  // it only through Z.
  std::optional<double> energy(const State& s, const Neighbours&) const override {
    double U = 0;
    for (const Cell& c : s.cells) {
      double lam = 0;
      for (int e = 0; e < c.wall_count; ++e)
        lam += (s.p.x.col(c.wall(e + 1)) - s.p.x.col(c.wall(e))).norm() / c.L0[e];
      const double Z = neo_hookean::height_ratio(lam / c.wall_count) * s.mat.Z0;
      for (int i = c.fluid_begin; i < c.fluid_begin + c.fluid_count; ++i)
        U += s.p.mass[i] * specific_energy_change(s.p.rho2d[i], Z, c.Z, c.P_T, s.mat.K, s.mat.rho0);
    }
    return U;
  }
};

}  // namespace
std::unique_ptr<Effect> make_cell_height_reaction() { return std::make_unique<CellHeightReaction>(); }
}  // namespace drycell::effects
