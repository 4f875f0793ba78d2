#include "size_estimate.hpp"

#include <cmath>
#include <cstdio>

namespace drycell {

namespace {
// Peak resident memory of a sweep = kBaseBytes + particles x kBytesPerParticle
// + neighbour-list entries x kBytesPerPair. The peak is a dried state's
// checkpoint: the run then holds the fresh reference, the running state, its
// copy for the checkpoint and the checkpoint's bytes. Fitted (2026-12-24,
// program with single-copy checkpoints) on each run's summary.json
// `memory.peak_rss_MiB` in its first dried state, checkpointing every 1,000
// steps: 39 cells at 6 a side 9.9 MiB (estimate 10.4), at 16 a side 42.2 MiB
// (42.4), 161 cells at 16 a side 157.9 MiB (159); docs/case-files.md.
constexpr double kBaseBytes = 5.0 * 1024 * 1024;  // the program and its libraries
constexpr double kBytesPerParticle = 930;
// Per neighbour-list entry: partner index, SPH partner, kernel factor and the
// pair's distance (fluid_cohesion reads it). The estimate's entries are an
// upper bound of the set-up's (test CaseLimits.TheEstimateMatchesTheSetUp)
// and of a dried state's (the 39-cell paper tissue: 532,000 in its 0.8
// state, 526,000 in 0.6, 624,000 estimated).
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
  e.bytes = kBaseBytes + e.particles * kBytesPerParticle + e.pairs * kBytesPerPair;
  return e;
}

std::string SizeEstimate::text() const {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%.4g cells, %.4g particles, %.3g neighbour pairs, %.3g MiB", cells, particles,
                pairs, bytes / (1024.0 * 1024.0));
  return buf;
}

}  // namespace drycell
