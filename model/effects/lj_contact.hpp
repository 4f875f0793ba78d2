#pragma once
// Shared loop of the Lennard-Jones contact effects: force on every particle of
// the listed families from its partners in the band lo <= r < hi, where the
// band is (0, r0) for repulsion and (r0, range r0) for attraction.
#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <vector>
#include <limits>

#include "../lennard_jones.hpp"
#include "effects.hpp"
#include "../omp_defs.hpp"

namespace drycell::effects {

struct LjBand {
  double f0 = 0, r0 = 0, lo = 0, hi = 0;
  bool taper = false;  // attraction: smooth switch-off to zero force at hi
};

// Scalar force/r in the band. The attraction is multiplied by
// S = (1 - u^2)^2, u = (r - lo)/(hi - lo): the force is continuous at both
// ends of the band (a jump at the cut-off heats particles that cross it).
inline double band_f_over_r(double r2, const LjBand& b) {
  double f = lj::f_over_r(r2, b.f0, b.r0);
  if (b.taper) {
    const double u = (std::sqrt(r2) - b.lo) / (b.hi - b.lo);
    const double w = 1.0 - u * u;
    f *= w * w;
  }
  return f;
}

// Pair energy with -dE/dr = force: E(r) = integral from r to hi of the force
// magnitude (Gauss-Legendre); E(hi) = 0.
inline double band_energy(double r, const LjBand& b) {
  if (!b.taper) return lj::energy(r, b.f0, b.r0) - (b.lo > 0 ? lj::energy(b.hi, b.f0, b.r0) : 0.0);
  static const double xg[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
  static const double wg[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
  const double mid = 0.5 * (r + b.hi), half = 0.5 * (b.hi - r);
  double sum = 0;
  for (int k = 0; k < 4; ++k)
    for (double sg : {-1.0, 1.0}) {
      const double q = mid + sg * half * xg[k];
      sum += wg[k] * band_f_over_r(q * q, b) * q;
    }
  return sum * half;
}

// Forces of one or more families in one parallel region, each family a loop
// over the particles that have partners in it (its owners), in the order
// given: f_i gets the same sums in the same order as with one region per family.
inline void lj_gather(State& s, const Neighbours& nb, std::initializer_list<Family> fams, const LjBand& band) {
  auto& p = s.p;
  const double lo2 = band.lo * band.lo, hi2 = band.hi * band.hi;
  auto gather = [&](Family fam, int i) {
    Eigen::Vector2d F = Eigen::Vector2d::Zero();
    for (const int* j = nb.begin(fam, i); j != nb.end(fam, i); ++j) {
      const Eigen::Vector2d dx = p.x.col(i) - p.x.col(*j);
      const double r2 = dx.squaredNorm();
      if (r2 >= hi2 || r2 < lo2) continue;
      F += band_f_over_r(r2, band) * dx;
    }
    p.f.col(i) += F;
  };
  int work = 0;
  for (const Family fam : fams) work += static_cast<int>(nb.owners(fam).size());
  if (work <= kOmpContactOwnersSerial) {  // a single cell: no OpenMP constructs at all (their cost shows there)
    for (const Family fam : fams)
      for (const int i : nb.owners(fam)) gather(fam, i);
    return;
  }
#pragma omp parallel
  for (const Family fam : fams) {
    const std::vector<int>& own = nb.owners(fam);
    const int m = static_cast<int>(own.size());
#pragma omp for schedule(static)
    for (int q = 0; q < m; ++q) gather(fam, own[q]);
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
      E += band_energy(r, band);
    }
  return E;
}

// Lightest wall particle (wall masses fall with drying).
inline double min_wall_mass(const State& s) {
  double m = std::numeric_limits<double>::infinity();
  for (int i = 0; i < s.p.size(); ++i)
    if (!s.p.is_fluid(i)) m = std::min(m, s.p.mass[i]);
  return m;
}

// Contact stiffness limit: dt < sqrt(m / k) with k = |dF/dr| at r = 0.8 r0,
// about where turgor holds the contacts (docs/model-decisions.md D14a, D18).
inline double lj_dt_limit(double f0, double r0, double m) {
  const double r = 0.8 * r0, d = 1e-4 * r0;
  auto F = [&](double rr) { return lj::f_over_r(rr * rr, f0, r0) * rr; };
  const double k = std::abs(F(r + d) - F(r - d)) / (2 * d);
  return std::sqrt(m / k);
}

}  // namespace drycell::effects
