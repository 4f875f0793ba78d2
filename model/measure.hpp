#pragma once
// Measurements (the paper's metrics; docs/model-decisions.md D14, D20, D28): per-cell shape metrics from the closed
// wall polygon, cell pressure and fluid mass, kinetic energy and the SPH
// zeroth-order consistency error.
#include <vector>

#include "neighbours.hpp"
#include "state.hpp"

namespace drycell {

struct Shape {
  double A = 0;       // area (shoelace), m^2
  double P = 0;       // perimeter, m
  double D = 0;       // equivalent-circle ("Feret" in the paper) diameter sqrt(4A/pi)
  double R = 0;       // roundness 4 pi A / P^2
  double major = 0, minor = 0;  // axes of the equivalent ellipse (second moments)
  double EL = 0;      // elongation major/minor
  double C = 0;       // compactness D/major
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
};

Shape polygon_shape(const std::vector<Eigen::Vector2d>& pts);
std::vector<Eigen::Vector2d> wall_polygon(const State& s, int cell);
bool point_in_polygon(const Eigen::Vector2d& q, const std::vector<Eigen::Vector2d>& poly);
double distance_to_polygon(const Eigen::Vector2d& q, const std::vector<Eigen::Vector2d>& poly);

struct Consistency {
  // e_i = sum_j (m_j / rho*_j) W_ij - 1 over the fluid of the cell, self included;
  // "interior" keeps particles whose whole support (2h) lies inside the wall.
  double mean_all = 0, mean_interior = 0, min_all = 0, max_all = 0, min_interior = 0, max_interior = 0;
  // Sample standard deviation of e_i over the interior particles (NaN below
  // two): with n_interior it says how well the mean is determined.
  double sd_interior = 0;
  int n_interior = 0;
};

// How regular the cell's fluid is (docs/consistency.md): what the
// consistency error is made of, measured instead of guessed.
struct FluidOrder {
  double fill = 0;            // sum_i m_i/rho*_i over the wall polygon's area (1: fluid fills the cell)
  double nearest_ratio = 0;   // mean nearest-fluid-neighbour distance / sqrt(mean m/rho*) (lattice ~1, pairs << 1)
  double mass_spread = 0;     // largest / smallest fluid particle mass
  double h_over_spacing = 0;  // h / sqrt(mean m/rho*) (h0/x0 = 1.2 at set-up)
};

struct CellMetrics {
  int cell = 0;
  Shape shape;
  double pressure = 0;    // mean fluid pressure (Pa)
  // The pressure the osmotic law drives to -Pi (D25): the mean of the bulk
  // fluid under osmosis_pressure = "bulk_mean", else the mean above.
  double turgor_pressure = 0;
  double fluid_mass = 0;  // kg
  double Z = 0;           // cell height (m)
  Consistency consistency;
  FluidOrder order;  // with the consistency only
};

struct PoreMetrics {
  int slot = 0;
  double A = 0, P = 0;  // area and perimeter of the polygon of its boundary walls
};

struct SystemMetrics {
  std::vector<CellMetrics> cells;
  std::vector<PoreMetrics> pores;
  double tissue_area = 0;  // area inside the tissue outline (0 for a single cell)
  double porosity = 0;     // sum of pore areas / tissue area
  double kinetic_energy = 0;  // J
  double fluid_mass = 0;      // kg, all cells
  double wall_mass = 0;       // kg, all cells
  double mean_pressure = 0;   // mean over cells of cell mean pressure
  double mean_residual = 0;   // mean over cells of |P_turgor + Pi| / |Pi|
  double v_rms = 0;           // rms particle speed (m/s)
};

Consistency consistency_error(const State& s, const Neighbours& nb, int cell);
FluidOrder fluid_order(const State& s, const Neighbours& nb, int cell);
CellMetrics measure_cell(const State& s, const Neighbours& nb, int cell, bool with_consistency);
SystemMetrics measure(const State& s, const Neighbours& nb, bool with_consistency);

// Refresh the per-cell geometry the effects share (area, perimeter, lambda).
void update_cell_geometry(State& s);

}  // namespace drycell
