#pragma once
// The columns of the CSV files in a run folder, each declared once as data
// (the way SWIFT's hydro_io.h declares an output field): its name, its unit
// and how the value is got. The writer (io/run_writer.cpp) iterates these
// tables; the reader (validation/results.cpp) finds each column through the
// same declaration, by its handle. A column's name, place and count live
// here only: adding one is one enum name and one table row (docs/architecture.md).
#include <iosfwd>
#include <string>
#include <variant>
#include <vector>

#include "model/sweep.hpp"

namespace drycell {

// A value as written: numbers with 9 significant digits, integers as they
// are, text as it is (free text has no commas or line breaks).
using CsvValue = std::variant<double, long, std::string>;

template <class Row, class Id>
struct CsvColumn {
  Id id;             // the handle readers use; the table is in handle order
  const char* name;  // header
  const char* unit;  // SI unit; "1" dimensionless; "" a count, flag, index or text
  CsvValue (*get)(const Row&);
  // sweep.csv: NaN in the row of an unstable state (nothing unstable is a result).
  bool measured = false;
  // A reader accepts a file without it (added after run folders already existed).
  bool optional = false;
};

// Consistency error over the cells of a state (sweep.csv and summary.json).
struct ConsistencySummary {
  double interior_mean = 0, interior_min = 0, interior_max = 0, all_mean = 0, all_min = 0, all_max = 0;
};
ConsistencySummary summarise_consistency(const SystemMetrics& m);

// ---- sweep.csv: one row per dryness state
struct SweepRowData {
  const StateRecord& rec;
  const State& state;
  ConsistencySummary cs;
};
enum class SweepCol {
  x_nominal, x_measured, A, D, P, R, EL, C, iA, iD, iP, iR, iEL, iC, porosity, porosity_norm, pore_A_norm,
  tissue_A_norm, mass_balance, pressure, residual, consistency, consistency_all, steps, sim_time, wall_time,
  equilibrium, stop_reason, particles, cells, diagnostic, count_
};
using SweepColumn = CsvColumn<SweepRowData, SweepCol>;
const std::vector<SweepColumn>& sweep_columns();

// ---- state_<X>/cells.csv: one row per cell at the end of a state
struct CellRowData {
  const State& state;
  const SystemMetrics& m;
  const SystemMetrics* fresh;  // the reference (null for the fresh state: ratios against itself)
  size_t k;                    // the cell
};
enum class CellCol {
  cell, slot, on_boundary, A, P, D, R, major, minor, EL, C, A_norm, P_norm, D_norm, R_norm, EL_norm, C_norm,
  pressure, fluid_mass, x_measured, Z, consistency_interior_mean, consistency_interior_min,
  consistency_interior_max, consistency_all_mean, consistency_all_min, consistency_all_max, n_interior,
  fluid_fill, nearest_neighbour_ratio, fluid_mass_spread, h_over_spacing, turgor_pressure,
  consistency_interior_sd, count_
};
using CellColumn = CsvColumn<CellRowData, CellCol>;
const std::vector<CellColumn>& cell_columns();

// ---- state_<X>/timeseries.csv: one row every [run] sample_interval steps
struct SeriesRowData {
  const State& state;
  const SystemMetrics& m;
  const EquilibriumReport& eq;
  double dt;
  MeanShape ms;
  double consistency_interior, consistency_all;  // means over cells
};
SeriesRowData series_row_data(const State& s, const SystemMetrics& m, const EquilibriumReport& eq, double dt);
enum class SeriesCol {
  step, time, dt, x_target, A, P, D, R, EL, C, pressure, residual, fluid_mass, kinetic_energy, v_rms,
  consistency_interior, consistency_all, eq_distance, eq_pressure, eq_mass, eq_area, eq_speed, eq_pressure_cell,
  eq_area_cell, count_
};
using SeriesColumn = CsvColumn<SeriesRowData, SeriesCol>;
const std::vector<SeriesColumn>& series_columns();

// ---- writing: the header line and one row, as the writer puts them
template <class Row, class Id>
std::string csv_header(const std::vector<CsvColumn<Row, Id>>& table) {
  std::string h;
  for (const auto& c : table) h += (h.empty() ? "" : ",") + std::string(c.name);
  return h + "\n";
}
void write_csv_value(std::ostream& o, const CsvValue& v);  // o at 9 significant digits
// `nan_measured`: the measured columns as "nan" (an unstable state's sweep row).
template <class Row, class Id>
void write_csv_row(std::ostream& o, const std::vector<CsvColumn<Row, Id>>& table, const Row& r,
                   bool nan_measured = false) {
  for (size_t k = 0; k < table.size(); ++k) {
    if (k) o << ",";
    if (nan_measured && table[k].measured)
      o << "nan";
    else
      write_csv_value(o, table[k].get(r));
  }
  o << "\n";
}

// ---- reading: a file written with one of these tables, columns found by name
class CsvTable {
 public:
  // Throws std::runtime_error naming the file for a missing file or a
  // missing column that is not optional.
  template <class Row, class Id>
  CsvTable(const std::string& path, const std::vector<CsvColumn<Row, Id>>& table) : path_(path) {
    std::vector<std::pair<std::string, bool>> cols;
    for (const auto& c : table) cols.emplace_back(c.name, c.optional);
    read(cols);
  }
  size_t rows() const { return cells_.size(); }
  template <class Id>
  bool has(Id c) const { return at_[static_cast<size_t>(c)] >= 0; }
  // The text of column c in row r ("" if the file has no such column).
  template <class Id>
  const std::string& text(size_t r, Id c) const { return field(r, static_cast<size_t>(c)); }
  template <class Id>
  double number(size_t r, Id c) const { return to_number(text(r, c)); }
  static double to_number(const std::string& s);  // "" -> NaN

 private:
  void read(const std::vector<std::pair<std::string, bool>>& cols);
  const std::string& field(size_t r, size_t col) const;
  std::string path_;
  std::vector<int> at_;  // table column -> position in the file, -1 absent
  std::vector<std::vector<std::string>> cells_;
  std::string empty_;
};

}  // namespace drycell
