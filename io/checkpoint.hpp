#pragma once
// Checkpoints of a drying sweep: OUT/checkpoint.bin, rewritten atomically
// every [run] checkpoint_interval steps. It holds the state being run (every
// particle and cell field, the run's progress and time series so far), the
// fresh equilibrium the sweep normalises against, and the states already
// finished. `drycell run CASE --resume` continues from it; the result is the
// same, bit for bit, as the uninterrupted run (test Checkpoint.*).
#include <string>
#include <vector>

#include "model/sweep.hpp"
#include "scene.hpp"

namespace drycell {

// What a checkpoint is for: read first, so a foreign one is refused early.
struct CheckpointHead {
  std::string case_name, case_digest, revision;
};

struct SweepCheckpoint : CheckpointHead {
  SweepPosition sweep;     // where the sweep stands (model/sweep.hpp)
  std::string sweep_csv;   // sweep.csv of the finished states (io/run_writer.hpp)
  std::string series_csv;  // the running state's time series so far
};

// Digest of the case and material file contents: a checkpoint only resumes
// the case it was written for.
std::string scene_digest(const Scene& sc);
// The file is the magic, the FNV-1a 64 checksum of the payload, the payload;
// a checkpoint whose payload does not match its checksum is refused.
// Written from the sweep's own position and texts (nothing is copied: a dried
// paper tissue's checkpoint once held four copies of its states at once).
void write_checkpoint(const std::string& path, const CheckpointHead& head, const SweepPosition& at,
                      const std::string& sweep_csv, const std::string& series_csv);
// `base` is the scene's set-up state: it supplies what never changes (the
// material, constants, bonds, pores); its sizes must match the checkpoint.
// `any_revision`: accept a checkpoint of another program revision (the probe,
// which says so; a resumed sweep never does).
SweepCheckpoint read_checkpoint(const std::string& path, const Scene& sc, const State& base,
                                bool any_revision = false);

}  // namespace drycell
