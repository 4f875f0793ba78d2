#pragma once
// Maps the effect names used in case files to effects, with what each needs
// and what it is: tests, benchmarks, `drycell effects` and the effects table
// of docs/case-files.md take their groupings from these rows.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "effect.hpp"

namespace drycell {

// What part of the model an effect belongs to.
enum class EffectGroup { Fluid, Wall, Geometry, Drying, Tissue, Numerics };
// How an effect exerts force: not at all (fields, mass, density rates), on
// each particle alone, between neighbour pairs, or along bonds (wall ring
// elements and joints, pectin springs). Pair and bonded forces obey Newton's
// third law.
enum class ForceKind { None, Particle, Pair, Bonded };

struct EffectInfo {
  std::string name;
  std::vector<std::string> requires_;   // effects that must be listed too
  std::string summary;                  // one line: what, and the paper's equation
  std::function<std::unique_ptr<Effect>()> make;
  EffectGroup group = EffectGroup::Fluid;
  ForceKind force = ForceKind::None;
  bool has_energy = false;              // energy() gives a potential (force = -dE/dx is tested)
  std::vector<std::string> keys;        // material- and case-file keys it reads
};

// In evaluation order: within a stage, effects run in this order whatever
// order a case lists them in.
const std::vector<EffectInfo>& effect_registry();
const char* group_name(EffectGroup g);
const char* force_name(ForceKind f);
// The effects of one group, or with one kind of force, in registry order.
std::vector<std::string> effects_in(EffectGroup g);
std::vector<std::string> effects_with(ForceKind f);
std::vector<std::string> effects_with_energy();
// The effects table of docs/case-files.md (markdown), from these rows.
std::string effects_markdown();
const EffectInfo* find_effect(const std::string& name);

// Checks a list of effect names: unknown names, duplicates and missing
// dependencies give a message naming the effect; empty string when valid.
std::string check_effect_list(const std::vector<std::string>& names, std::string* offender = nullptr);

std::vector<std::unique_ptr<Effect>> make_effects(const std::vector<std::string>& names);

}  // namespace drycell
