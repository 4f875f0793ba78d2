#pragma once
// The simulated system: particles, the cells they form, the pectin bonds
// between cells, and the scalar fields the effects share (h, Z, drying state).
#include <vector>

#include "kernel.hpp"
#include "material.hpp"
#include "particles.hpp"

namespace drycell {

// Constants the effects use, after resolution scaling and calibration
// (docs/model-decisions.md D4, D5). Built once per scene.
struct Constants {
  double x0 = 0;        // initial particle spacing (m)
  double h0 = 0;        // initial smoothing length (m)
  double r0_wf = 0;     // wall-fluid LJ gap (m)
  double r0_ww = 0;     // wall-wall LJ gap (m)
  double r0_cc = 0;     // cell-cell LJ gap (m)
  double f0_rf = 0, f0_rw = 0, f0_a = 0, f0_rc = 0;  // LJ strengths (N m)
  double k_wc = 0;      // contraction spring per element (N/m)
  double gamma = 0;     // wall damping per element (N s/m)
  double k_b = 0;       // bending stiffness per joint (N m/rad)
  double k_pectin = 0;  // pectin spring per bond (N/m)
  double wall_stiffness = 0;  // G Z0 T0 (N)
  double relaxation_time = 0; // tau of relaxation_damping (s), from the case file
  // [run] settle = "fast" (docs/time-to-solution.md): meant to change the
  // path to each equilibrium, not where it lies (measured: pores and wrinkled
  // dried states still move); 1 is the physical dynamics.
  double viscosity_scale = 1;  // multiplies mu in viscous_force
  double osmosis_scale = 1;    // multiplies L_p in osmotic_mass_transfer
  double wall_inertia = 1;     // wall particles carry this multiple of their mass
  // [drying] ramp = "adaptive" (D32): moisture_removal takes no water from a
  // fluid particle below this rho/rho0 (the cell's total still follows X/X0);
  // 0: every particle loses the same fraction, as printed.
  double removal_density_floor = 0;
  // [run] kernel (D34): the SPH kernel of the pair table and the consistency
  // measure; the paper's quartic unless a case asks for Wendland C2.
  kernel::Kind kernel = kernel::Kind::Quartic;
};

struct Cell {
  int slot = 0;            // position in the full honeycomb (row-major)
  bool on_boundary = false;  // a slot of the tissue outline (or a single cell)
  int wall_begin = 0, wall_count = 0;
  int fluid_begin = 0, fluid_count = 0;
  double Z = 0, Z_prev = 0, dZdt = 0;  // cell height and its rate
  double P_T = 0;      // turgor offset of the EOS now (Pa)
  double Pi = 0;       // osmotic potential now (Pa)
  double x_over_x0 = 1;  // dryness X/X0 the cell is driven to now
  double dx_dt = 0;      // its rate while a drying ramp runs (1/s)
  double wait = 0;       // adaptive ramp: time its water removal has waited on the density floor (s)
  double wait_density_start = 0;  // its fluid's mean rho/rho0 when that wait began (did the wall close since?)
  std::vector<double> L0;        // undeformed element lengths; element e = (e, e+1)
  std::vector<double> L_turgid;  // L'0: element lengths at fresh equilibrium
  std::vector<double> theta0;    // reference external angle at each wall particle
  double wall_mass_fresh = 0;    // per wall particle (kg)
  std::vector<double> fluid_mass_fresh;  // per fluid particle (kg), fresh equilibrium
  // Geometry refreshed once per step before the effects run.
  double area = 0, perimeter = 0, lambda_mean = 1;
  int wall(int e) const { return wall_begin + ((e % wall_count) + wall_count) % wall_count; }
};

struct PectinBond {
  int k = 0, m = 0;     // wall particles of two different cells
  double rest = 0;      // initial gap (m)
};

// A pore is a removed cell: its boundary is the run of neighbour-cell wall
// particles that faced the removed cell at set-up, in counter-clockwise order.
struct Pore {
  int slot = 0;
  std::vector<int> boundary;
};

struct State {
  Particles p;
  std::vector<Cell> cells;
  std::vector<PectinBond> pectin;
  std::vector<Pore> pores;
  std::vector<int> outline;  // outer wall particles of the tissue, counter-clockwise
  Material mat;
  Constants c;
  double h = 0;            // smoothing length now (m)
  double D_setup = 0;      // mean equivalent diameter of the set-up hexagons (m)
  double time = 0;         // simulated time (s)
  long step = 0;
  double mass_transferred = 0;  // integral of every fluid dm/dt so far (kg): the mass balance
  int n_fluid() const;
  int n_wall() const;
  // Mean 2-D fluid particle area m/rho* (cell by cell, particles in index
  // order: the same sum at any thread count); 0 without fluid.
  double mean_fluid_area() const;
};

// The wall-fluid LJ band (repulsion below r0_wf, attraction to
// attraction_range r0_wf, D6): the fluid within it of a wall particle of its
// cell feels the wall; osmosis_pressure = "bulk_mean" averages the rest.
inline double osmosis_wall_band(const State& s) { return s.mat.attraction_range * s.c.r0_wf; }

}  // namespace drycell
