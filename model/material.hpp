#pragma once
// Material parameters (paper Tables 1 and 2), SI units. Values come from
// cases/materials/*.toml; nothing here has a default that stands for a material.
#include <string>

namespace drycell {

struct Material {
  std::string name;
  double D0 = 0;          // initial cell diameter: hexagon vertex to vertex (m)
  double Z0 = 0;          // initial cell height (m)
  double T0 = 0;          // wall thickness (m)
  double Tp = 0;          // pectin layer thickness (m)
  double k_pectin = 0;    // pectin spring stiffness (N/m), at reference spacing
  double G = 0;           // wall shear modulus (Pa)
  double a = 0, b = 0;    // wall contraction factors
  double P_T = 0;         // fresh turgor pressure (Pa)
  double Pi = 0;          // fresh osmotic potential (Pa, negative)
  double mu = 0;          // fluid viscosity (Pa s)
  double rho0 = 0;        // fluid reference density (kg/m^3)
  double L_p = 0;         // wall permeability (m Pa^-1 s^-1)
  double k_b = 0;         // bending stiffness (N m / rad), at reference spacing
  double gamma = 0;       // wall damping (N s/m), at reference spacing
  double K = 0;           // fluid compression modulus (Pa)
  double k_wc = 0;        // wall contraction coefficient (N/m), at reference spacing
  double f0_rf = 0;       // LJ wall-fluid repulsion (N m), at reference spacing
  double f0_rw = 0;       // LJ wall-wall repulsion (N m)
  double f0_a = 0;        // LJ wall-fluid attraction (N m)
  double f0_rc = 0;       // LJ cell-cell repulsion (N m)
  double h0_factor = 0;   // h0 = h0_factor * x0
  double rho_wall = 0;    // wall material density (kg/m^3) - not in the paper
  // Calibration and scaling decisions (docs/model-decisions.md D4, D5).
  double lj_calibration = 1;      // multiplies every f0 (paper values leak in SI)
  int reference_per_side = 16;    // the resolution the per-pair constants belong to
  bool resolution_scaling = true; // rescale per-pair constants to other resolutions
  double attraction_range = 1.5;  // attraction acts for r0 < r <= range * r0
  double wall_dry_fraction = 0;   // fraction of wall mass that does not dry away
  // What pressure drives osmosis (eq. A.18, decision D25): each particle's
  // own (as printed), the cell's mean, or the mean of its bulk fluid (the
  // particles no wall force reaches): the last two keep the masses equal.
  enum class OsmosisPressure { Particle, CellMean, BulkMean };
  OsmosisPressure osmosis_pressure = OsmosisPressure::Particle;
  // Tension the fluid_cohesion pairs carry in a dried cell (Pa; D30).
  double cohesion_pressure = 5e4;
};

}  // namespace drycell
