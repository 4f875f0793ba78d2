#include "provenance.hpp"

// The revision comes from a header written at every build
// (cmake/git_revision.cmake); the flags from io/CMakeLists.txt, on this file
// only. A new revision recompiles this one file.
#include "drycell_git_revision.hpp"
#ifndef DRYCELL_BUILD_FLAGS
#define DRYCELL_BUILD_FLAGS "unknown"
#endif

namespace drycell {

std::string git_revision() { return DRYCELL_GIT_REV; }
std::string build_flags() { return DRYCELL_BUILD_FLAGS; }
std::string program_identity() { return git_revision() + " built " + build_flags(); }

}  // namespace drycell
