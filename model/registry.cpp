#include "registry.hpp"

#include <algorithm>
#include <set>

#include "effects/effects.hpp"

namespace drycell {

const std::vector<EffectInfo>& effect_registry() {
  using namespace effects;
  using G = EffectGroup;
  using F = ForceKind;
  constexpr bool E = true;  // has an energy
  // Row order is evaluation order within a stage; it is the order the library
  // cases list them in (the force sums, and so the last bits, follow it).
  static const std::vector<EffectInfo> reg = {
      {"continuity", {}, "SPH continuity for rho* = Z rho (A.15)", make_continuity, G::Fluid, F::None, !E, {}},
      {"density_diffusion", {"continuity"},
       "diffusion of rho* against density noise (delta-SPH), not in the paper (D29)", make_density_diffusion,
       G::Numerics, F::None, !E, {"K", "rho0"}},
      {"equation_of_state", {"continuity"}, "Tait EOS with turgor offset (A.13)", make_equation_of_state, G::Fluid,
       F::None, !E, {"K", "rho0", "P_T"}},
      {"pressure_force", {"equation_of_state"}, "SPH pressure force (A.10)", make_pressure_force, G::Fluid, F::Pair,
       !E, {}},
      {"artificial_stress", {"equation_of_state"},
       "short-range repulsion of fluid pairs in tension (Monaghan 2000), not in the paper (D26)",
       make_artificial_stress, G::Numerics, F::Pair, !E, {}},
      {"fluid_cohesion", {},
       "pairs of dried-cell fluid carry a tension, so SPH stays in compression (Tartakovsky & Meakin 2005), not "
       "in the paper (D30)",
       make_fluid_cohesion, G::Numerics, F::Pair, !E, {"cohesion_pressure"}},
      {"viscous_force", {"continuity"}, "SPH viscous force (A.11)", make_viscous_force, G::Fluid, F::Pair, !E,
       {"mu", "rho0"}},
      {"wall_stiffness", {}, "neo-Hookean wall elements (A.2, A.3)", make_wall_stiffness, G::Wall, F::Bonded, E,
       {"G", "Z0", "T0"}},
      {"wall_damping", {}, "dashpot between ring neighbours (A.4)", make_wall_damping, G::Wall, F::Bonded, !E,
       {"gamma"}},
      {"wall_bending", {}, "bending stiffness at wall joints (A.7)", make_wall_bending, G::Wall, F::Bonded, E,
       {"k_b"}},
      {"wall_fluid_repulsion", {}, "LJ wall-fluid repulsion (A.5, A.6, A.19)", make_wall_fluid_repulsion, G::Wall,
       F::Pair, E, {"f0_rf", "lj_calibration"}},
      {"wall_fluid_attraction", {}, "LJ wall-fluid attraction (A.20)", make_wall_fluid_attraction, G::Wall, F::Pair,
       E, {"f0_a", "lj_calibration", "attraction_range"}},
      {"wall_wall_repulsion", {}, "LJ repulsion of non-bonded wall particles (D18)", make_wall_wall_repulsion,
       G::Wall, F::Pair, E, {"f0_rw", "lj_calibration"}},
      {"cell_height", {}, "cell height from wall incompressibility (A.16, A.17)", make_cell_height, G::Geometry,
       F::None, !E, {"Z0"}},
      {"cell_height_reaction", {"cell_height", "equation_of_state"},
       "the fluid's pressure on a cell's top and bottom faces acts back on its wall, so the height coupling is an "
       "energy's gradient; not in the paper (D36)",
       make_cell_height_reaction, G::Geometry, F::Bonded, E, {"Z0", "K", "rho0"}},
      {"smoothing_length", {}, "h follows the mean cell diameter (A.12; D17)", make_smoothing_length, G::Geometry,
       F::None, !E, {"h0_factor"}},
      {"smoothing_length_fluid_spacing", {},
       "h follows the fluid's own particle spacing, the ~20 neighbours A.12 aims at (D17); excludes "
       "`smoothing_length`",
       make_smoothing_length_fluid_spacing, G::Geometry, F::None, !E, {"h0_factor"}},
      {"wall_contraction", {}, "wall contraction during drying (A.8; D19)", make_wall_contraction, G::Drying,
       F::Bonded, E, {"k_wc", "a", "b"}},
      {"wall_drying", {}, "wall mass falls with drying (section 9.1)", make_wall_drying, G::Drying, F::None, !E,
       {"wall_dry_fraction"}},
      {"osmotic_mass_transfer", {"equation_of_state"}, "mass transfer through the wall (A.18)",
       make_osmotic_mass_transfer, G::Drying, F::None, !E, {"L_p", "Pi", "K", "osmosis_pressure"}},
      {"moisture_removal", {"continuity"}, "prescribed-moisture drying: fluid mass follows X/X0 (D10)",
       make_moisture_removal, G::Drying, F::None, !E, {"ramp_time", "ramp_density_floor", "rho0"}},
      {"pectin", {}, "pectin springs between neighbouring cells (A.21)", make_pectin, G::Tissue, F::Bonded, E,
       {"k_pectin"}},
      {"cell_cell_repulsion", {}, "LJ repulsion between walls of different cells (A.22)", make_cell_cell_repulsion,
       G::Tissue, F::Pair, E, {"f0_rc", "lj_calibration", "Tp"}},
      {"cell_cell_repulsion_segment", {},
       "the same repulsion against the nearest point of each neighbour's wall line, so walls spaced wider than T_p "
       "cannot interlock; not in the paper (D35); excludes `cell_cell_repulsion`",
       make_cell_cell_repulsion_segment, G::Tissue, F::Pair, E, {"f0_rc", "lj_calibration", "Tp"}},
      {"relaxation_damping", {}, "drag -m v / tau towards rest, not in the paper (D13)", make_relaxation_damping,
       G::Numerics, F::Particle, !E, {"relaxation_time"}},
  };
  return reg;
}

const char* group_name(EffectGroup g) {
  switch (g) {
    case EffectGroup::Fluid: return "fluid (SPH)";
    case EffectGroup::Wall: return "wall (DEM)";
    case EffectGroup::Geometry: return "geometry";
    case EffectGroup::Drying: return "drying";
    case EffectGroup::Tissue: return "tissue";
    case EffectGroup::Numerics: return "numerics";
  }
  return "?";
}

const char* force_name(ForceKind f) {
  switch (f) {
    case ForceKind::None: return "none";
    case ForceKind::Particle: return "per particle";
    case ForceKind::Pair: return "pair";
    case ForceKind::Bonded: return "bonded";
  }
  return "?";
}

namespace {
template <class Pred>
std::vector<std::string> names_where(Pred keep) {
  std::vector<std::string> out;
  for (const auto& e : effect_registry())
    if (keep(e)) out.push_back(e.name);
  return out;
}
}  // namespace

std::vector<std::string> effects_in(EffectGroup g) {
  return names_where([&](const EffectInfo& e) { return e.group == g; });
}
std::vector<std::string> effects_with(ForceKind f) {
  return names_where([&](const EffectInfo& e) { return e.force == f; });
}
std::vector<std::string> effects_with_energy() {
  return names_where([](const EffectInfo& e) { return e.has_energy; });
}

std::string effects_markdown() {
  auto list = [](const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ", ") + ("`" + x + "`");
    return s.empty() ? std::string("-") : s;
  };
  std::string t = "| effect | group | force | energy | what (paper equation) | needs | reads |\n"
                  "|---|---|---|---|---|---|---|\n";
  for (const auto& e : effect_registry())
    t += "| `" + e.name + "` | " + group_name(e.group) + " | " + force_name(e.force) + " | " +
         (e.has_energy ? "yes" : "no") + " | " + e.summary + " | " + list(e.requires_) + " | " + list(e.keys) +
         " |\n";
  return t;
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
  if (seen.count("cell_cell_repulsion") && seen.count("cell_cell_repulsion_segment"))
    return bad("cell_cell_repulsion_segment",
               "effects 'cell_cell_repulsion' and 'cell_cell_repulsion_segment' are two laws for the cell-cell contact; list one");
  return "";
}

std::vector<std::unique_ptr<Effect>> make_effects(const std::vector<std::string>& names) {
  // Registry order, then by stage: the order of every force sum is the
  // registry's, not the case file's (a reordered list gives the same bits).
  std::vector<std::unique_ptr<Effect>> out;
  for (const auto& e : effect_registry())
    if (std::find(names.begin(), names.end(), e.name) != names.end()) out.push_back(e.make());
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
    return static_cast<int>(a->stage()) < static_cast<int>(b->stage());
  });
  return out;
}

}  // namespace drycell
