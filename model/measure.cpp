#include "measure.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "kernel.hpp"
#include "omp_defs.hpp"

namespace drycell {

Shape polygon_shape(const std::vector<Eigen::Vector2d>& pts) {
  Shape s;
  const int n = static_cast<int>(pts.size());
  double A2 = 0, cx = 0, cy = 0, P = 0;
  for (int i = 0; i < n; ++i) {
    const auto &a = pts[i], &b = pts[(i + 1) % n];
    const double cr = a.x() * b.y() - b.x() * a.y();
    A2 += cr;
    cx += (a.x() + b.x()) * cr;
    cy += (a.y() + b.y()) * cr;
    P += (b - a).norm();
  }
  const double A = 0.5 * A2;
  s.centroid = {cx / (3.0 * A2), cy / (3.0 * A2)};
  // Second moments of area about the centroid (polygon formulas).
  double Ixx = 0, Iyy = 0, Ixy = 0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d a = pts[i] - s.centroid, b = pts[(i + 1) % n] - s.centroid;
    const double cr = a.x() * b.y() - b.x() * a.y();
    Ixx += cr * (a.y() * a.y() + a.y() * b.y() + b.y() * b.y());
    Iyy += cr * (a.x() * a.x() + a.x() * b.x() + b.x() * b.x());
    Ixy += cr * (a.x() * b.y() + 2 * a.x() * a.y() + 2 * b.x() * b.y() + b.x() * a.y());
  }
  Ixx /= 12.0;
  Iyy /= 12.0;
  Ixy /= 24.0;
  Eigen::Matrix2d cov;
  cov << Iyy / A, Ixy / A, Ixy / A, Ixx / A;  // <x^2>, <xy>, <y^2>
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(cov);
  const double l_min = std::max(0.0, es.eigenvalues()(0)), l_max = std::max(0.0, es.eigenvalues()(1));
  // A solid ellipse with semi-axes a, b has <x^2> = a^2/4: full axis = 4 sqrt(l).
  s.A = std::abs(A);
  s.P = P;
  s.D = std::sqrt(4.0 * s.A / std::numbers::pi);
  s.R = 4.0 * std::numbers::pi * s.A / (P * P);
  s.major = 4.0 * std::sqrt(l_max);
  s.minor = 4.0 * std::sqrt(l_min);
  s.EL = s.minor > 0 ? s.major / s.minor : 0.0;
  s.C = s.major > 0 ? s.D / s.major : 0.0;
  return s;
}

std::vector<Eigen::Vector2d> wall_polygon(const State& s, int cell) {
  const Cell& c = s.cells[cell];
  std::vector<Eigen::Vector2d> out(c.wall_count);
  for (int e = 0; e < c.wall_count; ++e) out[e] = s.p.x.col(c.wall_begin + e);
  return out;
}

bool point_in_polygon(const Eigen::Vector2d& q, const std::vector<Eigen::Vector2d>& poly) {
  bool in = false;
  const size_t n = poly.size();
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const auto &a = poly[i], &b = poly[j];
    if ((a.y() > q.y()) != (b.y() > q.y()) &&
        q.x() < (b.x() - a.x()) * (q.y() - a.y()) / (b.y() - a.y()) + a.x())
      in = !in;
  }
  return in;
}

double distance_to_polygon(const Eigen::Vector2d& q, const std::vector<Eigen::Vector2d>& poly) {
  double best = std::numeric_limits<double>::infinity();
  const size_t n = poly.size();
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d a = poly[i], ab = poly[(i + 1) % n] - a;
    const double t = std::clamp((q - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (q - a - t * ab).norm());
  }
  return best;
}

Consistency consistency_error(const State& s, const Neighbours& nb, int cell) {
  const Cell& c = s.cells[cell];
  const auto poly = wall_polygon(s, cell);
  Consistency out;
  out.min_all = out.min_interior = std::numeric_limits<double>::infinity();
  out.max_all = out.max_interior = -std::numeric_limits<double>::infinity();
  double sum_all = 0, sum_in = 0, sum_in2 = 0;
  for (int i = c.fluid_begin; i < c.fluid_begin + c.fluid_count; ++i) {
    double S = s.p.mass[i] / s.p.rho2d[i] * kernel::W(0.0, s.h, s.c.kernel);
    for (const int* q = nb.begin(Family::FluidFluid, i); q != nb.end(Family::FluidFluid, i); ++q)
      S += s.p.mass[*q] / s.p.rho2d[*q] * kernel::W((s.p.x.col(i) - s.p.x.col(*q)).norm(), s.h, s.c.kernel);
    const double e = S - 1.0;
    sum_all += e;
    out.min_all = std::min(out.min_all, e);
    out.max_all = std::max(out.max_all, e);
    if (distance_to_polygon(s.p.x.col(i), poly) > 2.0 * s.h) {
      sum_in += e;
      sum_in2 += e * e;
      ++out.n_interior;
      out.min_interior = std::min(out.min_interior, e);
      out.max_interior = std::max(out.max_interior, e);
    }
  }
  out.mean_all = sum_all / c.fluid_count;
  out.mean_interior = out.n_interior ? sum_in / out.n_interior : std::nan("");
  if (!out.n_interior) out.min_interior = out.max_interior = std::nan("");
  const int n = out.n_interior;
  out.sd_interior = n >= 2 ? std::sqrt(std::max(0.0, (sum_in2 - n * out.mean_interior * out.mean_interior) / (n - 1)))
                           : std::nan("");
  return out;
}

FluidOrder fluid_order(const State& s, const Neighbours& nb, int cell) {
  const Cell& c = s.cells[cell];
  FluidOrder o;
  if (c.fluid_count == 0) return o;
  double V = 0, mmin = INFINITY, mmax = 0, nn = 0;
  int n_nn = 0;
  for (int i = c.fluid_begin; i < c.fluid_begin + c.fluid_count; ++i) {
    V += s.p.mass[i] / s.p.rho2d[i];
    mmin = std::min(mmin, s.p.mass[i]), mmax = std::max(mmax, s.p.mass[i]);
    double best = INFINITY;  // within the support only: an isolated particle has none
    for (const int* q = nb.begin(Family::FluidFluid, i); q != nb.end(Family::FluidFluid, i); ++q)
      best = std::min(best, (s.p.x.col(i) - s.p.x.col(*q)).norm());
    if (std::isfinite(best)) nn += best, ++n_nn;
  }
  const double spacing = std::sqrt(V / c.fluid_count);
  const double A = polygon_shape(wall_polygon(s, cell)).A;
  o.fill = A > 0 ? V / A : NAN;
  o.nearest_ratio = n_nn ? nn / n_nn / spacing : NAN;
  o.mass_spread = mmax / mmin;
  o.h_over_spacing = s.h / spacing;
  return o;
}

CellMetrics measure_cell(const State& s, const Neighbours& nb, int cell, bool with_consistency) {
  const Cell& c = s.cells[cell];
  CellMetrics m;
  m.cell = cell;
  m.shape = polygon_shape(wall_polygon(s, cell));
  double P = 0, M = 0;
  for (int i = c.fluid_begin; i < c.fluid_begin + c.fluid_count; ++i) {
    P += s.p.pressure[i];
    M += s.p.mass[i];
  }
  m.pressure = P / c.fluid_count;
  m.turgor_pressure = m.pressure;
  if (s.mat.osmosis_pressure == Material::OsmosisPressure::BulkMean) {
    // The same particles osmotic_mass_transfer averages (exact distances, so
    // its neighbour lists and this scan of the cell's wall agree).
    const double band2 = std::pow(osmosis_wall_band(s), 2);
    double Pb = 0;
    int nb_bulk = 0;
    for (int i = c.fluid_begin; i < c.fluid_begin + c.fluid_count; ++i) {
      bool near = false;
      for (int k = c.wall_begin; k < c.wall_begin + c.wall_count && !near; ++k)
        near = (s.p.x.col(k) - s.p.x.col(i)).squaredNorm() <= band2;
      if (!near) Pb += s.p.pressure[i], ++nb_bulk;
    }
    if (nb_bulk) m.turgor_pressure = Pb / nb_bulk;
  }
  m.fluid_mass = M;
  m.Z = c.Z;
  if (with_consistency && nb.has(Family::FluidFluid)) {
    m.consistency = consistency_error(s, nb, cell);
    m.order = fluid_order(s, nb, cell);
  }
  return m;
}

SystemMetrics measure(const State& s, const Neighbours& nb, bool with_consistency) {
  SystemMetrics out;
  const int nc = static_cast<int>(s.cells.size());
  out.cells.resize(nc);
#pragma omp parallel for schedule(dynamic) if (nc > kOmpCellsMeasure)
  for (int k = 0; k < nc; ++k) out.cells[k] = measure_cell(s, nb, k, with_consistency);
  double v2m = 0, m = 0;
  for (int i = 0; i < s.p.size(); ++i) {
    const double e = s.p.mass[i] * s.p.v.col(i).squaredNorm();
    out.kinetic_energy += 0.5 * e;
    v2m += e;
    m += s.p.mass[i];
    (s.p.is_fluid(i) ? out.fluid_mass : out.wall_mass) += s.p.mass[i];
  }
  out.wall_mass /= s.c.wall_inertia;  // the physical mass: settle "fast" scales the inertia only
  out.v_rms = std::sqrt(v2m / m);
  auto poly_of = [&](const std::vector<int>& idx) {
    std::vector<Eigen::Vector2d> pts(idx.size());
    for (size_t q = 0; q < idx.size(); ++q) pts[q] = s.p.x.col(idx[q]);
    return polygon_shape(pts);
  };
  double pore_area = 0;
  for (const auto& pore : s.pores) {
    const Shape sh = poly_of(pore.boundary);
    out.pores.push_back({pore.slot, sh.A, sh.P});
    pore_area += sh.A;
  }
  if (s.outline.size() >= 3) {
    out.tissue_area = poly_of(s.outline).A;
    out.porosity = pore_area / out.tissue_area;
  }
  for (int k = 0; k < nc; ++k) {
    out.mean_pressure += out.cells[k].pressure / nc;
    const double Pi = s.cells[k].Pi;
    out.mean_residual += (Pi != 0 ? std::abs(out.cells[k].turgor_pressure + Pi) / std::abs(Pi) : 0.0) / nc;
  }
  return out;
}

void update_cell_geometry(State& s) {
  const int nc = static_cast<int>(s.cells.size());
#pragma omp parallel for schedule(static) if (nc > kOmpCells)
  for (int k = 0; k < nc; ++k) {
    Cell& c = s.cells[k];
    double A2 = 0, P = 0, lam = 0;
    for (int e = 0; e < c.wall_count; ++e) {
      const auto a = s.p.x.col(c.wall(e)), b = s.p.x.col(c.wall(e + 1));
      A2 += a.x() * b.y() - b.x() * a.y();
      const double L = (b - a).norm();
      P += L;
      lam += L / c.L0[e];
    }
    c.area = 0.5 * std::abs(A2);
    c.perimeter = P;
    c.lambda_mean = lam / c.wall_count;
  }
}

}  // namespace drycell
