#include "run_tables.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <ostream>
#include <stdexcept>

namespace drycell {
namespace {

using SR = SweepRowData;
using CR = CellRowData;
using TR = SeriesRowData;

// Free text in a CSV cell: no commas or line breaks.
std::string csv_text(std::string t) {
  for (char& c : t)
    if (c == ',' || c == '\n') c = ';';
  return t;
}

long as_long(long v) { return v; }

// A table must be listed in the order of its handles: a reader finds a
// column at the position of its handle.
template <class Column>
const std::vector<Column>& in_handle_order(const std::vector<Column>& t, size_t count, const char* what) {
  if (t.size() != count) throw std::logic_error(std::string(what) + ": table and handles differ in number");
  for (size_t k = 0; k < t.size(); ++k)
    if (static_cast<size_t>(t[k].id) != k) throw std::logic_error(std::string(what) + ": column " + t[k].name + " out of order");
  return t;
}

// The cell's shape now and at the reference (itself for the fresh state).
const Shape& shape_now(const CR& r) { return r.m.cells[r.k].shape; }
const Shape& shape_ref(const CR& r) { return r.fresh ? r.fresh->cells[r.k].shape : shape_now(r); }
const Consistency& cons(const CR& r) { return r.m.cells[r.k].consistency; }
const FluidOrder& order(const CR& r) { return r.m.cells[r.k].order; }

}  // namespace

ConsistencySummary summarise_consistency(const SystemMetrics& m) {
  ConsistencySummary c;
  c.interior_min = c.all_min = INFINITY;
  c.interior_max = c.all_max = -INFINITY;
  int ni = 0;
  for (const auto& cm : m.cells) {
    const auto& k = cm.consistency;
    c.all_mean += k.mean_all / m.cells.size();
    c.all_min = std::min(c.all_min, k.min_all);
    c.all_max = std::max(c.all_max, k.max_all);
    if (k.n_interior) {
      c.interior_mean += k.mean_interior;
      ++ni;
      c.interior_min = std::min(c.interior_min, k.mean_interior);
      c.interior_max = std::max(c.interior_max, k.mean_interior);
    }
  }
  c.interior_mean = ni ? c.interior_mean / ni : NAN;
  if (!ni) c.interior_min = c.interior_max = NAN;
  return c;
}

const std::vector<SweepColumn>& sweep_columns() {
  using C = SweepCol;
  static const std::vector<SweepColumn> t = in_handle_order<SweepColumn>({
      {C::x_nominal, "x_over_x0_nominal", "1", [](const SR& r) -> CsvValue { return r.rec.result.x_nominal; }},
      {C::x_measured, "x_over_x0_measured", "1", [](const SR& r) -> CsvValue { return r.rec.all.x_measured; }, true},
      {C::A, "A_over_A0", "1", [](const SR& r) -> CsvValue { return r.rec.all.A; }, true},
      {C::D, "D_over_D0", "1", [](const SR& r) -> CsvValue { return r.rec.all.D; }, true},
      {C::P, "P_over_P0", "1", [](const SR& r) -> CsvValue { return r.rec.all.P; }, true},
      {C::R, "R_over_R0", "1", [](const SR& r) -> CsvValue { return r.rec.all.R; }, true},
      {C::EL, "EL_over_EL0", "1", [](const SR& r) -> CsvValue { return r.rec.all.EL; }, true},
      {C::C, "C_over_C0", "1", [](const SR& r) -> CsvValue { return r.rec.all.C; }, true},
      {C::iA, "interior_A_over_A0", "1", [](const SR& r) -> CsvValue { return r.rec.interior.A; }, true},
      {C::iD, "interior_D_over_D0", "1", [](const SR& r) -> CsvValue { return r.rec.interior.D; }, true},
      {C::iP, "interior_P_over_P0", "1", [](const SR& r) -> CsvValue { return r.rec.interior.P; }, true},
      {C::iR, "interior_R_over_R0", "1", [](const SR& r) -> CsvValue { return r.rec.interior.R; }, true},
      {C::iEL, "interior_EL_over_EL0", "1", [](const SR& r) -> CsvValue { return r.rec.interior.EL; }, true},
      {C::iC, "interior_C_over_C0", "1", [](const SR& r) -> CsvValue { return r.rec.interior.C; }, true},
      {C::porosity, "porosity", "1", [](const SR& r) -> CsvValue { return r.rec.porosity; }, true},
      {C::porosity_norm, "porosity_over_porosity0", "1", [](const SR& r) -> CsvValue { return r.rec.porosity_norm; }, true},
      {C::pore_A_norm, "pore_A_over_A0", "1", [](const SR& r) -> CsvValue { return r.rec.pore_area_norm; }, true},
      {C::tissue_A_norm, "tissue_A_over_A0", "1", [](const SR& r) -> CsvValue { return r.rec.tissue_area_norm; }, true},
      {C::mass_balance, "mass_balance_error", "1", [](const SR& r) -> CsvValue { return r.rec.result.mass_balance; }, true},
      {C::pressure, "mean_pressure_Pa", "Pa", [](const SR& r) -> CsvValue { return r.rec.result.final.mean_pressure; }, true},
      {C::residual, "pressure_residual", "1", [](const SR& r) -> CsvValue { return r.rec.result.final.mean_residual; }, true},
      {C::consistency, "consistency_interior", "1", [](const SR& r) -> CsvValue { return r.cs.interior_mean; }, true},
      {C::consistency_all, "consistency_all", "1", [](const SR& r) -> CsvValue { return r.cs.all_mean; }, true},
      {C::steps, "steps", "", [](const SR& r) -> CsvValue { return r.rec.result.steps; }},
      {C::sim_time, "simulated_time_s", "s", [](const SR& r) -> CsvValue { return r.rec.result.sim_time; }},
      {C::wall_time, "wall_time_s", "s", [](const SR& r) -> CsvValue { return r.rec.result.wall_time; }},
      {C::equilibrium, "equilibrium", "", [](const SR& r) -> CsvValue { return as_long(r.rec.result.equilibrium ? 1 : 0); }},
      {C::stop_reason, "stop_reason", "", [](const SR& r) -> CsvValue { return r.rec.result.stop_reason; }},
      {C::particles, "particles", "", [](const SR& r) -> CsvValue { return as_long(r.state.p.size()); }},
      {C::cells, "cells", "", [](const SR& r) -> CsvValue { return static_cast<long>(r.state.cells.size()); }},
      {C::diagnostic, "diagnostic", "", [](const SR& r) -> CsvValue { return csv_text(r.rec.result.diag.message); }},
  }, static_cast<size_t>(C::count_), "sweep.csv");
  return t;
}

const std::vector<CellColumn>& cell_columns() {
  using C = CellCol;
  static const std::vector<CellColumn> t = in_handle_order<CellColumn>({
      {C::cell, "cell", "", [](const CR& r) -> CsvValue { return static_cast<long>(r.k); }},
      {C::slot, "slot", "", [](const CR& r) -> CsvValue { return as_long(r.state.cells[r.k].slot); }},
      {C::on_boundary, "on_boundary", "", [](const CR& r) -> CsvValue { return as_long(r.state.cells[r.k].on_boundary ? 1 : 0); }},
      {C::A, "A_m2", "m^2", [](const CR& r) -> CsvValue { return shape_now(r).A; }},
      {C::P, "P_m", "m", [](const CR& r) -> CsvValue { return shape_now(r).P; }},
      {C::D, "D_m", "m", [](const CR& r) -> CsvValue { return shape_now(r).D; }},
      {C::R, "R", "1", [](const CR& r) -> CsvValue { return shape_now(r).R; }},
      {C::major, "major_m", "m", [](const CR& r) -> CsvValue { return shape_now(r).major; }},
      {C::minor, "minor_m", "m", [](const CR& r) -> CsvValue { return shape_now(r).minor; }},
      {C::EL, "EL", "1", [](const CR& r) -> CsvValue { return shape_now(r).EL; }},
      {C::C, "C", "1", [](const CR& r) -> CsvValue { return shape_now(r).C; }},
      {C::A_norm, "A_over_A0", "1", [](const CR& r) -> CsvValue { return shape_now(r).A / shape_ref(r).A; }},
      {C::P_norm, "P_over_P0", "1", [](const CR& r) -> CsvValue { return shape_now(r).P / shape_ref(r).P; }},
      {C::D_norm, "D_over_D0", "1", [](const CR& r) -> CsvValue { return shape_now(r).D / shape_ref(r).D; }},
      {C::R_norm, "R_over_R0", "1", [](const CR& r) -> CsvValue { return shape_now(r).R / shape_ref(r).R; }},
      {C::EL_norm, "EL_over_EL0", "1", [](const CR& r) -> CsvValue { return shape_now(r).EL / shape_ref(r).EL; }},
      {C::C_norm, "C_over_C0", "1", [](const CR& r) -> CsvValue { return shape_now(r).C / shape_ref(r).C; }},
      {C::pressure, "pressure_Pa", "Pa", [](const CR& r) -> CsvValue { return r.m.cells[r.k].pressure; }},
      {C::fluid_mass, "fluid_mass_kg", "kg", [](const CR& r) -> CsvValue { return r.m.cells[r.k].fluid_mass; }},
      {C::x_measured, "x_over_x0_measured", "1", [](const CR& r) -> CsvValue {
         const double m = r.m.cells[r.k].fluid_mass;
         return m / (r.fresh ? r.fresh->cells[r.k].fluid_mass : m);
       }},
      {C::Z, "Z_m", "m", [](const CR& r) -> CsvValue { return r.m.cells[r.k].Z; }},
      {C::consistency_interior_mean, "consistency_interior_mean", "1", [](const CR& r) -> CsvValue { return cons(r).mean_interior; }},
      {C::consistency_interior_min, "consistency_interior_min", "1", [](const CR& r) -> CsvValue { return cons(r).min_interior; }},
      {C::consistency_interior_max, "consistency_interior_max", "1", [](const CR& r) -> CsvValue { return cons(r).max_interior; }},
      {C::consistency_all_mean, "consistency_all_mean", "1", [](const CR& r) -> CsvValue { return cons(r).mean_all; }},
      {C::consistency_all_min, "consistency_all_min", "1", [](const CR& r) -> CsvValue { return cons(r).min_all; }},
      {C::consistency_all_max, "consistency_all_max", "1", [](const CR& r) -> CsvValue { return cons(r).max_all; }},
      {C::n_interior, "n_interior", "", [](const CR& r) -> CsvValue { return as_long(cons(r).n_interior); }},
      // The fluid's order (docs/consistency.md), in run folders made since 2026-12-16.
      {C::fluid_fill, "fluid_fill", "1", [](const CR& r) -> CsvValue { return order(r).fill; }, false, true},
      {C::nearest_neighbour_ratio, "nearest_neighbour_ratio", "1", [](const CR& r) -> CsvValue { return order(r).nearest_ratio; }, false, true},
      {C::fluid_mass_spread, "fluid_mass_spread", "1", [](const CR& r) -> CsvValue { return order(r).mass_spread; }, false, true},
      {C::h_over_spacing, "h_over_spacing", "1", [](const CR& r) -> CsvValue { return order(r).h_over_spacing; }, false, true},
      // The pressure osmosis holds at -Pi (D25: the bulk fluid's), since 2026-12-22.
      {C::turgor_pressure, "turgor_pressure_Pa", "Pa", [](const CR& r) -> CsvValue { return r.m.cells[r.k].turgor_pressure; }, false, true},
      // The spread of e_i over the interior particles, since 2026-12-23: the
      // consistency check's sampling error of the mean is sd / sqrt(n_interior).
      {C::consistency_interior_sd, "consistency_interior_sd", "1", [](const CR& r) -> CsvValue { return cons(r).sd_interior; }, false, true},
  }, static_cast<size_t>(C::count_), "cells.csv");
  return t;
}

SeriesRowData series_row_data(const State& s, const SystemMetrics& m, const EquilibriumReport& eq, double dt) {
  double ci = 0, ca = 0;
  int ni = 0;
  for (const auto& c : m.cells) {
    if (std::isfinite(c.consistency.mean_interior)) ci += c.consistency.mean_interior, ++ni;
    ca += c.consistency.mean_all;
  }
  return {s, m, eq, dt, mean_shape(m), ni ? ci / ni : NAN, ca / m.cells.size()};
}

const std::vector<SeriesColumn>& series_columns() {
  using C = SeriesCol;
  static const std::vector<SeriesColumn> t = in_handle_order<SeriesColumn>({
      {C::step, "step", "", [](const TR& r) -> CsvValue { return as_long(r.state.step); }},
      {C::time, "time_s", "s", [](const TR& r) -> CsvValue { return r.state.time; }},
      {C::dt, "dt_s", "s", [](const TR& r) -> CsvValue { return r.dt; }},
      {C::x_target, "x_over_x0_target", "1", [](const TR& r) -> CsvValue { return r.state.cells[0].x_over_x0; }},
      {C::A, "mean_A_m2", "m^2", [](const TR& r) -> CsvValue { return r.ms.A; }},
      {C::P, "mean_P_m", "m", [](const TR& r) -> CsvValue { return r.ms.P; }},
      {C::D, "mean_D_m", "m", [](const TR& r) -> CsvValue { return r.ms.D; }},
      {C::R, "mean_R", "1", [](const TR& r) -> CsvValue { return r.ms.R; }},
      {C::EL, "mean_EL", "1", [](const TR& r) -> CsvValue { return r.ms.EL; }},
      {C::C, "mean_C", "1", [](const TR& r) -> CsvValue { return r.ms.C; }},
      {C::pressure, "mean_pressure_Pa", "Pa", [](const TR& r) -> CsvValue { return r.m.mean_pressure; }},
      {C::residual, "pressure_residual", "1", [](const TR& r) -> CsvValue { return r.m.mean_residual; }},
      {C::fluid_mass, "fluid_mass_kg", "kg", [](const TR& r) -> CsvValue { return r.m.fluid_mass; }},
      {C::kinetic_energy, "kinetic_energy_J", "J", [](const TR& r) -> CsvValue { return r.m.kinetic_energy; }},
      {C::v_rms, "v_rms_m_s", "m/s", [](const TR& r) -> CsvValue { return r.m.v_rms; }},
      {C::consistency_interior, "consistency_interior", "1", [](const TR& r) -> CsvValue { return r.consistency_interior; }},
      {C::consistency_all, "consistency_all", "1", [](const TR& r) -> CsvValue { return r.consistency_all; }},
      {C::eq_distance, "eq_distance", "1", [](const TR& r) -> CsvValue { return r.eq.distance; }},
      {C::eq_pressure, "eq_pressure", "1", [](const TR& r) -> CsvValue { return r.eq.pressure; }},
      {C::eq_mass, "eq_mass", "1", [](const TR& r) -> CsvValue { return r.eq.mass; }},
      {C::eq_area, "eq_area", "1", [](const TR& r) -> CsvValue { return r.eq.area; }},
      {C::eq_speed, "eq_speed", "1", [](const TR& r) -> CsvValue { return r.eq.speed; }},
      {C::eq_pressure_cell, "eq_pressure_cell", "", [](const TR& r) -> CsvValue { return as_long(r.eq.pressure_cell); }},
      {C::eq_area_cell, "eq_area_cell", "", [](const TR& r) -> CsvValue { return as_long(r.eq.area_cell); }},
  }, static_cast<size_t>(C::count_), "timeseries.csv");
  return t;
}

void write_csv_value(std::ostream& o, const CsvValue& v) {
  std::visit([&](const auto& x) { o << x; }, v);
}

double CsvTable::to_number(const std::string& s) { return s.empty() ? NAN : std::strtod(s.c_str(), nullptr); }

namespace {
// Split at commas (the files quote nothing), trimming spaces at each end.
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  size_t from = 0;
  for (;;) {
    const size_t at = line.find(',', from);
    std::string f = line.substr(from, at == std::string::npos ? std::string::npos : at - from);
    const size_t a = f.find_first_not_of(' '), b = f.find_last_not_of(' ');
    out.push_back(a == std::string::npos ? std::string() : f.substr(a, b - a + 1));
    if (at == std::string::npos) return out;
    from = at + 1;
  }
}
}  // namespace

void CsvTable::read(const std::vector<std::pair<std::string, bool>>& cols) {
  std::ifstream in(path_);
  if (!in) throw std::runtime_error(path_ + ": cannot open");
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path_ + ": empty (no header line)");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const auto head = split(line);
  at_.assign(cols.size(), -1);
  for (size_t k = 0; k < cols.size(); ++k) {
    for (size_t p = 0; p < head.size(); ++p)
      if (head[p] == cols[k].first) at_[k] = static_cast<int>(p);
    if (at_[k] < 0 && !cols[k].second) throw std::runtime_error(path_ + ": no column " + cols[k].first);
  }
  for (long n = 2; std::getline(in, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    auto f = split(line);
    if (f.size() != head.size())
      throw std::runtime_error(path_ + ": line " + std::to_string(n) + ": " + std::to_string(f.size()) +
                               " fields, the header has " + std::to_string(head.size()));
    cells_.push_back(std::move(f));
  }
}

const std::string& CsvTable::field(size_t r, size_t col) const {
  const int p = at_.at(col);
  return p < 0 ? empty_ : cells_.at(r)[static_cast<size_t>(p)];
}

}  // namespace drycell
