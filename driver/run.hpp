#pragma once
// The driver of `drycell run`: the drying sweep (model/sweep.hpp) joined to
// the run-folder writers (io/run_writer.hpp) and the checkpoint policy. It
// owns the run folder for the run (io/run_folder.hpp: lock, clearing an
// earlier run), writes OUT/checkpoint.bin every [run] checkpoint_interval
// steps and removes it when the sweep is over (or leaves one at the next
// state's start, RunOptions::more_states), and resumes from it. Only
// app/ and the tests include the driver.
#include <functional>
#include <stdexcept>
#include <string>

#include "io/scene.hpp"
#include "model/sweep.hpp"

namespace drycell {

struct RunOptions {
  std::string out_dir;
  bool resume = false;  // continue from OUT/checkpoint.bin (io/checkpoint.hpp)
  // The case lists states below the last one this run has (--lowest-state):
  // at the end leave a checkpoint at the next state's start, so `--resume`
  // with a lower --lowest-state goes on as one sweep would (needs [run]
  // checkpoint_interval > 0, which keeps the fresh reference).
  bool more_states = false;
  // Tests: stop the sweep (throw SweepInterrupted) right after writing this
  // many checkpoints, as a kill at any moment before the next one would.
  int stop_after_checkpoints = 0;
  // Called often with (state X/X0, step, simulated time, distance to equilibrium).
  std::function<void(double, long, double, double)> progress;
};

struct SweepInterrupted : std::runtime_error {
  SweepInterrupted() : std::runtime_error("sweep interrupted after a checkpoint") {}
};

SweepResult run_scene(const Scene& sc, const RunOptions& opt);

}  // namespace drycell
