#pragma once
// OpenMP size thresholds (the way DualSPHysics names them in OmpDefs.h): a
// loop runs in parallel only above its threshold, where the work outweighs
// the cost of a parallel region. Results do not depend on them: every loop
// sums in a fixed order whatever the thread count (docs/architecture.md), so
// tuning a value changes timings only (bench/README.md measures them).
namespace drycell {

// Loops over particles with pair work or several flops each (force and
// density gathers, neighbour-list builds, per-particle set-up of a force).
inline constexpr int kOmpParticles = 2000;
// Streaming loops with a few flops per particle (the integrator's kick and
// drift, relaxation damping): worth a parallel region only when larger.
inline constexpr int kOmpParticlesLight = 4000;
// Loops over cells (wall rings, per-cell equation of state and osmosis).
inline constexpr int kOmpCells = 4;
// Measurement of cells (polygon, pressure, consistency: heavy per cell,
// scheduled dynamically): parallel for more than one cell.
inline constexpr int kOmpCellsMeasure = 1;
// Lennard-Jones wall contacts: serial up to this many owners over all the
// contact families (a single cell), with no OpenMP construct at all.
inline constexpr int kOmpContactOwnersSerial = 1000;

}  // namespace drycell
