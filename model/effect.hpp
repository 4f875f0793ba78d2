#pragma once
// An effect is one physical mechanism of the paper. A scene lists the effects
// it wants; the simulation evaluates exactly those, in stage order. An effect
// that is not listed is never constructed, requests no neighbour family and
// costs nothing.
#include <limits>
#include <optional>
#include <string_view>

#include "neighbours.hpp"
#include "state.hpp"

namespace drycell {

enum class Stage : int {
  Geometry = 0,  // updates shared fields (h, Z, wall mass) before the physics
  Thermo = 1,    // equation of state: pressure from density
  Rates = 2,     // forces, density and mass rates
};

class Effect {
 public:
  virtual ~Effect() = default;
  virtual std::string_view name() const = 0;
  virtual Stage stage() const { return Stage::Rates; }
  // Declare the neighbour families (and ranges) this effect loops over.
  virtual void request(NeighbourRequest& /*req*/, const State& /*s*/) const {}
  // Accumulate this effect's contribution into s.p.f, s.p.drho2d, s.p.dmass,
  // or update the shared fields it owns.
  virtual void apply(State& s, const Neighbours& nb, double dt) = 0;
  // Potential energy, for effects that have one (force = -dE/dx is tested).
  virtual std::optional<double> energy(const State& /*s*/, const Neighbours& /*nb*/) const {
    return std::nullopt;
  }
  // Largest stable time step this effect allows now (s).
  virtual double dt_limit(const State& /*s*/) const { return std::numeric_limits<double>::infinity(); }
  // True when dt_limit() is 1/omega of a spring on wall particles. Springs
  // that act on the same particle add their stiffness, so the integrator
  // combines these limits as omega^2 = sum omega_e^2, not as a minimum.
  virtual bool wall_spring() const { return false; }
  // True for a rate computed from the particle velocities that integrates
  // like the positions (continuity: drho*/dt from v). With the half-step
  // density update (D24) it is evaluated after the kick, with v_{n+1/2}.
  virtual bool velocity_rate() const { return false; }
};

}  // namespace drycell
