#pragma once
// A run folder belongs to one run at a time. RunFolderLock holds an flock on
// OUT/.lock for as long as it lives: a second run into the same folder is
// refused, and since the kernel drops the lock when the process dies (even
// by kill -9) it is never left stale. The file stays; only the lock matters.
#include <string>

namespace drycell {

// The folder of dryness state x in a run folder: state_<x with two decimals>.
// The one definition: the writers, the loader (two states may not share a
// folder) and the validation reader all use it.
std::string state_folder_name(double x);

class RunFolderLock {
 public:
  // Throws std::runtime_error naming the folder if another process holds it.
  explicit RunFolderLock(const std::string& dir);
  ~RunFolderLock();
  RunFolderLock(const RunFolderLock&) = delete;
  RunFolderLock& operator=(const RunFolderLock&) = delete;

 private:
  int fd_ = -1;
};

// A fresh run (not --resume) into a used folder removes what an earlier run
// wrote there (state_<X.XX> folders, sweep.csv, summary.json, checkpoint.bin,
// probe.csv, the validation runner's input.key, left-over temporary files),
// so nothing of it can be read as part of the new run. Other files are kept.
void clear_run_results(const std::string& dir);

}  // namespace drycell
