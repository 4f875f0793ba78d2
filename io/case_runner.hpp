#pragma once
// Runs a scene state by state and writes its run folder:
//   OUT/summary.json             the case and every state in brief
//   OUT/sweep.csv                one row per state (normalised metrics ...)
//   OUT/state_<X>/summary.json   the state in full
//   OUT/state_<X>/timeseries.csv measurements during the run
//   OUT/state_<X>/cells.csv      final per-cell measurements
//   OUT/state_<X>/final.xyz|vtk  final particles (OVITO | ParaView)
//   OUT/checkpoint.bin           while a sweep runs, if [run] checkpoint_interval > 0
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/normalise.hpp"
#include "model/run_state.hpp"
#include "scene.hpp"

namespace drycell {

struct RunOptions {
  std::string out_dir;
  bool resume = false;  // continue from OUT/checkpoint.bin (io/checkpoint.hpp)
  // Tests: stop the sweep (throw SweepInterrupted) right after writing this
  // many checkpoints, as a kill at any moment before the next one would.
  int stop_after_checkpoints = 0;
  // Called often with (state X/X0, step, simulated time, distance to equilibrium).
  std::function<void(double, long, double, double)> progress;
};

struct StateRecord {
  StateResult result;
  Normalised all, interior;
  MeanShape mean;
  double porosity = 0, porosity_norm = 0, pore_area_norm = 0, tissue_area_norm = 0;
  std::string folder;
};

struct SceneResult {
  std::vector<StateRecord> states;
  bool all_equilibrium = true;
  double wall_time = 0;
};

struct SweepInterrupted : std::runtime_error {
  SweepInterrupted() : std::runtime_error("sweep interrupted after a checkpoint") {}
};

SceneResult run_scene(const Scene& sc, const RunOptions& opt);
// The set-up state a scene's sweep starts from (and checkpoints are read against).
State scene_start_state(const Scene& sc);

}  // namespace drycell
