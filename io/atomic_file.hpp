#pragma once
// Results are written to a temporary file in the same folder and renamed into
// place, so a crash never leaves half a result and never clobbers a good one.
// Whole files are read back the same way everywhere (read_file).
#include <string>
#include <vector>

namespace drycell {

void atomic_write(const std::string& path, const std::string& content);
// The whole file as bytes; throws std::runtime_error naming the path if it cannot be read.
std::string read_file(const std::string& path);
// Content fingerprint of the files, in order (FNV-1a 64 over their bytes, 16
// hex digits): any edit changes it. Not a security hash.
std::string files_digest(const std::vector<std::string>& paths);

}  // namespace drycell
