#pragma once
// The drying protocol (docs/model-decisions.md D10, D11): each dryness state X/X0 is a
// quasi-static simulation run to equilibrium from the previous state.
#include <utility>

#include "state.hpp"

namespace drycell {

enum class DryingReading {
  TurgorControlled,    // (b) osmosis stays on with Pi(X) = -P_T(X); moisture follows
  PrescribedMoisture,  // (a) fluid mass brought to X/X0 of fresh; wall wrinkles around it
};

struct DryingControl {
  DryingReading reading = DryingReading::TurgorControlled;
  double turgor_exponent = 1.0;  // P_T(X) = P_T,fresh (X/X0)^exponent (decision D10)
  double ramp_time = 0.0;        // s over which X moves from the previous state to the new one
  // Adaptive ramp (D32, docs/stability.md): a cell's X moves at the fixed
  // ramp's pace only while its fluid's mean rho/rho0 is at least
  // density_floor, so water leaves no faster than the wall closes in (the
  // mean: a single particle in a wall fold is not the fluid). A cell
  // that waits longer than wait_limit has reached the physical limit: its
  // wall no longer closes around less fluid. density_floor 0: fixed ramp.
  double density_floor = 0.0;
  double wait_limit = 0.0;  // s
  bool adaptive() const { return density_floor > 0; }
};

// Turgor offset at dryness X.
double turgor_at(const Material& m, const DryingControl& d, double x);

// Set every cell's drying targets at time t into a state that moves the
// dryness from x_from to x_to over the ramp.
void apply_dryness(State& s, const DryingControl& d, double x_from, double x_to, double t_in_state);

// The adaptive ramp, one step: set each cell's rate towards x_to (paused
// while its fluid is below the density floor, counting the wait), then
// advance_dryness moves X by rate * dt after the step.
void pace_dryness(State& s, const DryingControl& d, double x_from, double x_to, double dt);
void advance_dryness(State& s, double x_to, double dt);
// Every cell at x_to: the ramp is over.
bool dryness_reached(const State& s, double x_to);
// The cell that has waited longest on the density floor, and how long (s).
std::pair<int, double> longest_wait(const State& s);
// Mean and lowest rho/rho0 of a cell's fluid.
double cell_density_ratio(const State& s, const Cell& c);
double cell_lowest_density_ratio(const State& s, const Cell& c);
// Mean pressure of a cell's fluid (Pa; 0 for a cell without fluid).
double cell_mean_pressure(const State& s, const Cell& c);

// The fresh equilibrium becomes the reference of the dried states:
// L'0 = element lengths now, fresh fluid masses = masses now.
void record_fresh_reference(State& s);

}  // namespace drycell
