// Wall bending stiffness (paper eq. A.7). Each joint k carries the moment
// M = k_b tan(dtheta/2), dtheta the change of the external angle at k from
// its reference; it derives from E = -2 k_b ln cos(dtheta/2), so the forces are
// -dE/dx: magnitude M/L on the two neighbours, normal to their elements, and
// the opposite sum on k, which makes the net force zero (decision D7).
#include <cmath>

#include <limits>

#include "effects.hpp"
#include "../omp_defs.hpp"

namespace drycell::effects {
namespace {

inline Eigen::Vector2d perp(const Eigen::Vector2d& e) { return {-e.y(), e.x()}; }

// Signed external (turning) angle at the joint between e1 (into k) and e2 (out of k).
inline double turning(const Eigen::Vector2d& e1, const Eigen::Vector2d& e2) {
  return std::atan2(e1.x() * e2.y() - e1.y() * e2.x(), e1.dot(e2));
}

inline double wrap(double a) { return std::remainder(a, 2.0 * M_PI); }

class WallBending final : public Effect {
 public:
  std::string_view name() const override { return "wall_bending"; }
  void apply(State& s, const Neighbours&, double) override {
    const double kb = s.c.k_b;
    const int nc = static_cast<int>(s.cells.size());
#pragma omp parallel for schedule(static) if (nc > kOmpCells)
    for (int ci = 0; ci < nc; ++ci) {
      const Cell& c = s.cells[ci];
      for (int q = 0; q < c.wall_count; ++q) {
        const int km = c.wall(q - 1), k = c.wall(q), kp = c.wall(q + 1);
        const Eigen::Vector2d e1 = s.p.x.col(k) - s.p.x.col(km), e2 = s.p.x.col(kp) - s.p.x.col(k);
        const double dth = wrap(turning(e1, e2) - c.theta0[q]);
        const double M = kb * std::tan(0.5 * dth);  // dE/dtheta
        // dtheta/dx_{k+1} = perp(e2)/|e2|^2, dtheta/dx_{k-1} = perp(e1)/|e1|^2.
        const Eigen::Vector2d g_next = perp(e2) / e2.squaredNorm();
        const Eigen::Vector2d g_prev = perp(e1) / e1.squaredNorm();
        s.p.f.col(kp) -= M * g_next;
        s.p.f.col(km) -= M * g_prev;
        s.p.f.col(k) += M * (g_next + g_prev);
      }
    }
  }
  std::optional<double> energy(const State& s, const Neighbours&) const override {
    double E = 0;
    for (const Cell& c : s.cells)
      for (int q = 0; q < c.wall_count; ++q) {
        const Eigen::Vector2d e1 = s.p.x.col(c.wall(q)) - s.p.x.col(c.wall(q - 1));
        const Eigen::Vector2d e2 = s.p.x.col(c.wall(q + 1)) - s.p.x.col(c.wall(q));
        const double dth = wrap(turning(e1, e2) - c.theta0[q]);
        E += -2.0 * s.c.k_b * std::log(std::cos(0.5 * dth));
      }
    return E;
  }
  // A joint displaced by dx turns by ~2 dx/L, against dM/dtheta = k_b/2 at
  // small angles: an effective spring 2 k_b / L^2 on the wall particle mass.
  bool wall_spring() const override { return true; }
  double dt_limit(const State& s) const override {
    double lim = std::numeric_limits<double>::infinity();
    for (const Cell& c : s.cells)
      for (int e = 0; e < c.wall_count; ++e) {
        const double L = (s.p.x.col(c.wall(e + 1)) - s.p.x.col(c.wall(e))).norm();
        lim = std::min(lim, std::sqrt(s.p.mass[c.wall(e)] * L * L / (2.0 * s.c.k_b)));
      }
    return lim;
  }
};

}  // namespace
std::unique_ptr<Effect> make_wall_bending() { return std::make_unique<WallBending>(); }
}  // namespace drycell::effects
