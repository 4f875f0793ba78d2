#include "size_estimate.hpp"

#include <cmath>
#include <cstdio>

namespace drycell {

namespace {
// Bytes a particle costs in a run besides its neighbour lists: its fields, the
// copies the sweep keeps (fresh reference, last good state for the guard,
// checkpoint) and the measurement scratch. Calibrated on peak RSS (December
// 2026): a 20 x 20-cell tissue at 16 a side, 267,000 particles, 248 MB
// (estimate 251 MiB); the 39-cell paper tissue, 26,000 particles, 31 MB.
constexpr double kBytesPerParticle = 600;
// Per neighbour-list entry: partner index, SPH partner, kernel factor and
// (since 0942194) the pair's distance, which fluid_cohesion reads. A dried
// state keeps more entries than this counts (its walls and fluid pack closer
// inside lists of the set-up cut-offs): the 39-cell paper tissue peaked at
// 37 MB fresh and 61 MB in its 0.6 state (2026-12-24).
constexpr double kBytesPerPair = 24;
}  // namespace

SizeEstimate estimate_size(const Material& m, long per_side, double fluid_gap, double cells) {
  SizeEstimate e;
  const double k = static_cast<double>(per_side);
  // The fluid fills the hexagon shrunk by the gap: side (k - 2 gap / sqrt 3) x0,
  // one particle per x0^2 of its area (3 sqrt 3 / 2) side^2.
  const double side_in = std::max(0.0, k - 2.0 * fluid_gap / std::sqrt(3.0));
  const double fluid = 1.5 * std::sqrt(3.0) * side_in * side_in;
  e.cells = cells;
  e.particles = cells * (6.0 * k + fluid);
  // Fluid partners lie within 2h plus the skin (0.3 h0): pi (2.3 h0/x0)^2 each.
  const double reach = 2.3 * m.h0_factor;
  e.pairs = e.particles * M_PI * reach * reach;
  e.bytes = e.particles * kBytesPerParticle + e.pairs * kBytesPerPair;
  return e;
}

std::string SizeEstimate::text() const {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%.4g cells, %.4g particles, %.3g neighbour pairs, %.3g MiB", cells, particles,
                pairs, bytes / (1024.0 * 1024.0));
  return buf;
}

}  // namespace drycell
