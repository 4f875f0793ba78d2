// Artificial stress against the tensile instability (Monaghan 2000, J.
// Comput. Phys. 159, 290; Gray, Monaghan & Swift 2001), not in the paper:
// F_i = -m_i sum_j m_j (R_i + R_j) f_ij^4 (1/Z) grad_i W_ij,
// f_ij = W(r_ij)/W(dp), R_i = 0.2 |P_i|/rho_i^2 where P_i < 0, else 0;
// dp the fluid's own mean spacing sqrt(m/rho*). A dried cell sits at
// P ~ 0, and SPH in tension with ~20 neighbours is unstable (W'' > 0 at the
// nearest neighbour, Swegle et al. 1995): the fluid clumps into pairs
// (docs/consistency.md). The term is short-ranged (f^4) and vanishes in
// compression, so the fresh, turgid state is unchanged.
#include <cmath>
#include <limits>
#include <vector>

#include "../kernel.hpp"
#include "effects.hpp"
#include "../omp_defs.hpp"

namespace drycell::effects {
namespace {

constexpr double kEpsilon = 0.2;  // Monaghan's value for fluids in tension
constexpr int kExponent = 4;

class ArtificialStress final : public Effect {
 public:
  std::string_view name() const override { return "artificial_stress"; }
  void request(NeighbourRequest& req, const State& s) const override {
    req.want(Family::FluidFluid, 2.0 * s.h);
  }
  void apply(State& s, const Neighbours& nb, double) override {
    auto& p = s.p;
    const int n = p.size();
    const double v = s.mean_fluid_area();
    if (v == 0) return;
    R_.assign(n, 0.0);
    for (int i = 0; i < n; ++i)
      if (p.is_fluid(i) && p.pressure[i] < 0) R_[i] = kEpsilon * -p.pressure[i] / (p.rho[i] * p.rho[i]);
    const double inv_Wdp = 1.0 / kernel::W(std::sqrt(v), s.h, s.c.kernel);
#pragma omp parallel for schedule(static) if (n > kOmpParticles)
    for (int i = 0; i < n; ++i) {
      const int m = nb.sph_count(i);
      if (m == 0) continue;
      const int* J = nb.sph_j(i);
      const double* F = nb.sph_F(i);
      Eigen::Vector2d acc = Eigen::Vector2d::Zero();
      for (int k = 0; k < m; ++k) {
        const int j = J[k];
        const double Rij = R_[i] + R_[j];
        if (Rij == 0.0) continue;
        const Eigen::Vector2d d = p.x.col(i) - p.x.col(j);
        double f = kernel::W(d.norm(), s.h, s.c.kernel) * inv_Wdp;
        f *= f;
        f *= f;  // f^4
        acc += (p.mass[j] * Rij * f * F[k]) * d;
      }
      p.f.col(i) -= p.mass[i] / s.cells[p.cell[i]].Z * acc;
    }
  }

  // The term stiffens close pairs in tension like a sound speed
  // c^2 ~ 4 f_max^4 eps |P|/rho (f_max = W(0)/W(dp), the pair force's slope
  // at r -> 0): the acoustic limit 0.25 h/c with that speed.
  double dt_limit(const State& s) const override {
    double pmin = 0, rho = 0;
    for (int i = 0; i < s.p.size(); ++i)
      if (s.p.is_fluid(i) && s.p.pressure[i] < pmin) pmin = s.p.pressure[i], rho = s.p.rho[i];
    const double v = s.mean_fluid_area();
    if (v == 0 || pmin == 0) return std::numeric_limits<double>::infinity();
    const double f = kernel::W(0.0, s.h, s.c.kernel) / kernel::W(std::sqrt(v), s.h, s.c.kernel);
    const double c2 = 4.0 * f * f * f * f * kEpsilon * -pmin / rho;
    return 0.25 * s.h / std::sqrt(c2);
  }

 private:
  std::vector<double> R_;
};

static_assert(kExponent == 4, "apply() computes f^4 by two squarings");

}  // namespace
std::unique_ptr<Effect> make_artificial_stress() { return std::make_unique<ArtificialStress>(); }
}  // namespace drycell::effects
