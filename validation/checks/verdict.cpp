#include "verdict.hpp"

#include <cstring>
#include <stdexcept>

namespace drycell::validation {

namespace {
constexpr const char* kText[] = {"PASS", "FAIL", "INCONCLUSIVE", "NOT APPLICABLE"};
}

Verdict::Verdict(const char* text) {
  for (int k = 0; k < 4; ++k)
    if (std::strcmp(text, kText[k]) == 0) {
      kind_ = static_cast<Kind>(k);
      return;
    }
  throw std::invalid_argument(std::string("not a verdict: '") + text + "'");
}

const char* Verdict::text() const { return kText[kind_]; }

}  // namespace drycell::validation
