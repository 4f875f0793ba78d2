#pragma once
// Composes the listed effects over a state and advances it with leapfrog.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "effect.hpp"
#include "neighbours.hpp"
#include "state.hpp"

namespace drycell {

class Simulation {
 public:
  // `effects` must have passed check_effect_list().
  Simulation(State state, const std::vector<std::string>& effects, double skin_factor = 0.3);

  // One leapfrog step (Liu & Liu 2003): rates at x_n with the velocity of the
  // previous half step; v_{n+1/2} = v_{n-1/2} + dt a_n, rho*, m likewise;
  // x_{n+1} = x_n + dt v_{n+1/2}.
  void step(double dt);
  // Called after each effect has run, with the accumulators so far: the
  // difference between two calls is that effect's share (`drycell probe`).
  using EffectTrace = std::function<void(const Effect&, const State&)>;
  // Zero the accumulators, refresh geometry and neighbour lists, run every
  // effect in stage order (with the half-step density, all but the velocity
  // rates, which step() runs after the kick). Public so tests can probe forces.
  void compute_rates(double dt, const EffectTrace& trace = {});

  State& state() { return s_; }
  const State& state() const { return s_; }
  const Neighbours& neighbours() const { return nb_; }
  void refresh_neighbours();
  const std::vector<std::unique_ptr<Effect>>& effects() const { return effects_; }
  const Effect* effect(std::string_view name) const;
  bool has(std::string_view name) const { return effect(name) != nullptr; }
  // Smallest time step any listed effect allows now, and which one sets it.
  double stable_dt(std::string* limiter = nullptr) const;
  // false: wall-spring limits as a plain minimum, as if each spring acted
  // alone ([run] spring_limits = "separate"; shown unstable in docs/stability.md).
  void combine_wall_springs(bool yes) { combine_springs_ = yes; }
  // true: density rates from the velocities (continuity) use v_{n+1/2}, after
  // the kick, as the positions do; false (default): v_{n-1/2}, lagging the
  // density a step behind the positions (decision D24, docs/stability.md).
  void half_step_density(bool yes) { half_step_density_ = yes; }
  bool half_step_density() const { return half_step_density_; }

 private:
  NeighbourRequest request() const;
  State s_;
  std::vector<std::unique_ptr<Effect>> effects_;
  Neighbours nb_;
  double skin_factor_;
  bool combine_springs_ = true;
  bool half_step_density_ = false;
  std::vector<double> cell_dm_;  // per-cell fluid mass change of a step (scratch)
};

}  // namespace drycell
