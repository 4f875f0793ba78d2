#include "atomic_file.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

namespace drycell {

void atomic_write(const std::string& path, const std::string& content) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    // POSIX I/O: a short write, a failed fsync or close (NFS reports write
    // errors there, the Slurm engine's shared path) leaves the old file in
    // place, never a truncated new one.
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) throw std::runtime_error(path + ": cannot open for writing: " + std::strerror(errno));
    const char* p = content.data();
    size_t left = content.size();
    bool ok = true;
    while (ok && left > 0) {
      const ssize_t n = ::write(fd, p, left);
      if (n < 0 && errno == EINTR) continue;
      ok = n > 0;
      if (ok) p += n, left -= static_cast<size_t>(n);
    }
    const int err_write = ok ? 0 : errno;
    ok = ok && ::fsync(fd) == 0;
    const int err_sync = ok ? 0 : errno;
    const bool closed = ::close(fd) == 0;
    if (!ok || !closed) {
      const int e = err_write ? err_write : err_sync ? err_sync : errno;
      std::filesystem::remove(tmp);
      throw std::runtime_error(path + ": write failed: " + std::strerror(e));
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp);
    throw std::runtime_error(path + ": rename failed: " + ec.message());
  }
  // The rename lives in the folder's entries: sync them too, or a crash soon
  // after can bring back the old file (or none) beside a synced new one. A
  // file system that cannot sync a directory (EINVAL) has nothing to lose.
  std::string dir = std::filesystem::path(path).parent_path().string();
  if (dir.empty()) dir = ".";
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd < 0) throw std::runtime_error(path + ": written, but its folder cannot be opened to sync: " + std::strerror(errno));
  const bool synced = ::fsync(dfd) == 0 || errno == EINVAL;
  const int err = errno;
  ::close(dfd);
  if (!synced) throw std::runtime_error(path + ": written, but its folder's entry did not sync: " + std::strerror(err));
}

std::string read_file(const std::string& path) {
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (std::filesystem::is_directory(st)) throw std::runtime_error(path + ": is a directory, not a file");
  if (std::filesystem::exists(st) && !std::filesystem::is_regular_file(st))
    throw std::runtime_error(path + ": is not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h) {
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ULL;
  return h;
}

std::string files_digest(const std::vector<std::string>& paths) {
  std::uint64_t h = 1469598103934665603ULL;
  for (const auto& path : paths) h = fnv1a64(read_file(path), h);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace drycell
