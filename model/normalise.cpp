#include "normalise.hpp"

#include <cmath>

namespace drycell {

Normalised normalise(const SystemMetrics& now, const SystemMetrics& fresh, const State& s, bool interior_only) {
  Normalised n;
  double m_now = 0, m_fresh = 0;
  for (size_t k = 0; k < now.cells.size(); ++k) {
    if (interior_only && s.cells[k].on_boundary) continue;
    const Shape &a = now.cells[k].shape, &b = fresh.cells[k].shape;
    n.A += a.A / b.A;
    n.D += a.D / b.D;
    n.P += a.P / b.P;
    n.R += a.R / b.R;
    n.EL += a.EL / b.EL;
    n.C += a.C / b.C;
    m_now += now.cells[k].fluid_mass;
    m_fresh += fresh.cells[k].fluid_mass;
    ++n.n_cells;
  }
  // No cell to average (a single cell's interior, a tissue whose every cell
  // is on its boundary): undefined, not 0, which a table or figure would show
  // as total collapse.
  if (n.n_cells == 0) {
    n.A = n.D = n.P = n.R = n.EL = n.C = n.x_measured = NAN;
    return n;
  }
  const double k = 1.0 / n.n_cells;
  n.A *= k, n.D *= k, n.P *= k, n.R *= k, n.EL *= k, n.C *= k;
  n.x_measured = m_now / m_fresh;
  return n;
}

MeanShape mean_shape(const SystemMetrics& m) {
  MeanShape o;
  for (const auto& c : m.cells) {
    o.A += c.shape.A, o.D += c.shape.D, o.P += c.shape.P;
    o.R += c.shape.R, o.EL += c.shape.EL, o.C += c.shape.C;
  }
  const double k = 1.0 / static_cast<double>(m.cells.size());
  o.A *= k, o.D *= k, o.P *= k, o.R *= k, o.EL *= k, o.C *= k;
  return o;
}

}  // namespace drycell
