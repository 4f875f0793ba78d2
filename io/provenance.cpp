#include "provenance.hpp"

// Set by io/CMakeLists.txt on this file only: a new revision recompiles one file.
#ifndef DRYCELL_GIT_REV
#define DRYCELL_GIT_REV "unknown"
#endif
#ifndef DRYCELL_BUILD_FLAGS
#define DRYCELL_BUILD_FLAGS "unknown"
#endif

namespace drycell {

std::string git_revision() { return DRYCELL_GIT_REV; }
std::string build_flags() { return DRYCELL_BUILD_FLAGS; }

}  // namespace drycell
