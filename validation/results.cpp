#include "results.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include "fccp.hpp"
#include "io/run_folder.hpp"
#include <sstream>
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

double num(const std::string& s) { return s.empty() ? NAN : std::strtod(s.c_str(), nullptr); }

// The fluid-order column exists in run folders made since 2026-12-16; an
// older folder simply has none (the check then says NOT APPLICABLE).
void read_nearest_ratio(const std::string& path, StateRow& row) {
  io::CSVReader<1, io::trim_chars<' '>, io::no_quote_escape<','>> in(path);
  in.read_header(io::ignore_extra_column | io::ignore_missing_column, "nearest_neighbour_ratio");
  if (!in.has_column("nearest_neighbour_ratio")) return;
  std::string v;
  while (in.read_row(v)) row.cell_nearest_ratio.push_back(num(v));
}

void read_cells(const std::string& path, StateRow& row) {
  if (!std::filesystem::exists(path)) return;  // unstable states write no cells.csv
  io::CSVReader<13, io::trim_chars<' '>, io::no_quote_escape<','>> in(path);
  in.read_header(io::ignore_extra_column, "consistency_interior_mean", "A_m2", "P_m", "D_m", "R", "EL", "C",
                 "A_over_A0", "P_over_P0", "D_over_D0", "R_over_R0", "EL_over_EL0", "C_over_C0");
  std::string c, A, P, D, R, EL, C, An, Pn, Dn, Rn, ELn, Cn;
  int n = 0;
  while (in.read_row(c, A, P, D, R, EL, C, An, Pn, Dn, Rn, ELn, Cn)) {
    row.cell_consistency.push_back(num(c));
    row.cell_norm["A/A0"].push_back(num(An)), row.cell_norm["P/P0"].push_back(num(Pn));
    row.cell_norm["D/D0"].push_back(num(Dn)), row.cell_norm["R/R0"].push_back(num(Rn));
    row.cell_norm["EL/EL0"].push_back(num(ELn)), row.cell_norm["C/C0"].push_back(num(Cn));
    row.mean_A_um2 += num(A) * 1e12, row.mean_P_um += num(P) * 1e6, row.mean_D_um += num(D) * 1e6;
    row.mean_R += num(R), row.mean_EL += num(EL), row.mean_C += num(C);
    ++n;
  }
  read_nearest_ratio(path, row);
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
  io::CSVReader<31, io::trim_chars<' '>, io::no_quote_escape<','>> in(path);
  in.read_header(io::ignore_no_column, "x_over_x0_nominal", "x_over_x0_measured", "A_over_A0", "D_over_D0",
                 "P_over_P0", "R_over_R0", "EL_over_EL0", "C_over_C0", "interior_A_over_A0", "interior_D_over_D0",
                 "interior_P_over_P0", "interior_R_over_R0", "interior_EL_over_EL0", "interior_C_over_C0", "porosity",
                 "porosity_over_porosity0", "pore_A_over_A0", "tissue_A_over_A0", "mass_balance_error",
                 "mean_pressure_Pa", "pressure_residual", "consistency_interior", "consistency_all", "steps",
                 "simulated_time_s", "wall_time_s", "equilibrium", "stop_reason", "particles", "cells", "diagnostic");
  std::string f[31];
  run.states.clear();
  while (in.read_row(f[0], f[1], f[2], f[3], f[4], f[5], f[6], f[7], f[8], f[9], f[10], f[11], f[12], f[13], f[14],
                     f[15], f[16], f[17], f[18], f[19], f[20], f[21], f[22], f[23], f[24], f[25], f[26], f[27], f[28],
                     f[29], f[30])) {
    StateRow r;
    r.x_nominal = num(f[0]);
    r.x_measured = num(f[1]);
    r.A = num(f[2]), r.D = num(f[3]), r.P = num(f[4]), r.R = num(f[5]), r.EL = num(f[6]), r.C = num(f[7]);
    r.iA = num(f[8]), r.iD = num(f[9]), r.iP = num(f[10]), r.iR = num(f[11]), r.iEL = num(f[12]), r.iC = num(f[13]);
    r.porosity = num(f[14]), r.porosity_norm = num(f[15]), r.pore_A_norm = num(f[16]), r.tissue_A_norm = num(f[17]);
    r.mass_balance = num(f[18]), r.pressure = num(f[19]), r.residual = num(f[20]);
    r.consistency = num(f[21]), r.consistency_all = num(f[22]);
    r.steps = std::atol(f[23].c_str());
    r.sim_time = num(f[24]), r.wall_time = num(f[25]);
    r.equilibrium = f[26] == "1";
    r.stop_reason = f[27];
    r.particles = std::atol(f[28].c_str()), r.cells = std::atol(f[29].c_str());
    r.diagnostic = f[30];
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
