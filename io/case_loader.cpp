// Case and material files (TOML) -> a validated Scene. Every error names the
// file, the key and the reason; nothing downstream re-checks user input.
#include <cmath>
#include <algorithm>
#include <filesystem>

#include "case_runner.hpp"
#include "model/registry.hpp"
#include "toml_section.hpp"

namespace drycell {
namespace fs = std::filesystem;

namespace {

toml::table parse_file(const std::string& path, const std::string& what) {
  if (!fs::exists(path)) throw CaseError{path, what, "file not found"};
  try {
    return toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    const auto& src = e.source();
    throw CaseError{path, "line " + std::to_string(src.begin.line),
                    "not valid TOML: " + std::string(e.description())};
  }
}

void require(bool ok, Section& s, const std::string& key, const std::string& reason) {
  if (!ok) s.fail(key, reason);
}

}  // namespace

Material load_material(const std::string& path) {
  const toml::table root = parse_file(path, "material");
  Section top(&root, path, "");
  Section meta = top.sub("material", true);
  Material m;
  m.name = meta.text("name");
  meta.text("description", "");
  meta.finish();
  Section p = top.sub("parameters", true);
  auto pos = [&](const char* k) {
    const double v = p.parameter(k);
    if (!(v > 0)) p.fail(k, "must be positive (got " + std::to_string(v) + ")");
    return v;
  };
  m.D0 = pos("D0");
  m.Z0 = pos("Z0");
  m.T0 = pos("T0");
  m.Tp = pos("Tp");
  m.k_pectin = pos("k_pectin");
  m.G = pos("G");
  m.a = pos("a");
  m.b = pos("b");
  if (m.a / m.b >= 1.0) p.fail("a", "a/b must be below 1, or the contraction target length reaches zero");
  m.P_T = pos("P_T");
  m.Pi = p.parameter("Pi");
  if (!(m.Pi < 0)) p.fail("Pi", "the osmotic potential must be negative (got " + std::to_string(m.Pi) + ")");
  m.mu = pos("mu");
  m.rho0 = pos("rho0");
  m.L_p = pos("L_p");
  m.k_b = pos("k_b");
  m.gamma = pos("gamma");
  m.K = pos("K");
  m.k_wc = pos("k_wc");
  m.f0_rf = pos("f0_rf");
  m.f0_rw = pos("f0_rw");
  m.f0_a = pos("f0_a");
  m.f0_rc = pos("f0_rc");
  m.h0_factor = pos("h0_factor");
  m.rho_wall = pos("rho_wall");
  p.finish();
  Section cal = top.sub("calibration", true);
  m.lj_calibration = cal.positive("lj_calibration");
  m.reference_per_side = static_cast<int>(cal.integer("reference_per_side", 16, 1));
  m.resolution_scaling = cal.boolean("resolution_scaling", true);
  m.attraction_range = cal.positive("attraction_range", 1.5);
  if (m.attraction_range <= 1.0) cal.fail("attraction_range", "must exceed 1 (the band is r0 < r <= range r0)");
  m.wall_dry_fraction = cal.number("wall_dry_fraction", 0.0);
  if (m.wall_dry_fraction < 0 || m.wall_dry_fraction >= 1)
    cal.fail("wall_dry_fraction", "must be in [0, 1)");
  m.osmosis_cell_mean = cal.choice("osmosis_pressure", {"particle", "cell_mean"}, std::string("particle")) == "cell_mean";
  cal.finish();
  top.finish();
  return m;
}

Scene load_scene(const std::string& case_path) {
  const toml::table root = parse_file(case_path, "case");
  Section top(&root, case_path, "");
  Scene sc;
  sc.case_file = case_path;

  Section c = top.sub("case", true);
  sc.name = c.text("name");
  sc.description = c.text("description", "");
  const std::string mat_rel = c.text("material");
  c.finish();
  sc.material_file = (fs::path(case_path).parent_path() / mat_rel).lexically_normal().string();
  if (!fs::exists(sc.material_file))
    throw CaseError{case_path, "case.material", "material file '" + sc.material_file + "' not found"};
  sc.material = load_material(sc.material_file);

  Section g = top.sub("geometry", true);
  sc.scene_kind = g.choice("scene", {"single_cell", "tissue"});
  sc.layout.per_side = static_cast<int>(g.integer("wall_particles_per_side", std::nullopt, 2));
  sc.layout.fluid_gap = g.positive("fluid_wall_gap", 1.0);
  if (sc.scene_kind == "tissue") {
    const long rows = g.integer("rows");
    const auto pattern = g.integers("cells_per_row");
    require(!pattern.empty(), g, "cells_per_row", "must list at least one count");
    sc.layout.row_counts.clear();
    for (long r = 0; r < rows; ++r) {
      const long n = pattern[r % pattern.size()];
      require(n >= 1, g, "cells_per_row", "counts must be positive");
      sc.layout.row_counts.push_back(static_cast<int>(n));
    }
    for (long k : g.integers("removed_cells", std::vector<long>{})) sc.layout.removed.push_back(static_cast<int>(k));
    const std::string why = check_pores(sc.layout, 0.5 * sc.material.D0, sc.material.Tp);
    require(why.empty(), g, "removed_cells", why);
  }
  g.finish();

  Section d = top.sub("drying", true);
  sc.states = d.numbers("states");
  require(!sc.states.empty() && sc.states.front() == 1.0, d, "states",
          "must start with 1.0, the fresh state that is the reference of the dried ones");
  for (size_t k = 1; k < sc.states.size(); ++k)
    require(sc.states[k] > 0 && sc.states[k] < sc.states[k - 1], d, "states",
            "must decrease and stay above 0 (X/X0 in (0, 1])");
  // Each state writes OUT/state_<X with two decimals>: two states in one
  // folder would overwrite each other's results.
  for (size_t k = 1; k < sc.states.size(); ++k)
    require(state_folder_name(sc.states[k]) != state_folder_name(sc.states[k - 1]), d, "states",
            "X/X0 = " + std::to_string(sc.states[k]) + " would share the folder " + state_folder_name(sc.states[k]) +
                " with the state before it; states must differ in their first two decimals");
  const std::string reading = d.choice("reading", {"turgor_controlled", "prescribed_moisture"}, "turgor_controlled");
  sc.drying.reading = reading == "turgor_controlled" ? DryingReading::TurgorControlled
                                                     : DryingReading::PrescribedMoisture;
  sc.drying.turgor_exponent = d.number("turgor_exponent", 1.0);
  require(sc.drying.turgor_exponent >= 0, d, "turgor_exponent", "must not be negative");
  sc.drying.ramp_time = d.number("ramp_time", 0.0);
  require(sc.drying.ramp_time >= 0, d, "ramp_time", "must not be negative");
  sc.stop_on_failure = d.choice("on_failure", {"stop", "continue"}, "stop") == "stop";
  d.finish();

  Section r = top.sub("run", true);
  const toml::node* dtn = root["run"]["dt"].node();
  if (dtn && dtn->is_string()) {
    require(*dtn->value<std::string>() == "auto", r, "dt", "must be a positive number of seconds or \"auto\"");
    r.text("dt");
    sc.run.dt = 0;
  } else {
    sc.run.dt = r.positive("dt");
  }
  sc.run.dt_factor = r.positive("dt_factor", 0.5);
  require(sc.run.dt_factor <= 1.0, r, "dt_factor", "must not exceed 1 (a fraction of the stability limit)");
  // How the wall springs' limits combine (docs/stability.md, mechanism 6).
  sc.run.combine_wall_springs = r.choice("spring_limits", {"combined", "separate"}, std::string("combined")) == "combined";
  // Which velocity the continuity equation uses (decision D24, docs/stability.md mechanism 2).
  sc.run.half_step_density = r.choice("density_update", {"lagged", "half_step"}, std::string("lagged")) == "half_step";
  sc.run.max_steps = r.integer("max_steps");
  sc.run.max_time = r.positive("max_time");
  sc.run.check_interval = r.integer("check_interval", 100);
  sc.run.sample_interval = r.integer("sample_interval", 1000);
  sc.run.snapshot_interval = r.integer("snapshot_interval", 0, 0);
  sc.run.checkpoint_interval = r.integer("checkpoint_interval", 0, 0);
  if (r.present("relaxation_time")) sc.relaxation_time = r.positive("relaxation_time");
  Section e = r.sub("equilibrium", false);
  sc.run.eq.window = e.positive("window", sc.run.eq.window);
  sc.run.eq.windows = static_cast<int>(e.integer("windows", sc.run.eq.windows));
  sc.run.eq.pressure_tol = e.positive("pressure_tol", sc.run.eq.pressure_tol);
  sc.run.eq.mass_tol = e.positive("mass_tol", sc.run.eq.mass_tol);
  sc.run.eq.area_tol = e.positive("area_tol", sc.run.eq.area_tol);
  sc.run.eq.speed_tol = e.positive("speed_tol", sc.run.eq.speed_tol);
  e.finish();
  Section st = r.sub("stability", false);
  const auto rho = st.numbers("rho_band", std::vector<double>{sc.run.stab.rho_low, sc.run.stab.rho_high});
  require(rho.size() == 2 && rho[0] > 0 && rho[0] < 1 && rho[1] > 1, st, "rho_band", "must be [low < 1, high > 1]");
  sc.run.stab.rho_low = rho[0];
  sc.run.stab.rho_high = rho[1];
  const auto zb = st.numbers("height_band", std::vector<double>{sc.run.stab.Z_low, sc.run.stab.Z_high});
  require(zb.size() == 2 && zb[0] > 0 && zb[0] < 1 && zb[1] > 1, st, "height_band", "must be [low < 1, high > 1]");
  sc.run.stab.Z_low = zb[0];
  sc.run.stab.Z_high = zb[1];
  sc.run.stab.check_escape = st.boolean("check_escape", true);
  st.finish();
  r.finish();

  // One list for every state, plus what only the fresh state or only the
  // dried states compose (e.g. osmosis inflating the fresh cell, moisture
  // removal drying it under the prescribed-moisture reading).
  Section ef = top.sub("effects", true);
  const auto common = ef.texts("list");
  const auto fresh_only = ef.present("fresh_only") ? ef.texts("fresh_only") : std::vector<std::string>{};
  const auto dried_only = ef.present("dried_only") ? ef.texts("dried_only") : std::vector<std::string>{};
  sc.effects_fresh = common;
  sc.effects_fresh.insert(sc.effects_fresh.end(), fresh_only.begin(), fresh_only.end());
  sc.effects_dried = common;
  sc.effects_dried.insert(sc.effects_dried.end(), dried_only.begin(), dried_only.end());
  // Blame the list that holds the offending effect.
  auto where = [&](const std::string& eff, const std::vector<std::string>& extra, const char* extra_key) {
    return std::find(extra.begin(), extra.end(), eff) != extra.end() ? std::string(extra_key) : std::string("list");
  };
  std::string offender;
  std::string why = check_effect_list(sc.effects_fresh, &offender);
  require(why.empty(), ef, where(offender, fresh_only, "fresh_only"), why + " (fresh state)");
  if (sc.states.size() > 1) {
    why = check_effect_list(sc.effects_dried, &offender);
    require(why.empty(), ef, where(offender, dried_only, "dried_only"), why + " (dried states)");
  }
  for (const auto* list : {&sc.effects_fresh, &sc.effects_dried})
    if (std::find(list->begin(), list->end(), "relaxation_damping") != list->end())
      require(sc.relaxation_time > 0, r, "relaxation_time", "missing: effect 'relaxation_damping' needs it");
  if (sc.states.size() > 1) {
    auto listed = [&](const char* n) {
      return std::find(sc.effects_dried.begin(), sc.effects_dried.end(), n) != sc.effects_dried.end();
    };
    if (sc.drying.reading == DryingReading::TurgorControlled)
      require(listed("osmotic_mass_transfer"), ef, "list",
              "reading 'turgor_controlled' needs 'osmotic_mass_transfer' in the dried states");
    else
      require(listed("moisture_removal") && !listed("osmotic_mass_transfer"), ef, "dried_only",
              "reading 'prescribed_moisture' needs 'moisture_removal' and no 'osmotic_mass_transfer' in the dried states");
  }
  ef.finish();
  top.finish();
  return sc;
}

}  // namespace drycell
