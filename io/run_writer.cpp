#include "run_writer.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <omp.h>

#include "atomic_file.hpp"
#include "json.hpp"
#include "peak_memory.hpp"
#include "provenance.hpp"
#include "run_folder.hpp"
#include "run_tables.hpp"
#include "snapshot.hpp"

namespace drycell {
namespace fs = std::filesystem;
namespace {

std::string cells_csv(const State& s, const SystemMetrics& m, const SystemMetrics* fresh) {
  std::ostringstream o;
  o << std::setprecision(9) << csv_header(cell_columns());
  for (size_t k = 0; k < m.cells.size(); ++k) write_csv_row(o, cell_columns(), CellRowData{s, m, fresh, k});
  return o.str();
}

// Nothing unstable is reported as a result: its measured columns are NaN;
// the run columns and the diagnostic say what happened.
std::string sweep_row(const StateRecord& r, const State& s) {
  std::ostringstream o;
  o << std::setprecision(9);
  write_csv_row(o, sweep_columns(), SweepRowData{r, s, summarise_consistency(r.result.final)}, r.result.diag.unstable);
  return o.str();
}

void normalised_json(Json& j, const std::string& key, const Normalised& n) {
  j.begin_object(key)
      .field("cells", n.n_cells)
      .field("A_over_A0", n.A)
      .field("D_over_D0", n.D)
      .field("P_over_P0", n.P)
      .field("R_over_R0", n.R)
      .field("EL_over_EL0", n.EL)
      .field("C_over_C0", n.C)
      .field("x_over_x0_measured", n.x_measured)
      .end_object();
}

std::string state_summary(const Scene& sc, const State& s, const StateRecord& rec, const FinishedState& f) {
  const StateResult& r = rec.result;
  const MeanShape& ms = rec.mean;
  const ConsistencySummary cs = summarise_consistency(r.final);
  Json j;
  j.begin_object();
  j.field("case", sc.name).field("case_file", sc.case_file).field("material", sc.material.name);
  j.field("scene", sc.scene_kind).field("wall_particles_per_side", sc.layout.per_side);
  j.begin_array("effects");
  for (const auto& e : f.effects) j.item(e);
  j.end_array();
  j.field("particles", s.p.size()).field("fluid_particles", s.n_fluid()).field("wall_particles", s.n_wall());
  j.field("cells", static_cast<long>(s.cells.size()));
  j.field("x_over_x0_nominal", r.x_nominal);
  if (!r.diag.unstable) j.field("x_over_x0_measured", rec.all.x_measured);
  j.field("reading", sc.drying.reading == DryingReading::TurgorControlled ? "turgor_controlled" : "prescribed_moisture");
  j.field("settle", sc.fast_settle ? "fast" : "dynamics");
  j.field("kernel", sc.kernel == kernel::Kind::Quartic ? "quartic" : "wendland_c2");
  j.field("ramp", sc.drying.adaptive() ? "adaptive" : "fixed").field("ramp_time_s", sc.drying.ramp_time);
  if (sc.drying.adaptive())
    j.field("ramp_density_floor", sc.drying.density_floor).field("ramp_wait_limit_s", sc.drying.wait_limit);
  if (sc.fast_settle)
    j.begin_object("fast_settle")
        .field("viscosity_factor", sc.fast.viscosity_factor)
        .field("osmosis_factor", sc.fast.osmosis_factor)
        .field("wall_inertia", sc.fast.wall_inertia)
        .end_object();
  j.field("steps", r.steps).field("simulated_time_s", r.sim_time).field("wall_time_s", r.wall_time);
  j.field("threads", omp_get_max_threads()).field("git_revision", git_revision());
  j.field("equilibrium", r.equilibrium).field("stop_reason", r.stop_reason);
  if (!r.diag.check.empty()) {  // an instability, or the adaptive ramp's physical limit
    j.begin_object("diagnostic")
        .field("check", r.diag.check)
        .field("step", r.diag.step)
        .field("time_s", r.diag.time)
        .field("cell", r.diag.cell)
        .field("particle", r.diag.particle)
        .field("value", r.diag.value)
        .field("message", r.diag.message)
        .end_object();
  }
  j.begin_object("equilibrium_distance")
      .field("pressure", r.eq.pressure)
      .field("mass", r.eq.mass)
      .field("area", r.eq.area)
      .field("speed", r.eq.speed)
      .field("max", r.eq.distance)
      .field("pressure_cell", r.eq.pressure_cell)
      .field("area_cell", r.eq.area_cell)
      .field("fluid_drift_m_s", r.eq.fluid_drift)
      .end_object();
  j.begin_object("equilibrium_criteria")
      .field("window_s", sc.run.eq.window)
      .field("windows", sc.run.eq.windows)
      .field("pressure_tol", sc.run.eq.pressure_tol)
      .field("mass_tol", sc.run.eq.mass_tol)
      .field("area_tol", sc.run.eq.area_tol)
      .field("speed_tol_m_s", sc.run.eq.speed_tol)
      .end_object();
  j.begin_object("time_step")
      .field("dt_min_s", r.dt_min)
      .field("dt_max_s", r.dt_max)
      .field("stability_limit_s", r.dt_limit)
      .field("limited_by", r.dt_limiter)
      .end_object();
  j.field("neighbour_list_builds", f.neighbour_builds);
  // What the state cost against what the loader estimated for the case (the
  // estimate is of the set-up; docs/case-files.md). The peak is the process's.
  j.begin_object("memory")
      .field("estimated_MiB", sc.size.bytes / (1024.0 * 1024.0))
      .field("estimated_neighbour_entries", sc.size.pairs)
      .field("neighbour_list_entries", f.neighbour_entries)
      .field("peak_rss_MiB", peak_rss_mib())
      .end_object();
  // Nothing unstable is reported as a result: an unstable state has its
  // diagnostic, unstable.xyz and last_good.xyz, and no measured blocks.
  if (r.diag.unstable) {
    j.end_object();
    return j.str();
  }
  j.begin_object("final")
      .field("mean_A_m2", ms.A)
      .field("mean_P_m", ms.P)
      .field("mean_D_m", ms.D)
      .field("mean_R", ms.R)
      .field("mean_EL", ms.EL)
      .field("mean_C", ms.C)
      .field("mean_pressure_Pa", r.final.mean_pressure)
      .field("pressure_residual", r.final.mean_residual)
      .field("fluid_mass_kg", r.final.fluid_mass)
      .field("mass_balance_error", r.mass_balance)
      .field("wall_mass_kg", r.final.wall_mass)
      .field("kinetic_energy_J", r.final.kinetic_energy)
      .field("v_rms_m_s", r.final.v_rms)
      .field("consistency_error", cs.interior_mean)
      .field("consistency_measure", "mean over fluid particles with full support (2h inside the wall) of sum_j V_j W_ij - 1")
      .field("consistency_interior_cell_min", cs.interior_min)
      .field("consistency_interior_cell_max", cs.interior_max)
      .field("consistency_all_mean", cs.all_mean)
      .field("consistency_all_particle_min", cs.all_min)
      .field("consistency_all_particle_max", cs.all_max);
  {
    // The fluid's order behind the consistency error (docs/consistency.md).
    double fill = 0, nn = 0, nn_min = INFINITY, spread = 0, hs = 0;
    const auto& cells = r.final.cells;
    for (const auto& c : cells) {
      fill += c.order.fill / cells.size(), nn += c.order.nearest_ratio / cells.size();
      nn_min = std::min(nn_min, c.order.nearest_ratio), spread = std::max(spread, c.order.mass_spread);
      hs += c.order.h_over_spacing / cells.size();
    }
    j.field("fluid_fill_mean", fill)
        .field("nearest_neighbour_ratio_mean", nn)
        .field("nearest_neighbour_ratio_cell_min", nn_min)
        .field("fluid_mass_spread_max", spread)
        .field("h_over_spacing", hs);
  }
  j.end_object();
  j.begin_object("tissue")
      .field("tissue_area_m2", r.final.tissue_area)
      .field("porosity", rec.porosity)
      .field("porosity_over_porosity0", rec.porosity_norm)
      .field("tissue_A_over_A0", rec.tissue_area_norm)
      .field("pore_A_over_A0", rec.pore_area_norm);
  j.begin_array("pores");
  for (const auto& p : r.final.pores)
    j.begin_object().field("slot", p.slot).field("A_m2", p.A).field("P_m", p.P).end_object();
  j.end_array();
  j.end_object();
  normalised_json(j, "normalised_all_cells", rec.all);
  normalised_json(j, "normalised_interior_cells", rec.interior);
  j.end_object();
  return j.str();
}

}  // namespace

RunFolderWriter::RunFolderWriter(const Scene& sc, std::string out_dir)
    : sc_(sc), out_(std::move(out_dir)), sweep_(csv_header(sweep_columns())) {}

void RunFolderWriter::resume_from(std::string sweep_csv, std::string series_csv) {
  sweep_ = std::move(sweep_csv);
  resumed_series_ = std::move(series_csv);
}

void RunFolderWriter::state_begin(int, double x, bool resumed) {
  x_ = x;
  folder_ = (fs::path(out_) / state_folder_name(x)).string();
  tag_ = sc_.name + " X/X0=" + std::to_string(x);
  last_good_.clear();
  series_.str("");
  series_ << std::setprecision(9);
  if (resumed)
    series_ << resumed_series_;
  else
    series_ << csv_header(series_columns());
}

void RunFolderWriter::sample(const Simulation& sim, const SystemMetrics& m, const EquilibriumReport& eq, double dt) {
  write_csv_row(series_, series_columns(), series_row_data(sim.state(), m, eq, dt));
}

// One file a snapshot, written whole (temporary file, then rename), so an
// interrupted run never leaves half a frame.
void RunFolderWriter::snapshot(const Simulation& sim) {
  const State& s = sim.state();
  const std::string dir = folder_ + "/snapshots";
  fs::create_directories(dir);
  char name[32];
  std::snprintf(name, sizeof name, "step_%09ld.xyz", s.step);
  std::ostringstream c;
  c << std::setprecision(9) << tag_ << " step " << s.step << " t = " << s.time << " s";
  atomic_write(dir + "/" + name, snapshot_extxyz(s, c.str()));
}

void RunFolderWriter::unstable(const State& good, const Diagnostic& d) {
  last_good_ = snapshot_extxyz(good, "last good state before: " + d.message);
}

void RunFolderWriter::state_done(const FinishedState& f) {
  const StateRecord& rec = f.record;
  const State& s = f.state;
  fs::create_directories(folder_);
  const std::string base = folder_ + "/";
  atomic_write(base + "timeseries.csv", series_.str());
  if (rec.result.diag.unstable) {
    // Nothing unstable is written as a result: only the diagnostic state.
    atomic_write(base + "unstable.xyz", snapshot_extxyz(s, tag_ + " " + rec.result.diag.message));
    if (!last_good_.empty()) atomic_write(base + "last_good.xyz", last_good_);
    fs::remove(base + "cells.csv");
    fs::remove(base + "final.xyz");
    fs::remove(base + "final.vtk");
  } else {
    atomic_write(base + "cells.csv", cells_csv(s, rec.result.final, f.fresh));
    atomic_write(base + "final.xyz", snapshot_extxyz(s, tag_));
    atomic_write(base + "final.vtk", snapshot_vtk(s, tag_));
  }
  atomic_write(base + "summary.json", state_summary(sc_, s, rec, f));
  sweep_ += sweep_row(rec, s);
  // Rewritten after every state: a long sweep shows what it has so far.
  atomic_write(out_ + "/sweep.csv", sweep_);
}

void RunFolderWriter::write_summary(const SweepResult& res) const {
  Json j;
  j.begin_object();
  j.field("case", sc_.name).field("case_file", sc_.case_file).field("material", sc_.material.name);
  j.field("git_revision", git_revision()).field("build", build_flags()).field("threads", omp_get_max_threads());
  j.field("wall_time_s", res.wall_time).field("all_equilibrium", res.all_equilibrium);
  j.begin_array("states");
  for (const auto& r : res.states) {
    j.begin_object()
        .field("x_over_x0_nominal", r.result.x_nominal)
        .field("x_over_x0_measured", r.all.x_measured)
        .field("folder", state_folder_name(r.result.x_nominal))
        .field("equilibrium", r.result.equilibrium)
        .field("stop_reason", r.result.stop_reason)
        .field("steps", r.result.steps)
        .field("wall_time_s", r.result.wall_time)
        .end_object();
  }
  j.end_array();
  j.end_object();
  atomic_write(out_ + "/summary.json", j.str());
}

}  // namespace drycell
