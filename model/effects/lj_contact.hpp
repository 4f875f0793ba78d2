#pragma once
// Shared loop of the Lennard-Jones contact effects: force on every particle of
// the listed families from its partners in the band lo <= r < hi, where the
// band is (0, r0) for repulsion and (r0, range r0) for attraction.
#include <cmath>

#include "../lennard_jones.hpp"
#include "effects.hpp"

namespace drycell::effects {

struct LjBand {
  double f0 = 0, r0 = 0, lo = 0, hi = 0;
};

inline void lj_gather(State& s, const Neighbours& nb, Family fam, const LjBand& band) {
  auto& p = s.p;
  const int n = p.size();
  const double lo2 = band.lo * band.lo, hi2 = band.hi * band.hi;
#pragma omp parallel for schedule(static) if (n > 2000)
  for (int i = 0; i < n; ++i) {
    const int* b = nb.begin(fam, i);
    const int* e = nb.end(fam, i);
    if (b == e) continue;
    Eigen::Vector2d F = Eigen::Vector2d::Zero();
    for (const int* q = b; q != e; ++q) {
      const Eigen::Vector2d dx = p.x.col(i) - p.x.col(*q);
      const double r2 = dx.squaredNorm();
      if (r2 >= hi2 || r2 < lo2) continue;
      F += lj::f_over_r(r2, band.f0, band.r0) * dx;
    }
    p.f.col(i) += F;
  }
}

// Energy summed once per pair (i < j) over one family.
inline double lj_energy(const State& s, const Neighbours& nb, Family fam, const LjBand& band) {
  double E = 0;
  for (int i = 0; i < s.p.size(); ++i)
    for (const int* q = nb.begin(fam, i); q != nb.end(fam, i); ++q) {
      if (fam != Family::FluidWall && *q < i) continue;
      const double r = (s.p.x.col(i) - s.p.x.col(*q)).norm();
      if (r >= band.hi || r < band.lo) continue;
      E += lj::energy(r, band.f0, band.r0);
    }
  return E;
}

// Contact stiffness limit: dt < sqrt(m / k) with k = |dF/dr| at r = 0.8 r0,
// about where turgor holds the contacts (MODEL.md section 5).
inline double lj_dt_limit(double f0, double r0, double m) {
  const double r = 0.8 * r0, d = 1e-4 * r0;
  auto F = [&](double rr) { return lj::f_over_r(rr * rr, f0, r0) * rr; };
  const double k = std::abs(F(r + d) - F(r - d)) / (2 * d);
  return std::sqrt(m / k);
}

}  // namespace drycell::effects
