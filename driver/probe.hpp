#pragma once
// `drycell probe`: where a state that will not settle gets its energy. From a
// sweep's checkpoint it runs the state on, exactly as the sweep would, and
// every few steps splits the force on every cell by effect: the power each
// effect puts into the cell's fluid and its wall (sum of f_e . v), beside the
// cell's kinetic energy, pressure residual and cell-cell contacts. A burst of
// kinetic energy in one cell then shows which effect drove it. Part of the
// driver: the checkpoint (io/checkpoint.hpp) read back into a state run on.
#include <string>

#include "io/scene.hpp"

namespace drycell {

struct ProbeOptions {
  std::string run_dir;  // the sweep's OUT folder, holding checkpoint.bin
  long steps = 100000;  // steps to run on from the checkpoint
  long every = 100;     // steps between probe rows; a multiple of [run] check_interval
  std::string csv;      // output, written whole at the end (temporary file, then rename)
};

struct ProbeResult {
  double x_over_x0 = 1;
  long first_step = 0, last_step = 0, rows = 0;
  std::string stop_reason;
  bool unstable = false;            // the guard stopped the probe: its last rows lead into the failure
  std::string checkpoint_revision;  // differs from program_identity(): the probe may not follow the sweep exactly
};

// Throws std::runtime_error (file and reason) for a missing or foreign
// checkpoint or an interval that is not a multiple of check_interval.
ProbeResult probe_checkpoint(const Scene& sc, const ProbeOptions& opt);

}  // namespace drycell
