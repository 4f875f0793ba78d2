// Osmotic mass transfer through the semi-permeable wall (paper eq. A.18):
// dm_i/dt = -(A_c L_p rho_i / n_f)(P_i + Pi), A_c = side + two faces of the
// cylindrical cell now. The density follows the mass (third term of A.14).
// With [calibration] osmosis_pressure = "cell_mean" the cell's mean pressure
// drives every particle (D25): the cell takes in the same water, but the
// particle masses stay equal instead of spreading 3-5 times within a cell.
// "bulk_mean" (the library's) takes the mean over the cell's bulk fluid,
// the particles no wall-fluid LJ force reaches: the wall compresses the ring
// in LJ contact (400 kPa against 140 kPa inside, fresh apple cell), so the
// cell mean stops the inflation with the bulk, which is what the wall
// carries (Young-Laplace), 30 % below the turgor -Pi.
#include <cmath>

#include "effects.hpp"
#include "../omp_defs.hpp"

namespace drycell::effects {
namespace {

double cylinder_surface(const Cell& c) { return c.perimeter * c.Z + 2.0 * c.area; }

// Fluid particle i within the band of a wall particle of its cell.
bool touches_wall(const State& s, const Neighbours& nb, int i, double band2) {
  for (const int* k = nb.begin(Family::FluidWall, i); k != nb.end(Family::FluidWall, i); ++k)
    if ((s.p.x.col(*k) - s.p.x.col(i)).squaredNorm() <= band2) return true;
  return false;
}

class OsmoticMassTransfer final : public Effect {
 public:
  std::string_view name() const override { return "osmotic_mass_transfer"; }
  void request(NeighbourRequest& req, const State& s) const override {
    if (s.mat.osmosis_pressure == Material::OsmosisPressure::BulkMean) req.want(Family::FluidWall, osmosis_wall_band(s));
  }
  void apply(State& s, const Neighbours& nb, double) override {
    using O = Material::OsmosisPressure;
    const O law = s.mat.osmosis_pressure;
    const double band2 = osmosis_wall_band(s) * osmosis_wall_band(s);
    auto& p = s.p;
    const int nc = static_cast<int>(s.cells.size());
#pragma omp parallel for schedule(static) if (nc > kOmpCells)
    for (int ci = 0; ci < nc; ++ci) {
      const Cell& c = s.cells[ci];
      const double k = cylinder_surface(c) * (s.mat.L_p * s.c.osmosis_scale) / c.fluid_count;
      double P_cell = 0;
      if (law == O::CellMean) {
        for (int i = c.fluid_begin; i < c.fluid_begin + c.fluid_count; ++i) P_cell += p.pressure[i];
        P_cell /= c.fluid_count;
      } else if (law == O::BulkMean) {
        double sum = 0, all = 0;
        int n = 0;
        for (int i = c.fluid_begin; i < c.fluid_begin + c.fluid_count; ++i) {
          all += p.pressure[i];
          if (!touches_wall(s, nb, i, band2)) sum += p.pressure[i], ++n;
        }
        // A cell too small to have a bulk (no particle clear of the band)
        // falls back on its mean.
        P_cell = n ? sum / n : all / c.fluid_count;
      }
      for (int i = c.fluid_begin; i < c.fluid_begin + c.fluid_count; ++i) {
        const double P = law == O::Particle ? p.pressure[i] : P_cell;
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
