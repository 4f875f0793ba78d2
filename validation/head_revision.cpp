#include "head_revision.hpp"

// Written at every build by cmake/git_revision.cmake; only this file reads it,
// so a commit recompiles it alone (and the drycell program not at all).
#include "drycell_head_revision.hpp"

namespace drycell::validation {

std::string head_revision() { return DRYCELL_HEAD_REV; }

}  // namespace drycell::validation
