// Osmotic mass transfer through the semi-permeable wall (paper eq. A.18):
// dm_i/dt = -(A_c L_p rho_i / n_f)(P_i + Pi), A_c = side + two faces of the
// cylindrical cell now. The density follows the mass (third term of A.14).
// With [calibration] osmosis_pressure = "cell_mean" the cell's mean pressure
// drives every particle (D25): the cell takes in the same water, but the
// particle masses stay equal instead of spreading 3-5 times within a cell.
#include <cmath>

#include "effects.hpp"
#include "../omp_defs.hpp"

namespace drycell::effects {
namespace {

double cylinder_surface(const Cell& c) { return c.perimeter * c.Z + 2.0 * c.area; }

class OsmoticMassTransfer final : public Effect {
 public:
  std::string_view name() const override { return "osmotic_mass_transfer"; }
  void apply(State& s, const Neighbours&, double) override {
    auto& p = s.p;
    const int nc = static_cast<int>(s.cells.size());
#pragma omp parallel for schedule(static) if (nc > kOmpCells)
    for (int ci = 0; ci < nc; ++ci) {
      const Cell& c = s.cells[ci];
      const double k = cylinder_surface(c) * (s.mat.L_p * s.c.osmosis_scale) / c.fluid_count;
      double P_cell = 0;
      if (s.mat.osmosis_cell_mean) {
        for (int i = c.fluid_begin; i < c.fluid_begin + c.fluid_count; ++i) P_cell += p.pressure[i];
        P_cell /= c.fluid_count;
      }
      for (int i = c.fluid_begin; i < c.fluid_begin + c.fluid_count; ++i) {
        const double P = s.mat.osmosis_cell_mean ? P_cell : p.pressure[i];
        const double dm = -k * p.rho[i] * (P + c.Pi);
        p.dmass[i] += dm;
        p.drho2d[i] += p.rho2d[i] / p.mass[i] * dm;
      }
    }
  }
  // The term relaxes pressure at rate A_c L_p (dP/drho rho) / (A Z); explicit
  // integration of that relaxation needs dt below its inverse.
  double dt_limit(const State& s) const override {
    double lim = std::numeric_limits<double>::infinity();
    for (const Cell& c : s.cells) {
      const double rate = cylinder_surface(c) * (s.mat.L_p * s.c.osmosis_scale) * 7.0 * s.mat.K / (c.area * c.Z);
      lim = std::min(lim, 1.0 / rate);
    }
    return lim;
  }
};

}  // namespace
std::unique_ptr<Effect> make_osmotic_mass_transfer() { return std::make_unique<OsmoticMassTransfer>(); }
}  // namespace drycell::effects
