#pragma once
// Where a result came from: the program's git revision and how it was
// built. Its own small unit, so that a writer, the report or the benchmarks
// can say so without including the sweep driver.
#include <string>

namespace drycell {

// The last commit of the code drycell is built from (app, driver, io, model,
// cmake, CMakeLists.txt; 12 hex digits) at build time, "-dirty+" and a hash
// of the uncommitted edits to that code if any (cmake/git_revision.cmake): a
// commit elsewhere (docs, tests, validation) leaves it, the program's bytes,
// its checkpoints and cached results as they were. The checkout's HEAD is
// validation/head_revision.hpp's.
std::string git_revision();
// Compiler, build type and C++ flags of this build (results depend on them:
// tests/golden/README.md).
std::string build_flags();
// What a checkpoint must be resumed by: the revision (a dirty tree's edits
// included) and the build flags (a sanitizer or Debug build computes other
// bits).
std::string program_identity();

}  // namespace drycell
