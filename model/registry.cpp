#include "registry.hpp"

#include <algorithm>
#include <set>

#include "effects/effects.hpp"

namespace drycell {

const std::vector<EffectInfo>& effect_registry() {
  using namespace effects;
  static const std::vector<EffectInfo> reg = {
      {"continuity", {}, "SPH continuity for rho* = Z rho (eq. A.15)", make_continuity},
      {"density_diffusion", {"continuity"}, "diffusion of rho* against density noise (delta-SPH; not in the paper)",
       make_density_diffusion},
      {"equation_of_state", {"continuity"}, "Tait EOS with turgor offset (eq. A.13)", make_equation_of_state},
      {"pressure_force", {"equation_of_state"}, "SPH pressure force (eq. A.10)", make_pressure_force},
      {"artificial_stress", {"equation_of_state"},
       "short-range repulsion of fluid pairs in tension (Monaghan 2000; not in the paper)", make_artificial_stress},
      {"viscous_force", {"continuity"}, "SPH viscous force (eq. A.11)", make_viscous_force},
      {"osmotic_mass_transfer", {"equation_of_state"}, "mass transfer through the wall (eq. A.18)",
       make_osmotic_mass_transfer},
      {"moisture_removal", {"continuity"}, "prescribed-moisture drying: fluid mass follows X/X0",
       make_moisture_removal},
      {"wall_stiffness", {}, "neo-Hookean wall elements (eqs. A.2, A.3)", make_wall_stiffness},
      {"wall_damping", {}, "dashpot between ring neighbours (eq. A.4)", make_wall_damping},
      {"wall_bending", {}, "bending stiffness at wall joints (eq. A.7)", make_wall_bending},
      {"wall_contraction", {}, "wall contraction during drying (eq. A.8)", make_wall_contraction},
      {"wall_drying", {}, "wall mass falls with drying (section 9.1)", make_wall_drying},
      {"wall_fluid_repulsion", {}, "LJ wall-fluid repulsion (eqs. A.5, A.6, A.19)", make_wall_fluid_repulsion},
      {"wall_fluid_attraction", {}, "LJ wall-fluid attraction (eq. A.20)", make_wall_fluid_attraction},
      {"wall_wall_repulsion", {}, "LJ repulsion of non-bonded wall particles", make_wall_wall_repulsion},
      {"cell_height", {}, "cell height from wall incompressibility (eqs. A.16, A.17)", make_cell_height},
      {"smoothing_length", {}, "h follows the mean cell diameter (eq. A.12)", make_smoothing_length},
      {"smoothing_length_fluid_spacing", {}, "h follows the fluid particle spacing (A.12's ~20 neighbours, D17)",
       make_smoothing_length_fluid_spacing},
      {"pectin", {}, "pectin springs between neighbouring cells (eq. A.21)", make_pectin},
      {"cell_cell_repulsion", {}, "LJ repulsion between walls of different cells (eq. A.22)",
       make_cell_cell_repulsion},
      {"relaxation_damping", {}, "drag -m v/tau that speeds the approach to rest (not in the paper)",
       make_relaxation_damping},
  };
  return reg;
}

const EffectInfo* find_effect(const std::string& name) {
  for (const auto& e : effect_registry())
    if (e.name == name) return &e;
  return nullptr;
}

std::string check_effect_list(const std::vector<std::string>& names, std::string* offender) {
  std::set<std::string> seen;
  auto bad = [&](const std::string& n, std::string msg) {
    if (offender) *offender = n;
    return msg;
  };
  for (const auto& n : names) {
    if (!find_effect(n)) return bad(n, "unknown effect '" + n + "'");
    if (!seen.insert(n).second) return bad(n, "effect '" + n + "' listed twice");
  }
  for (const auto& n : names)
    for (const auto& dep : find_effect(n)->requires_)
      if (!seen.count(dep)) return bad(n, "effect '" + n + "' needs '" + dep + "', which is not listed");
  if (seen.count("osmotic_mass_transfer") && seen.count("moisture_removal"))
    return bad("moisture_removal", "effects 'osmotic_mass_transfer' and 'moisture_removal' are two drying readings; list one");
  if (seen.count("smoothing_length") && seen.count("smoothing_length_fluid_spacing"))
    return bad("smoothing_length_fluid_spacing",
               "effects 'smoothing_length' and 'smoothing_length_fluid_spacing' are two laws for h; list one");
  return "";
}

std::vector<std::unique_ptr<Effect>> make_effects(const std::vector<std::string>& names) {
  std::vector<std::unique_ptr<Effect>> out;
  for (const auto& n : names) out.push_back(find_effect(n)->make());
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
    return static_cast<int>(a->stage()) < static_cast<int>(b->stage());
  });
  return out;
}

}  // namespace drycell
