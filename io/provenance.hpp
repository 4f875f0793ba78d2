#pragma once
// Where a result came from: the program's git revision and how it was
// built. Its own small unit, so that a writer, the report or the benchmarks
// can say so without including the sweep driver.
#include <string>

namespace drycell {

// `git describe --always --dirty --abbrev=12` when CMake configured the build.
std::string git_revision();
// Compiler, build type and C++ flags of this build (results depend on them:
// tests/golden/README.md).
std::string build_flags();

}  // namespace drycell
