#pragma once
// Checkpoints of a drying sweep: OUT/checkpoint.bin, rewritten atomically
// every [run] checkpoint_interval steps. It holds the state being run (every
// particle and cell field, the run's progress and time series so far), the
// fresh equilibrium the sweep normalises against, and the states already
// finished. `drycell run CASE --resume` continues from it; the result is the
// same, bit for bit, as the uninterrupted run (test Checkpoint.*).
#include <string>
#include <vector>

#include "model/run_state.hpp"
#include "scene.hpp"

namespace drycell {

// A finished state, as much as the sweep summary needs.
struct StateBrief {
  double x_nominal = 1, x_measured = 1, A = 1, P = 1;
  long steps = 0;
  double sim_time = 0, wall_time = 0;
  bool equilibrium = false, unstable = false;
  std::string stop_reason, folder, diagnostic;
};

struct SweepCheckpoint {
  std::string case_name, case_digest, revision;
  int state_index = 0;     // the state being run (index into Scene::states)
  double x_prev = 1;       // the state it dries from
  std::string sweep_csv;   // sweep.csv rows of the finished states
  std::vector<StateBrief> done;
  bool have_fresh = false;
  State fresh;             // fresh equilibrium (reference for normalising)
  State state;             // the state being run, at the checkpoint
  RunProgress progress;
  std::string series_csv;  // its time series so far
  long neighbour_builds = 0;  // neighbour-list builds of the state so far (its summary's count)
};

// Digest of the case and material file contents: a checkpoint only resumes
// the case it was written for.
std::string scene_digest(const Scene& sc);
// The file is the magic, the FNV-1a 64 checksum of the payload, the payload;
// a checkpoint whose payload does not match its checksum is refused.
void write_checkpoint(const std::string& path, const SweepCheckpoint& ck);
// `base` is the scene's set-up state: it supplies what never changes (the
// material, constants, bonds, pores); its sizes must match the checkpoint.
// `any_revision`: accept a checkpoint of another program revision (the probe,
// which says so; a resumed sweep never does).
SweepCheckpoint read_checkpoint(const std::string& path, const Scene& sc, const State& base,
                                bool any_revision = false);

}  // namespace drycell
