#pragma once
// Power by effect and cell: the rate at which each effect does work on a
// cell's fluid and on its wall, P = sum over the cell's particles of f_e . v,
// at the simulation's present state (forces at x_n, velocities v_{n-1/2}, as
// the next step would see them). For an effect with a potential energy the
// sum over cells is -dE/dt; summed over effects it is the rate of change of
// kinetic energy. `drycell probe` writes it for states that will not settle.
#include <string>
#include <vector>

#include "simulation.hpp"

namespace drycell {

struct EffectPower {
  std::vector<std::string> effects;  // the scene's force-stage effects, in stage order
  int cells = 0;
  std::vector<double> fluid, wall;   // [effect * cells + cell] (W)
  double fluid_at(size_t e, int c) const { return fluid[e * cells + c]; }
  double wall_at(size_t e, int c) const { return wall[e * cells + c]; }
};

// Works on a copy: `sim` is not changed, so a run probed this way goes on
// exactly as it would have. `effects` are the names `sim` was built from.
EffectPower effect_power(const Simulation& sim, const std::vector<std::string>& effects, double dt);

}  // namespace drycell
