#include "simulation.hpp"

#include <cmath>

#include "measure.hpp"
#include "registry.hpp"
#include "omp_defs.hpp"

namespace drycell {

Simulation::Simulation(State state, const std::vector<std::string>& effects, double skin_factor)
    : s_(std::move(state)), effects_(make_effects(effects)), skin_factor_(skin_factor) {
  update_cell_geometry(s_);
  refresh_neighbours();
}

NeighbourRequest Simulation::request() const {
  NeighbourRequest req;
  for (const auto& e : effects_) e->request(req, s_);
  return req;
}

void Simulation::refresh_neighbours() {
  nb_.configure(request(), skin_factor_ * s_.c.h0);
  nb_.build(s_);
}

const Effect* Simulation::effect(std::string_view name) const {
  for (const auto& e : effects_)
    if (e->name() == name) return e.get();
  return nullptr;
}

void Simulation::compute_rates(double dt, const EffectTrace& trace) {
  auto& p = s_.p;
  const int n = p.size();
#pragma omp parallel for schedule(static) if (n > kOmpParticles)
  for (int i = 0; i < n; ++i) {
    p.f.col(i).setZero();
    p.drho2d[i] = 0;
    p.dmass[i] = 0;
  }
  update_cell_geometry(s_);
  // Once geometry is settled (h, Z): the 3-D density follows rho = rho*/Z
  // (eq. A.14 in closed form, decision D3), the lists are checked and the
  // SPH kernel values of this step are evaluated.
  auto settle = [&] {
    const int nc = static_cast<int>(s_.cells.size());
#pragma omp parallel for schedule(static) if (n > kOmpParticles && nc > kOmpCells)
    for (int k = 0; k < nc; ++k) {
      const Cell& c = s_.cells[k];
      const double Z = c.Z;  // divided, not multiplied by 1/Z: the same values as ever
      for (int i = c.fluid_begin; i < c.fluid_begin + c.fluid_count; ++i) p.rho[i] = p.rho2d[i] / Z;
    }
    if (nb_.needs_rebuild(s_))
      nb_.build(s_);  // also evaluates the SPH pair kernels
    else
      nb_.update_sph_pairs(s_);
  };
  bool settled = false;
  for (const auto& e : effects_) {
    if (e->stage() != Stage::Geometry && !settled) settle(), settled = true;
    if (half_step_density_ && e->velocity_rate()) continue;
    e->apply(s_, nb_, dt);
    if (trace) trace(*e, s_);
  }
  if (!settled) settle();
}

void Simulation::step(double dt) {
  compute_rates(dt);
  auto& p = s_.p;
  const int n = p.size();
  // Half-step density: kick first, then the velocity rates at x_n with
  // v_{n+1/2}, so the density advances over [t_n, t_n+1] with the velocity
  // the positions use. Lagged: the kick is fused into the drift below.
  const bool kicked = half_step_density_;
  if (kicked) {
#pragma omp parallel for schedule(static) if (n > kOmpParticlesLight)
    for (int i = 0; i < n; ++i) p.v.col(i) += dt / p.mass[i] * p.f.col(i);
    for (const auto& e : effects_)
      if (e->velocity_rate()) e->apply(s_, nb_, dt);
  }
#pragma omp parallel for schedule(static) if (n > kOmpParticlesLight)
  for (int i = 0; i < n; ++i) {
    if (!kicked) p.v.col(i) += dt / p.mass[i] * p.f.col(i);
    p.x.col(i) += dt * p.v.col(i);
    if (p.is_fluid(i)) {
      p.rho2d[i] += dt * p.drho2d[i];
      p.mass[i] += dt * p.dmass[i];
    }
  }
  // Per-cell sums in index order, then over cells in order: the balance is
  // the same whatever the threads.
  const int nc = static_cast<int>(s_.cells.size());
  cell_dm_.assign(nc, 0.0);
#pragma omp parallel for schedule(static) if (n > kOmpParticlesLight && nc > kOmpCells)
  for (int k = 0; k < nc; ++k) {
    const Cell& c = s_.cells[k];
    double d = 0;
    for (int i = c.fluid_begin; i < c.fluid_begin + c.fluid_count; ++i) d += dt * p.dmass[i];
    cell_dm_[k] = d;
  }
  double dm = 0;
  for (int k = 0; k < nc; ++k) dm += cell_dm_[k];
  s_.mass_transferred += dm;
  s_.time += dt;
  ++s_.step;
}

double Simulation::stable_dt(std::string* limiter) const {
  double best = std::numeric_limits<double>::infinity();
  double omega2 = 0, omega2_max = 0;  // wall springs: their squared frequencies add
  std::string_view stiffest;
  for (const auto& e : effects_) {
    const double d = e->dt_limit(s_);
    if (e->wall_spring() && combine_springs_) {
      if (!std::isfinite(d)) continue;
      const double w2 = 1.0 / (d * d);
      omega2 += w2;
      if (w2 > omega2_max) omega2_max = w2, stiffest = e->name();
      continue;
    }
    if (d < best) {
      best = d;
      if (limiter) *limiter = std::string(e->name());
    }
  }
  if (omega2 > 0 && 1.0 / std::sqrt(omega2) < best) {
    best = 1.0 / std::sqrt(omega2);
    if (limiter) *limiter = "wall_springs (stiffest: " + std::string(stiffest) + ")";
  }
  // Force criterion (Monaghan 1992): dt < 0.25 sqrt(h / |a|max), from the
  // forces of the last step. It catches what no single effect's own limit
  // sees: a large net force from several effects together.
  double a2 = 0;
  const auto& p = s_.p;
  for (int i = 0; i < p.size(); ++i) a2 = std::max(a2, p.f.col(i).squaredNorm() / (p.mass[i] * p.mass[i]));
  if (a2 > 0 && s_.h > 0) {
    const double d = 0.25 * std::sqrt(s_.h / std::sqrt(a2));
    if (d < best) {
      best = d;
      if (limiter) *limiter = "force";
    }
  }
  return best;
}

}  // namespace drycell
