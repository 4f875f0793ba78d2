#pragma once
// What the validation reads back from run folders (it never re-simulates to
// judge): each case's sweep table and per-cell consistency.
#include <map>
#include <string>
#include <vector>

namespace drycell::validation {

struct StateRow {
  double x_nominal = 0, x_measured = 0;
  double A = 0, D = 0, P = 0, R = 0, EL = 0, C = 0;        // all cells
  double iA = 0, iD = 0, iP = 0, iR = 0, iEL = 0, iC = 0;  // interior cells
  double porosity = 0, porosity_norm = 0, pore_A_norm = 0, tissue_A_norm = 0;
  double mass_balance = 0, pressure = 0, residual = 0, consistency = 0, consistency_all = 0;
  long steps = 0;
  double sim_time = 0, wall_time = 0;
  bool equilibrium = false;
  std::string stop_reason, diagnostic;
  long particles = 0, cells = 0;
  std::vector<double> cell_consistency;  // per cell: interior mean (NaN if no interior particle)
  // Per cell: the standard error of that mean, sd(e_i) / sqrt(n_interior)
  // (NaN below two interior particles). Empty for run folders made before
  // 2026-12-23, which record no spread: the check then judges the mean alone.
  std::vector<double> cell_consistency_se;
  std::vector<int> cell_n_interior;  // per cell, where cell_consistency_se is recorded
  double mean_A_um2 = 0, mean_P_um = 0, mean_D_um = 0, mean_R = 0, mean_EL = 0, mean_C = 0;  // absolute, over cells
  // Per cell (cells.csv) and per pore (summary.json, against the fresh state):
  // the scatter behind a tissue mean, which sets a claim's noise margin.
  std::map<std::string, std::vector<double>> cell_norm;  // "A/A0", "P/P0", ... per cell
  std::vector<double> pore_A_norm_each;
  std::vector<double> pore_A_m2;  // absolute pore areas of this state
  std::vector<double> cell_nearest_ratio;  // per cell: nearest-neighbour distance / spacing (cells.csv)
};

struct CaseRun {
  std::string name, case_file, folder;
  std::string material, scene, variant, resolution;
  // Drying reading: set_metadata takes it from the case file, summary.json
  // repeats it; this default is only a hand-built run's (tests).
  std::string reading = "turgor_controlled";
  // What the checks select by (validation/checks/case_set.hpp), filled by the
  // runner from the case file; unset in a run built by hand (tests).
  int removed_cells = -1;               // cells removed for pores: 0 for a dense tissue or a single cell
  int layout_cells = -1;                // cells of the tissue's layout before removal
  int per_side = 0;                     // wall particles a side: the resolution
  double dt_factor = 0;                 // [run] dt_factor of an adaptive step; 0 for a fixed dt
  // A step twin (validation/step_twins.hpp): the name of the case it repeats
  // at another dt_factor; empty for a case of the profile's list. A twin is
  // only a noise measure: the checks compare the case with it, never count it.
  std::string step_twin_of;
  std::vector<double> planned_states;   // nominal X/X0 the case lists, down to the profile's lowest state
  int expected_states = 0;
  bool reused = false;
  bool resumed = false;  // continued from the checkpoint of an interrupted run
  int exit_code = 0;
  std::vector<StateRow> states;
  double wall_time() const;
  long steps() const;
  const StateRow* at(double x) const;  // the row of nominal state x, if it ran
  const StateRow* last() const { return states.empty() ? nullptr : &states.back(); }
};

// Case names follow <material>_<variant>_<resolution>: fills variant and
// resolution from run.name (the whole name is the variant if it has one '_').
void parse_case_name(CaseRun& run);

// Reads OUT/sweep.csv and each state's cells.csv. Throws std::runtime_error
// naming the file when something is missing or malformed.
void read_results(CaseRun& run);

}  // namespace drycell::validation
