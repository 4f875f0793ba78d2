#include "results.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include "io/run_folder.hpp"
#include "io/run_tables.hpp"
#include <stdexcept>

namespace drycell::validation {

double CaseRun::wall_time() const {
  double t = 0;
  for (const auto& s : states) t += s.wall_time;
  return t;
}

long CaseRun::steps() const {
  long n = 0;
  for (const auto& s : states) n += s.steps;
  return n;
}

const StateRow* CaseRun::at(double x) const {
  for (const auto& s : states)
    if (std::abs(s.x_nominal - x) < 1e-9) return &s;
  return nullptr;
}

namespace {

// cells.csv through its column table (io/run_tables.hpp). The fluid-order
// columns exist in run folders made since 2026-12-16, the consistency spread
// since 2026-12-23; an older folder simply has none (the fluid-order check then
// says NOT APPLICABLE, the consistency check judges the cell means alone).
void read_cells(const std::string& path, StateRow& row) {
  if (!std::filesystem::exists(path)) return;  // unstable states write no cells.csv
  using C = CellCol;
  const CsvTable t(path, cell_columns());
  const size_t n = t.rows();
  for (size_t k = 0; k < n; ++k) {
    row.cell_consistency.push_back(t.number(k, C::consistency_interior_mean));
    row.cell_norm["A/A0"].push_back(t.number(k, C::A_norm)), row.cell_norm["P/P0"].push_back(t.number(k, C::P_norm));
    row.cell_norm["D/D0"].push_back(t.number(k, C::D_norm)), row.cell_norm["R/R0"].push_back(t.number(k, C::R_norm));
    row.cell_norm["EL/EL0"].push_back(t.number(k, C::EL_norm)), row.cell_norm["C/C0"].push_back(t.number(k, C::C_norm));
    row.mean_A_um2 += t.number(k, C::A) * 1e12, row.mean_P_um += t.number(k, C::P) * 1e6;
    row.mean_D_um += t.number(k, C::D) * 1e6;
    row.mean_R += t.number(k, C::R), row.mean_EL += t.number(k, C::EL), row.mean_C += t.number(k, C::C);
    if (t.has(C::nearest_neighbour_ratio)) row.cell_nearest_ratio.push_back(t.number(k, C::nearest_neighbour_ratio));
    if (t.has(C::consistency_interior_sd)) {
      const double n_in = t.number(k, C::n_interior);
      row.cell_n_interior.push_back(static_cast<int>(n_in));
      row.cell_consistency_se.push_back(t.number(k, C::consistency_interior_sd) / std::sqrt(n_in));
    }
  }
  if (n) {
    row.mean_A_um2 /= n, row.mean_P_um /= n, row.mean_D_um /= n;
    row.mean_R /= n, row.mean_EL /= n, row.mean_C /= n;
  }
}

// The reading and the pore areas from a state's summary.json (absent for an
// unstable state: then nothing is read).
void read_state_summary(const std::string& path, StateRow& row, std::string& reading) {
  std::ifstream f(path);
  if (!f) return;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(f);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": not valid JSON (" + e.what() + ")");
  }
  if (j.contains("reading") && j["reading"].is_string()) reading = j["reading"].get<std::string>();
  if (j.contains("tissue") && j["tissue"].contains("pores"))
    for (const auto& p : j["tissue"]["pores"]) row.pore_A_m2.push_back(p.value("A_m2", NAN));
}

}  // namespace

void parse_case_name(CaseRun& run) {
  const std::string& n = run.name;
  const auto a = n.find('_'), b = n.rfind('_');
  run.variant = a != b ? n.substr(a + 1, b - a - 1) : n;
  run.resolution = n.substr(b + 1);
}

void read_results(CaseRun& run) {
  const std::string path = run.folder + "/sweep.csv";
  if (!std::filesystem::exists(path)) throw std::runtime_error(path + ": missing (the run did not finish)");
  using C = SweepCol;
  const CsvTable t(path, sweep_columns());  // io/run_tables.hpp: the writer's own table
  run.states.clear();
  for (size_t k = 0; k < t.rows(); ++k) {
    auto v = [&](C c) { return t.number(k, c); };
    StateRow r;
    r.x_nominal = v(C::x_nominal);
    r.x_measured = v(C::x_measured);
    r.A = v(C::A), r.D = v(C::D), r.P = v(C::P), r.R = v(C::R), r.EL = v(C::EL), r.C = v(C::C);
    r.iA = v(C::iA), r.iD = v(C::iD), r.iP = v(C::iP), r.iR = v(C::iR), r.iEL = v(C::iEL), r.iC = v(C::iC);
    r.porosity = v(C::porosity), r.porosity_norm = v(C::porosity_norm), r.pore_A_norm = v(C::pore_A_norm);
    r.tissue_A_norm = v(C::tissue_A_norm);
    r.mass_balance = v(C::mass_balance), r.pressure = v(C::pressure), r.residual = v(C::residual);
    r.consistency = v(C::consistency), r.consistency_all = v(C::consistency_all);
    r.steps = std::atol(t.text(k, C::steps).c_str());
    r.sim_time = v(C::sim_time), r.wall_time = v(C::wall_time);
    r.equilibrium = t.text(k, C::equilibrium) == "1";
    r.stop_reason = t.text(k, C::stop_reason);
    r.particles = std::atol(t.text(k, C::particles).c_str()), r.cells = std::atol(t.text(k, C::cells).c_str());
    r.diagnostic = t.text(k, C::diagnostic);
    const std::string dir = run.folder + "/" + state_folder_name(r.x_nominal);
    read_cells(dir + "/cells.csv", r);
    read_state_summary(dir + "/summary.json", r, run.reading);
    run.states.push_back(std::move(r));
  }
  // Each pore against its own fresh area.
  if (!run.states.empty() && run.states.front().x_nominal >= 1.0) {
    const auto& fresh = run.states.front().pore_A_m2;
    for (auto& r : run.states)
      if (r.pore_A_m2.size() == fresh.size())
        for (size_t k = 0; k < fresh.size(); ++k) r.pore_A_norm_each.push_back(r.pore_A_m2[k] / fresh[k]);
  }
}

}  // namespace drycell::validation
