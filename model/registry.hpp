#pragma once
// Maps the effect names used in case files to effects, with what each needs.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "effect.hpp"

namespace drycell {

struct EffectInfo {
  std::string name;
  std::vector<std::string> requires_;   // effects that must be listed too
  std::string summary;                  // one line, for `drycell effects`
  std::function<std::unique_ptr<Effect>()> make;
};

const std::vector<EffectInfo>& effect_registry();
const EffectInfo* find_effect(const std::string& name);

// Checks a list of effect names: unknown names, duplicates and missing
// dependencies give a message naming the effect; empty string when valid.
std::string check_effect_list(const std::vector<std::string>& names, std::string* offender = nullptr);

std::vector<std::unique_ptr<Effect>> make_effects(const std::vector<std::string>& names);

}  // namespace drycell
