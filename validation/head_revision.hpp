#pragma once
// The checkout the validation programs were built from (`git describe
// --always --dirty` of HEAD): what a report names, since its checks and
// figures are code too. The drycell program's own revision, the last commit
// of its code, is io/provenance.hpp's git_revision().
#include <string>

namespace drycell::validation {

std::string head_revision();

}  // namespace drycell::validation
