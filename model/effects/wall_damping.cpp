// Wall damping (paper eq. A.4): a dashpot between ring neighbours,
// F_k = -gamma (v_k - v_j) for j = k-1, k+1.
#include "effects.hpp"
#include "../omp_defs.hpp"

namespace drycell::effects {
namespace {

class WallDamping final : public Effect {
 public:
  std::string_view name() const override { return "wall_damping"; }
  void apply(State& s, const Neighbours&, double) override {
    const double g = s.c.gamma;
    const int nc = static_cast<int>(s.cells.size());
#pragma omp parallel for schedule(static) if (nc > kOmpCells)
    for (int ci = 0; ci < nc; ++ci) {
      const Cell& c = s.cells[ci];
      for (int e = 0; e < c.wall_count; ++e) {
        const int a = c.wall(e), b = c.wall(e + 1);
        const Eigen::Vector2d F = -g * (s.p.v.col(a) - s.p.v.col(b));  // on a
        s.p.f.col(a) += F;
        s.p.f.col(b) -= F;
      }
    }
  }
  // Explicit dashpot: dt < m / (2 gamma) per neighbour pair (two per particle).
  double dt_limit(const State& s) const override {
    double m = std::numeric_limits<double>::infinity();
    for (const Cell& c : s.cells)
      for (int e = 0; e < c.wall_count; ++e) m = std::min(m, s.p.mass[c.wall(e)]);
    return m / (4.0 * s.c.gamma);
  }
};

}  // namespace
std::unique_ptr<Effect> make_wall_damping() { return std::make_unique<WallDamping>(); }
}  // namespace drycell::effects
