#pragma once
// Where a result came from: the program's git revision and how it was
// built. Its own small unit, so that a writer, the report or the benchmarks
// can say so without including the sweep driver.
#include <string>

namespace drycell {

// `git describe --always --dirty --abbrev=12` at build time; a dirty tree's
// is followed by "+" and a hash of its edits (cmake/git_revision.cmake).
std::string git_revision();
// Compiler, build type and C++ flags of this build (results depend on them:
// tests/golden/README.md).
std::string build_flags();
// What a checkpoint must be resumed by: the revision (a dirty tree's edits
// included) and the build flags (a sanitizer or Debug build computes other
// bits).
std::string program_identity();

}  // namespace drycell
