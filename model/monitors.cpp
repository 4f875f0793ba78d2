#include "monitors.hpp"

#include "drying.hpp"

#include <cmath>
#include <Eigen/Geometry>
#include <sstream>
#include <stdexcept>

namespace drycell {

std::vector<double> EquilibriumDetector::save() const {
  std::vector<double> v = {double(have_start_), double(have_prev_), double(allowed_), t_prev_, M_prev_, sumM_,
                           double(nsum_), double(passed_), last_.pressure, last_.mass, last_.area, last_.speed,
                           last_.fluid_drift, last_.distance, double(last_.pressure_cell),
                           double(last_.area_cell)};
  auto put = [&](const std::vector<double>& a) { v.push_back(double(a.size())), v.insert(v.end(), a.begin(), a.end()); };
  put(A_prev_), put(P_prev_), put(sumA_), put(sumP_);
  put(std::vector<double>(x_prev_.data(), x_prev_.data() + x_prev_.size()));
  return v;
}

void EquilibriumDetector::load(const std::vector<double>& v) {
  size_t k = 0;
  auto next = [&] {
    if (k >= v.size()) throw std::runtime_error("equilibrium detector: truncated checkpoint data");
    return v[k++];
  };
  have_start_ = next() != 0, have_prev_ = next() != 0, allowed_ = next() != 0;
  t_prev_ = next(), M_prev_ = next(), sumM_ = next();
  nsum_ = static_cast<int>(next()), passed_ = static_cast<int>(next());
  last_.pressure = next(), last_.mass = next(), last_.area = next(), last_.speed = next();
  last_.fluid_drift = next(), last_.distance = next();
  last_.pressure_cell = static_cast<int>(next()), last_.area_cell = static_cast<int>(next());
  auto get = [&](std::vector<double>& a) {
    a.resize(static_cast<size_t>(next()));
    for (double& x : a) x = next();
  };
  get(A_prev_), get(P_prev_), get(sumA_), get(sumP_);
  std::vector<double> x;
  get(x);
  x_prev_ = Eigen::Map<const Eigen::Matrix2Xd>(x.data(), 2, static_cast<Eigen::Index>(x.size() / 2));
}

bool EquilibriumDetector::sample(double t, const State& s, const SystemMetrics& m, EquilibriumReport& out) {
  const size_t nc = m.cells.size();
  // Window means (block averages) of area, pressure and mass: the discrete
  // walls and fluid jiggle by ~1e-4 of a cell area from sample to sample,
  // which says nothing about whether the state still drifts.
  if (sumA_.size() != nc) sumA_.assign(nc, 0.0), sumP_.assign(nc, 0.0);
  for (size_t k = 0; k < nc; ++k) sumA_[k] += m.cells[k].shape.A, sumP_[k] += m.cells[k].turgor_pressure;
  sumM_ += m.fluid_mass;
  ++nsum_;
  if (!have_start_) {
    have_start_ = true;
    t_prev_ = t;
    x_prev_ = s.p.x;
    return false;
  }
  if (t - t_prev_ < c_.window * (1 - 1e-9)) return false;
  std::vector<double> A(nc), P(nc);
  for (size_t k = 0; k < nc; ++k) A[k] = sumA_[k] / nsum_, P[k] = sumP_[k] / nsum_;
  const double M = sumM_ / nsum_;
  sumA_.assign(nc, 0.0), sumP_.assign(nc, 0.0), sumM_ = 0, nsum_ = 0;
  EquilibriumReport r{1e30, 1e30, 1e30, 1e30, 0, 1e30};
  double pres = 0, area = 0;
  int pres_cell = -1, area_cell = -1;
  for (size_t k = 0; k < nc; ++k) {
    const Cell& c = s.cells[k];
    double dp = 0;
    if (osmosis_)
      dp = std::abs(P[k] + c.Pi) / std::abs(c.Pi);
    else if (have_prev_)
      dp = std::abs(P[k] - P_prev_[k]) / std::max(std::abs(c.P_T), 1.0);
    if (dp > pres) pres = dp, pres_cell = static_cast<int>(k);
    const double da = have_prev_ ? std::abs(A[k] - A_prev_[k]) / A[k] : 0.0;
    if (da > area) area = da, area_cell = static_cast<int>(k);
  }
  if (have_prev_) {
    r.pressure = pres / c_.pressure_tol;
    r.area = area / c_.area_tol;
    r.mass = std::abs(M - M_prev_) / M / c_.mass_tol;
    r.pressure_cell = pres_cell, r.area_cell = area_cell;
  }
  A_prev_ = A;
  P_prev_ = P;
  M_prev_ = M;
  // Drift, not instantaneous speed: acoustic and wall vibrations of tiny
  // amplitude keep v_rms up long after the geometry has settled. The walls
  // carry every metric; the fluid is held by the pressure and mass criteria
  // (a few fluid particle pairs near walls can orbit each other for long
  // times, docs/model-decisions.md D12), its drift is reported only.
  // Rigid motion of the whole system (translation and rotation of the walls
  // about their centroid) is a neutral mode: a free cell ring keeps turning
  // for ever without any change of shape. It is taken out first.
  Eigen::Vector2d c0 = Eigen::Vector2d::Zero(), c1 = Eigen::Vector2d::Zero();
  int nw = 0;
  for (int i = 0; i < s.p.size(); ++i)
    if (!s.p.is_fluid(i)) c0 += x_prev_.col(i), c1 += s.p.x.col(i), ++nw;
  c0 /= std::max(nw, 1);
  c1 /= std::max(nw, 1);
  double sc = 0, ss = 0;
  for (int i = 0; i < s.p.size(); ++i) {
    if (s.p.is_fluid(i)) continue;
    const Eigen::Vector2d a = x_prev_.col(i) - c0, b = s.p.x.col(i) - c1;
    sc += a.dot(b);
    ss += a.x() * b.y() - a.y() * b.x();
  }
  const double th = std::atan2(ss, sc), ct = std::cos(th), st = std::sin(th);
  double wall2 = 0, fluid2 = 0;
  int nf = 0;
  for (int i = 0; i < s.p.size(); ++i) {
    const Eigen::Vector2d a = x_prev_.col(i) - c0;
    const Eigen::Vector2d moved = c1 + Eigen::Vector2d(ct * a.x() - st * a.y(), st * a.x() + ct * a.y());
    const double d2 = (s.p.x.col(i) - moved).squaredNorm();
    if (s.p.is_fluid(i)) fluid2 += d2, ++nf; else wall2 += d2;
  }
  const double dt_w = t - t_prev_;
  const double drift = std::sqrt(wall2 / std::max(nw, 1)) / dt_w;
  r.fluid_drift = std::sqrt(fluid2 / std::max(nf, 1)) / dt_w;
  x_prev_ = s.p.x;
  r.speed = drift / c_.speed_tol;
  r.distance = std::max({r.pressure, r.area, r.mass, r.speed});
  t_prev_ = t;
  const bool compared = have_prev_;
  have_prev_ = true;
  passed_ = (compared && allowed_ && r.distance <= 1.0) ? passed_ + 1 : 0;
  last_ = out = r;
  return true;
}

namespace {

Diagnostic fail(const State& s, const char* check, int cell, int particle, double value, const std::string& msg) {
  Diagnostic d;
  d.unstable = true;
  d.check = check;
  d.step = s.step;
  d.time = s.time;
  d.cell = cell;
  d.particle = particle;
  d.value = value;
  std::ostringstream o;
  o << check << " at step " << s.step << ", t = " << s.time << " s, cell " << cell << ", particle " << particle;
  if (particle >= 0) o << (s.p.is_fluid(particle) ? " (fluid)" : " (wall)");
  o << ": " << msg;
  // The cell's fluid beside the fault: a wall that gives way under a fluid
  // in tension (the dry end) reads differently from one struck by a
  // compressed fluid.
  if (cell >= 0 && cell < static_cast<int>(s.cells.size()) && s.cells[cell].fluid_count > 0) {
    const Cell& c = s.cells[cell];
    o << "; cell " << cell << "'s fluid at mean rho/rho0 " << cell_density_ratio(s, c) << ", mean pressure "
      << cell_mean_pressure(s, c) / 1e6 << " MPa";
  }
  d.message = o.str();
  return d;
}

}  // namespace

Diagnostic check_stability(const State& s, const StabilityLimits& lim) {
  const auto& p = s.p;
  for (int i = 0; i < p.size(); ++i) {
    if (!p.x.col(i).allFinite() || !p.v.col(i).allFinite() || !std::isfinite(p.mass[i]) ||
        (p.is_fluid(i) && !std::isfinite(p.rho2d[i])))
      return fail(s, "non_finite", p.cell[i], i, NAN, "position, velocity, mass or density is NaN or Inf");
  }
  // A quasi-static drying state moves at mm/s; a particle at a tenth of the
  // sound speed means energy is being pumped in by the numerics.
  const double c_sound = std::sqrt(7.0 * s.mat.K / s.mat.rho0);
  for (int i = 0; i < p.size(); ++i) {
    const double mach = p.v.col(i).norm() / c_sound;
    if (mach > lim.mach_max)
      return fail(s, "runaway_speed", p.cell[i], i, mach,
                  "speed " + std::to_string(mach * c_sound) + " m/s = " + std::to_string(mach) + " of the sound speed");
  }
  for (size_t k = 0; k < s.cells.size(); ++k) {
    const Cell& c = s.cells[k];
    const double zr = c.Z / s.mat.Z0;
    if (!(zr >= lim.Z_low && zr <= lim.Z_high))
      return fail(s, "height_band", static_cast<int>(k), -1, zr, "Z/Z0 = " + std::to_string(zr) + " outside band");
    for (int i = c.fluid_begin; i < c.fluid_begin + c.fluid_count; ++i) {
      const double q = p.rho[i] / s.mat.rho0;
      if (!(q >= lim.rho_low && q <= lim.rho_high))
        return fail(s, "density_band", static_cast<int>(k), i, q, "rho/rho0 = " + std::to_string(q) + " outside band");
    }
  }
  if (!lim.check_escape) return {};
  std::vector<std::vector<Eigen::Vector2d>> polys(s.cells.size());
  std::vector<Eigen::AlignedBox2d> boxes(s.cells.size());
  for (size_t k = 0; k < s.cells.size(); ++k) {
    polys[k] = wall_polygon(s, static_cast<int>(k));
    for (const auto& q : polys[k]) boxes[k].extend(q);
  }
  for (size_t k = 0; k < s.cells.size(); ++k) {
    const Cell& c = s.cells[k];
    for (int i = c.fluid_begin; i < c.fluid_begin + c.fluid_count; ++i)
      if (!point_in_polygon(p.x.col(i), polys[k]))
        return fail(s, "fluid_escaped", static_cast<int>(k), i, 0, "fluid particle outside its cell wall");
  }
  for (size_t a = 0; a < s.cells.size(); ++a)
    for (size_t b = 0; b < s.cells.size(); ++b) {
      if (a == b || !boxes[a].intersects(boxes[b])) continue;
      const Cell& ca = s.cells[a];
      for (int i = ca.wall_begin; i < ca.wall_begin + ca.wall_count; ++i)
        if (boxes[b].contains(p.x.col(i)) && point_in_polygon(p.x.col(i), polys[b]))
          return fail(s, "cells_interpenetrate", static_cast<int>(a), i, static_cast<double>(b),
                      "wall particle inside cell " + std::to_string(b));
    }
  return {};
}

}  // namespace drycell
