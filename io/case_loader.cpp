// Case and material files (TOML) -> a validated Scene. Every error names the
// file, the key and the reason; nothing downstream re-checks user input.
#include <cmath>
#include <algorithm>
#include <cstdint>
#include <filesystem>

#include "model/registry.hpp"
#include "run_folder.hpp"
#include "toml_section.hpp"

namespace drycell {
namespace fs = std::filesystem;

namespace {

void require(bool ok, Section& s, const std::string& key, const std::string& reason) {
  if (!ok) s.fail(key, reason);
}

// Integer ranges (docs/case-files.md). Wide enough for any case a machine can
// run; the size estimate refuses what would not fit long before these.
constexpr long kMaxPerSide = 100000;
constexpr long kMaxRows = 1000000;
constexpr long kMaxPerRow = 100000;
constexpr long kMaxSteps = 1000000000000L;  // 1e12: 2^63 away from overflow when summed over states
constexpr long kMaxWindows = 1000;

// Cells of the tissue before the pores are removed: the row pattern repeated
// over `rows`, counted without building the rows.
double tissue_cells(long rows, const std::vector<long>& pattern) {
  double per_cycle = 0;
  for (long n : pattern) per_cycle += static_cast<double>(n);
  const long cycles = rows / static_cast<long>(pattern.size()), rest = rows % static_cast<long>(pattern.size());
  double cells = per_cycle * static_cast<double>(cycles);
  for (long r = 0; r < rest; ++r) cells += static_cast<double>(pattern[r]);
  return cells;
}

// One line: where the estimate comes from and how to lift the limit.
void check_size(const Scene& sc, Section& g, const LoadOptions& opt) {
  const SizeEstimate& e = sc.size;
  const std::string keys = sc.scene_kind == "tissue" ? "rows, cells_per_row, wall_particles_per_side"
                                                      : "wall_particles_per_side";
  const std::string key = sc.scene_kind == "tissue" ? "rows" : "wall_particles_per_side";
  if (e.particles >= kIndexLimit || e.pairs >= kIndexLimit)
    g.fail(key, "case too large: estimated " + e.text() + " (from " + keys +
                    "); particles and neighbour pairs must stay below 2^31");
  if (e.bytes > kDefaultMemoryLimit && !opt.allow_large)
    g.fail(key, "case too large: estimated " + e.text() + " (from " + keys + "), above the " +
                    std::to_string(static_cast<long>(kDefaultMemoryLimit / (1024 * 1024))) +
                    " MiB limit; --allow-large runs it anyway");
}

}  // namespace

Material load_material(const std::string& path) {
  const toml::table root = parse_toml_file(path, "material");
  Section top(&root, path, "");
  Section meta = top.sub("material", true);
  Material m;
  m.name = meta.folder_word("name");
  meta.text("description", "");
  meta.finish();
  Section p = top.sub("parameters", true);
  auto pos = [&](const char* k) {
    const double v = p.parameter(k);
    if (!(v > 0)) p.fail(k, "must be positive (got " + value_text(v) + ")");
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
  if (!(m.Pi < 0)) p.fail("Pi", "the osmotic potential must be negative (got " + value_text(m.Pi) + ")");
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
  m.reference_per_side = static_cast<int>(cal.integer("reference_per_side", 16, 1, kMaxPerSide));
  m.resolution_scaling = cal.boolean("resolution_scaling", true);
  m.attraction_range = cal.positive("attraction_range", 1.5);
  if (m.attraction_range <= 1.0) cal.fail("attraction_range", "must exceed 1 (the band is r0 < r <= range r0)");
  m.wall_dry_fraction = cal.number("wall_dry_fraction", 0.0);
  if (m.wall_dry_fraction < 0 || m.wall_dry_fraction >= 1)
    cal.fail("wall_dry_fraction", "must be in [0, 1)");
  {
    const std::string o = cal.choice("osmosis_pressure", {"particle", "cell_mean", "bulk_mean"}, std::string("particle"));
    using O = Material::OsmosisPressure;
    m.osmosis_pressure = o == "cell_mean" ? O::CellMean : o == "bulk_mean" ? O::BulkMean : O::Particle;
  }
  m.cohesion_pressure = cal.positive("cohesion_pressure", 5e4);
  cal.finish();
  top.finish();
  return m;
}

std::string drying_states_problem(const std::vector<double>& states) {
  if (states.empty() || states.front() != 1.0)
    return "must start with 1.0, the fresh state that is the reference of the dried ones";
  for (size_t k = 1; k < states.size(); ++k)
    if (!(states[k] > 0 && states[k] < states[k - 1])) return "must decrease and stay above 0 (X/X0 in (0, 1])";
  // Each state writes OUT/state_<X with two decimals>: two states in one
  // folder would overwrite each other's results.
  for (size_t k = 1; k < states.size(); ++k)
    if (state_folder_name(states[k]) == state_folder_name(states[k - 1]))
      return "X/X0 = " + value_text(states[k]) + " would share the folder " + state_folder_name(states[k]) +
             " with the state before it; states must differ in their first two decimals";
  return "";
}

Scene load_scene(const std::string& case_path, const LoadOptions& opt) {
  const toml::table root = parse_toml_file(case_path, "case");
  Section top(&root, case_path, "");
  Scene sc;
  sc.case_file = case_path;

  Section c = top.sub("case", true);
  sc.name = c.folder_word("name");
  sc.description = c.text("description", "");
  const std::string mat_rel = c.text("material");
  c.finish();
  sc.material_file = (fs::path(case_path).parent_path() / mat_rel).lexically_normal().string();
  // Blame the case file's key, not the path it names: "" and "." name a folder.
  std::error_code ec;
  const auto mst = fs::status(sc.material_file, ec);
  if (mat_rel.empty()) throw CaseError{case_path, "case.material", "must name a material file (got \"\")"};
  if (!fs::exists(mst))
    throw CaseError{case_path, "case.material", "material file '" + sc.material_file + "' not found"};
  if (!fs::is_regular_file(mst))
    throw CaseError{case_path, "case.material",
                    "'" + sc.material_file + "' is " + (fs::is_directory(mst) ? "a directory" : "not a regular file") +
                        ", not a material file"};
  sc.material = load_material(sc.material_file);

  Section g = top.sub("geometry", true);
  sc.scene_kind = g.choice("scene", {"single_cell", "tissue"});
  sc.layout.per_side = static_cast<int>(g.integer("wall_particles_per_side", std::nullopt, 2, kMaxPerSide));
  sc.layout.fluid_gap = g.positive("fluid_wall_gap", 1.0);
  // A cell must hold fluid: without it there is no pressure and X/X0 is 0/0.
  if (!fluid_fits(sc.material, sc.layout))
    g.fail("fluid_wall_gap", "leaves no fluid in a cell: at " + std::to_string(sc.layout.per_side) +
                                 " wall particles a side the gap must be below " +
                                 std::to_string(sc.layout.per_side * std::sqrt(3.0) / 2) + " x0");
  if (sc.scene_kind == "tissue") {
    const long rows = g.integer("rows", std::nullopt, 1, kMaxRows);
    const auto pattern = g.integers("cells_per_row", std::nullopt, 1, kMaxPerRow);
    require(!pattern.empty(), g, "cells_per_row", "must list at least one count");
    const double cells = tissue_cells(rows, pattern);
    const auto removed = g.integers("removed_cells", std::vector<long>{}, 0, Section::kIntMax);
    sc.size = estimate_size(sc.material, sc.layout.per_side, sc.layout.fluid_gap,
                            std::max(0.0, cells - static_cast<double>(removed.size())));
    check_size(sc, g, opt);  // before the rows are built: rows = 2e9 must not allocate
    sc.layout.row_counts.clear();
    for (long r = 0; r < rows; ++r) sc.layout.row_counts.push_back(static_cast<int>(pattern[r % pattern.size()]));
    for (long k : removed) sc.layout.removed.push_back(static_cast<int>(k));
    const std::string why = check_pores(sc.layout, 0.5 * sc.material.D0, sc.material.Tp);
    require(why.empty(), g, "removed_cells", why);
  } else {
    sc.size = estimate_size(sc.material, sc.layout.per_side, sc.layout.fluid_gap, 1);
    check_size(sc, g, opt);
  }
  g.finish();

  Section d = top.sub("drying", true);
  sc.states = d.numbers("states");
  if (const std::string why = drying_states_problem(sc.states); !why.empty()) d.fail("states", why);
  // The paper's protocol by default (D10): a dried state holds the water of its X/X0.
  const std::string reading = d.choice("reading", {"turgor_controlled", "prescribed_moisture"}, "prescribed_moisture");
  sc.drying.reading = reading == "turgor_controlled" ? DryingReading::TurgorControlled
                                                     : DryingReading::PrescribedMoisture;
  sc.drying.turgor_exponent = d.number("turgor_exponent", 1.0);
  require(sc.drying.turgor_exponent >= 0 && sc.drying.turgor_exponent <= 100, d, "turgor_exponent",
          "must be in [0, 100]");
  sc.drying.ramp_time = d.number("ramp_time", 0.0);
  require(sc.drying.ramp_time >= 0, d, "ramp_time", "must not be negative");
  // The adaptive ramp (D32): its keys only with ramp = "adaptive", and it
  // needs a pace to hold back.
  const bool adaptive = d.choice("ramp", {"fixed", "adaptive"}, "fixed") == "adaptive";
  for (const char* key : {"ramp_density_floor", "ramp_wait_limit"})
    require(adaptive || !d.present(key), d, key, "only with ramp = \"adaptive\"");
  if (adaptive) {
    require(sc.drying.ramp_time > 0, d, "ramp_time", "must be positive with ramp = \"adaptive\" (the pace it holds back)");
    sc.drying.density_floor = d.positive("ramp_density_floor", 0.95);
    require(sc.drying.density_floor < 1, d, "ramp_density_floor", "must be below 1 (a fraction of rho0)");
    sc.drying.wait_limit = d.positive("ramp_wait_limit", 10 * sc.drying.ramp_time);
  }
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
  // half_step by default (D24): prescribed-moisture drying is unstable lagged.
  sc.run.half_step_density =
      r.choice("density_update", {"lagged", "half_step"}, std::string("half_step")) == "half_step";
  // The SPH kernel (D34): the paper's quartic, or Wendland C2, which cannot pair.
  sc.kernel = r.choice("kernel", {"quartic", "wendland_c2"}, std::string("quartic")) == "quartic"
                  ? kernel::Kind::Quartic
                  : kernel::Kind::WendlandC2;
  sc.run.max_steps = r.integer("max_steps", std::nullopt, 1, kMaxSteps);
  sc.run.max_time = r.positive("max_time");
  sc.run.check_interval = r.integer("check_interval", 100, 1, kMaxSteps);
  sc.run.sample_interval = r.integer("sample_interval", 1000, 1, kMaxSteps);
  sc.run.snapshot_interval = r.integer("snapshot_interval", 0, 0, kMaxSteps);
  sc.run.checkpoint_interval = r.integer("checkpoint_interval", 0, 0, kMaxSteps);
  if (r.present("relaxation_time")) sc.relaxation_time = r.positive("relaxation_time");
  // How each state is brought to its equilibrium (docs/time-to-solution.md).
  sc.fast_settle = r.choice("settle", {"dynamics", "fast"}, std::string("dynamics")) == "fast";
  if (r.present("fast")) {
    Section fs = r.sub("fast", true);
    require(sc.fast_settle, r, "fast", "only with settle = \"fast\"");
    sc.fast.viscosity_factor = fs.positive("viscosity_factor", sc.fast.viscosity_factor);
    require(sc.fast.viscosity_factor <= 1, fs, "viscosity_factor", "must be in (0, 1]: it lowers the viscosity");
    sc.fast.osmosis_factor = fs.positive("osmosis_factor", sc.fast.osmosis_factor);
    require(sc.fast.osmosis_factor >= 1 && sc.fast.osmosis_factor <= 100, fs, "osmosis_factor", "must be in [1, 100]");
    sc.fast.wall_inertia = fs.positive("wall_inertia", sc.fast.wall_inertia);
    require(sc.fast.wall_inertia >= 1 && sc.fast.wall_inertia <= 1000, fs, "wall_inertia", "must be in [1, 1000]");
    fs.finish();
  }
  Section e = r.sub("equilibrium", false);
  sc.run.eq.window = e.positive("window", sc.run.eq.window);
  sc.run.eq.windows = static_cast<int>(e.integer("windows", sc.run.eq.windows, 1, kMaxWindows));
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
  // A floor at or below the guard's band would let the guard stop the run first.
  require(!sc.drying.adaptive() || sc.drying.density_floor > sc.run.stab.rho_low, d, "ramp_density_floor",
          "must lie above the density guard's low end (run.stability.rho_band[0] = " +
              std::to_string(sc.run.stab.rho_low) + ")");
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
  // An empty list runs nothing and would report "equilibrium" at once.
  require(!common.empty(), ef, "list", "must list at least one effect");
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
