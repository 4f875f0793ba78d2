#pragma once
// Results are written to a temporary file in the same folder and renamed into
// place, so a crash never leaves half a result and never clobbers a good one.
#include <string>

namespace drycell {

void atomic_write(const std::string& path, const std::string& content);

}  // namespace drycell
