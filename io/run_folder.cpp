#include "run_folder.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <sys/file.h>
#include <unistd.h>
#include <vector>

namespace drycell {
namespace fs = std::filesystem;

std::string state_folder_name(double x) {
  std::ostringstream o;
  o << "state_" << std::fixed << std::setprecision(2) << x;
  return o.str();
}

RunFolderLock::RunFolderLock(const std::string& dir) {
  const std::string path = dir + "/.lock";
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error(path + ": cannot open the run-folder lock: " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    char pid[32] = {};
    const ssize_t n = ::pread(fd_, pid, sizeof pid - 1, 0);
    ::close(fd_);
    fd_ = -1;
    if (err == EWOULDBLOCK) {
      std::string who = n > 0 ? std::string(pid, static_cast<size_t>(n)) : std::string("?");
      while (!who.empty() && (who.back() == '\n' || who.back() == ' ')) who.pop_back();
      throw std::runtime_error(dir + ": another drycell run (pid " + who +
                               ") is writing to this folder; wait for it to end or choose another --out");
    }
    throw std::runtime_error(path + ": cannot lock: " + std::strerror(err));
  }
  // Who holds it, for the message a second run prints.
  const std::string me = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, me.data(), me.size(), 0) < 0) {
    // The pid is only for the message; the lock itself is held.
  }
}

RunFolderLock::~RunFolderLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the descriptor releases the flock
}

namespace {
bool digits(const std::string& s, size_t from, size_t to) {
  if (from >= to) return false;
  for (size_t k = from; k < to; ++k)
    if (s[k] < '0' || s[k] > '9') return false;
  return true;
}
// state_<digits>.<two digits>: the folders state_folder_name() makes.
bool is_state_dir(const std::string& n) {
  const size_t dot = n.find('.');
  return n.rfind("state_", 0) == 0 && dot != std::string::npos && digits(n, 6, dot) && n.size() == dot + 3 &&
         digits(n, dot + 1, n.size());
}
// <name>.tmp.<pid>: atomic_write's temporary files, left by a killed run.
bool is_temp_file(const std::string& n) {
  const size_t at = n.rfind(".tmp.");
  return at != std::string::npos && digits(n, at + 5, n.size());
}
}  // namespace

void clear_run_results(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return;
  std::vector<fs::path> doomed;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    const bool ours = name == "sweep.csv" || name == "summary.json" || name == "checkpoint.bin" ||
                      name == "probe.csv" || name == "input.key" || is_temp_file(name) ||
                      (e.is_directory() && is_state_dir(name));
    if (ours) doomed.push_back(e.path());
  }
  for (const auto& p : doomed) {
    fs::remove_all(p, ec);
    if (ec) throw std::runtime_error(p.string() + ": cannot remove the earlier run's result: " + ec.message());
  }
}

}  // namespace drycell
