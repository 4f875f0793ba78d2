#pragma once
// The drying protocol (docs/model-decisions.md D10, D11): each dryness state X/X0 is a
// quasi-static simulation run to equilibrium from the previous state.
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
};

// Turgor offset at dryness X.
double turgor_at(const Material& m, const DryingControl& d, double x);

// Set every cell's drying targets at time t into a state that moves the
// dryness from x_from to x_to over the ramp.
void apply_dryness(State& s, const DryingControl& d, double x_from, double x_to, double t_in_state);

// The fresh equilibrium becomes the reference of the dried states:
// L'0 = element lengths now, fresh fluid masses = masses now.
void record_fresh_reference(State& s);

}  // namespace drycell
