#pragma once
// Results are written to a temporary file in the same folder and renamed into
// place (file and folder entry synced), so a crash never leaves half a result
// and never clobbers a good one.
// Whole files are read back the same way everywhere (read_file).
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace drycell {

void atomic_write(const std::string& path, const std::string& content);
// The whole file as bytes; throws std::runtime_error naming the path if it
// cannot be read or is not a regular file (a directory, a device).
std::string read_file(const std::string& path);
// Content fingerprint of the files, in order (FNV-1a 64 over their bytes, 16
// hex digits): any edit changes it. Not a security hash.
std::string files_digest(const std::vector<std::string>& paths);
// FNV-1a 64 of bytes, continuing from `h` (checkpoint checksums, digests).
std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h = 1469598103934665603ULL);

}  // namespace drycell
