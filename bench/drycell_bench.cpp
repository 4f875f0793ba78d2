// drycell_bench: timings of the solver on the real case files (bench/README.md).
//
// Every benchmark starts from the same warmed state of its case: the set-up
// state of the case file run for kWarmSteps steps with every effect the case
// lists (fresh state), so particles are off the perfect lattice and the
// neighbour lists have their working size. Times are wall-clock
// (UseRealTime: the solver is OpenMP parallel). Counters:
//   particles             particles in the state
//   omp_threads           omp_get_max_threads() while the benchmark ran
//                         (not "threads": Google Benchmark already writes a
//                         "threads" field of its own into the JSON)
//   particle_steps_per_s  particles x iterations / wall time
//
// Every name ends in /threads:N, the OpenMP thread count it runs at.
//   NeighbourBuild/<case>     configure + build of the lists every listed effect requests
//   FluidPass/<case>          compute_rates with only the SPH fluid effects
//   WallPass/<case>           compute_rates with only the wall effects
//   TissuePass/<case>         compute_rates with only pectin + the cell-cell contact
//   Step/<case>               one full Simulation::step, every effect
//   StepWithout/<effect>      the paper tissue step with that effect removed (1 thread)
//   StepDried/<case>          the step of a dried state: the warmed fresh state
//                             set to X/X0 = 0.8 with the case's dried effects
//                             and warmed again (fluid_cohesion at full strength)
//   StepSwap/<case>/<effect>  the tissue step with one effect in place of the
//                             case's (kSwaps: the wall-line contact of D35 for
//                             eq. A.22's particle pairs), 1 thread
//   Ceiling/parallel_compute  an ideal parallel loop: the machine's own speed-up limit
//   Effect/<effect>           that effect's apply() alone on the paper tissue
//                             (lists built, inside the full simulation; every thread count)
//   Equilibrium/<case>/settle:<mode>  time to solution: the fresh state of a
//                             quick tissue run from its set-up to equilibrium,
//                             once per repetition (1 thread); counters steps,
//                             simulated_s, equilibrium (1 or 0); its
//                             particle_steps_per_s is particles x steps / wall s
#include <benchmark/benchmark.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "io/provenance.hpp"
#include "io/scene.hpp"
#include "model/drying.hpp"
#include "model/geometry.hpp"
#include "model/registry.hpp"
#include "model/run_state.hpp"
#include "model/simulation.hpp"
#include "model/sweep.hpp"

#ifndef DRYCELL_SOURCE_DIR
#define DRYCELL_SOURCE_DIR "."
#endif

namespace {

using drycell::Simulation;
using drycell::State;

constexpr int kWarmSteps = 300;
constexpr double kDriedX = 0.8;     // StepDried: the first dried state, fluid_cohesion at full strength
constexpr long kDriedSteps = 6000;  // StepDried: steps of its ramp before timing (the ramp is 2e-5 s)
const std::string kPaperTissue = "apple_dense_paper";

struct CaseSpec {
  std::string key;   // used in benchmark names
  std::string file;  // relative to the source tree
  bool tissue;
};

// The tissue whose time to equilibrium is tracked (issue 14 point 5): 17
// cells, about 40 s of its fresh state in dynamics on the development VM
// (the turgor-controlled twin: its fresh state is the default's but for
// fluid_cohesion and the half-step density).
const std::string kEquilibriumCase = "cases/turgor/tissue/apple_mini_turgor_quick.toml";

// The step's throughput is measured on the turgor-controlled twins
// (cases/turgor/): the rows keep their names and their baselines from before
// the library's default reading became prescribed moisture (2026-12-18); the
// default's effects differ only by fluid_cohesion and the half-step density.
const std::vector<CaseSpec>& cases() {
  static const std::vector<CaseSpec> c = {
      {"apple_fresh_coarse", "cases/turgor/single_cell/apple_fresh_turgor_coarse.toml", false},
      {"apple_fresh_paper", "cases/turgor/single_cell/apple_fresh_turgor_paper.toml", false},
      {"apple_dense_quick", "cases/turgor/tissue/apple_dense_turgor_quick.toml", true},
      {"apple_dense_paper", "cases/turgor/tissue/apple_dense_turgor_paper.toml", true},
  };
  return c;
}

// The dried step is timed on the library's own cases (the default reading,
// with fluid_cohesion, which the turgor twins above do not list).
const std::vector<CaseSpec>& dried_cases() {
  static const std::vector<CaseSpec> c = {
      {"apple_dense_quick", "cases/tissue/apple_dense_quick.toml", true},
      {"apple_dense_paper", "cases/tissue/apple_dense_paper.toml", true},
  };
  return c;
}

// Other laws for an effect the library lists, timed on every tissue: since
// 2026-12-25 the library's contact is the wall line (D35), and the paper's
// eq. A.22 between wall particles is the one a user may swap back in.
const std::vector<std::pair<std::string, std::string>> kSwaps = {
    {"cell_cell_repulsion_segment", "cell_cell_repulsion"},
};

// The passes time the registry's groups (model/registry.cpp), each as far as the case lists them.
const std::vector<std::string> kFluid = drycell::effects_in(drycell::EffectGroup::Fluid);
const std::vector<std::string> kWall = drycell::effects_in(drycell::EffectGroup::Wall);
const std::vector<std::string> kTissue = drycell::effects_in(drycell::EffectGroup::Tissue);

std::string source_dir() {
  if (const char* e = std::getenv("DRYCELL_SOURCE_DIR"); e && *e) return e;
  return DRYCELL_SOURCE_DIR;
}

// A case after set-up and warm-up; built once, on first use.
struct Prepared {
  drycell::Scene scene;
  State warm;
  double dt = 0;
};

const Prepared& prepared(const std::string& key, const std::vector<CaseSpec>& from = cases()) {
  static std::map<std::string, std::unique_ptr<Prepared>> cache;
  const std::string slot = (&from == &cases() ? "" : "dried:") + key;
  auto it = cache.find(slot);
  if (it != cache.end()) return *it->second;
  const auto spec = std::find_if(from.begin(), from.end(), [&](const CaseSpec& c) { return c.key == key; });
  if (spec == from.end()) throw std::runtime_error("unknown case " + key);
  auto p = std::make_unique<Prepared>();
  try {
    p->scene = drycell::load_scene(source_dir() + "/" + spec->file);
  } catch (const drycell::CaseError& e) {
    throw std::runtime_error(e.what());
  }
  const auto& sc = p->scene;
  State s = drycell::scene_start_state(sc);                 // the set-up every run starts from
  drycell::apply_dryness(s, sc.drying, 1.0, 1.0, 0.0);      // fresh state, as run_state does
  Simulation sim(std::move(s), sc.effects_fresh);
  p->dt = sc.run.dt > 0 ? sc.run.dt : sc.run.dt_factor * sim.stable_dt();
  for (int k = 0; k < kWarmSteps; ++k) sim.step(p->dt);
  p->warm = sim.state();
  return *cache.emplace(slot, std::move(p)).first->second;
}

bool finite(const State& s) { return s.p.x.allFinite() && s.p.v.allFinite(); }

// The first dried state, as the sweep runs it: the warmed fresh state taken
// as the fresh reference, then the case's ramp towards X/X0 = 0.8 with its
// dried effects for kDriedSteps steps (past the ramp's end, so fluid_cohesion,
// D30, is at full strength; setting X at once instead throws the tissue into
// a transient that blows up). Not a settled dried state (its walls have not
// closed in, so it has somewhat fewer close pairs), but every dried-only
// cost is in its step. Counter x_over_x0: the dryness it reached.
const Prepared& prepared_dried(const std::string& key) {
  static std::map<std::string, std::unique_ptr<Prepared>> cache;
  auto it = cache.find(key);
  if (it != cache.end()) return *it->second;
  const Prepared& fresh = prepared(key, dried_cases());
  auto p = std::make_unique<Prepared>();
  p->scene = fresh.scene;
  const auto plan = drycell::sweep_plan(p->scene);
  State s = fresh.warm;
  drycell::record_fresh_reference(s);
  Simulation sim(std::move(s), plan.effects_dried);
  auto run = plan.run;
  run.max_steps = kDriedSteps;
  run.checkpoint_interval = 0;
  const auto r = drycell::run_state(sim, 1.0, kDriedX, plan.drying_at(kDriedX), run, nullptr);
  if (r.stop_reason == "unstable") throw std::runtime_error("dried warm-up of " + key + ": " + r.diag.message);
  p->dt = run.dt > 0 ? run.dt : run.dt_factor * sim.stable_dt();
  p->warm = sim.state();
  return *cache.emplace(key, std::move(p)).first->second;
}

// The listed effects of the case that are in `keep`, in the case's order.
std::vector<std::string> subset(const std::vector<std::string>& listed, const std::vector<std::string>& keep) {
  std::vector<std::string> out;
  for (const auto& e : listed)
    if (std::find(keep.begin(), keep.end(), e) != keep.end()) out.push_back(e);
  return out;
}

// The list with `from` replaced by `to` in its place; empty if `from` is not listed.
std::vector<std::string> swapped(const std::vector<std::string>& listed, const std::string& from,
                                 const std::string& to) {
  if (std::find(listed.begin(), listed.end(), from) == listed.end()) return {};
  std::vector<std::string> out = listed;
  std::replace(out.begin(), out.end(), from, to);
  return out;
}

std::vector<std::string> without(const std::vector<std::string>& listed, const std::string& drop) {
  std::vector<std::string> out;
  for (const auto& e : listed)
    if (e != drop) out.push_back(e);
  return out;
}

// Sets the OpenMP thread count for one benchmark run, restores it after.
class Threads {
 public:
  explicit Threads(int n) : prev_(omp_get_max_threads()) {
    if (n > 0) omp_set_num_threads(n);
  }
  ~Threads() { omp_set_num_threads(prev_); }
  Threads(const Threads&) = delete;
  Threads& operator=(const Threads&) = delete;

 private:
  int prev_;
};

void counters(benchmark::State& st, int particles) {
  st.counters["particles"] = particles;
  st.counters["omp_threads"] = omp_get_max_threads();
  st.counters["particle_steps_per_s"] =
      benchmark::Counter(static_cast<double>(particles) * static_cast<double>(st.iterations()),
                         benchmark::Counter::kIsRate);
}

// Runs `body(st)` with preparation errors reported as skipped benchmarks.
template <class F>
void guarded(benchmark::State& st, F&& body) {
  try {
    body(st);
  } catch (const std::exception& e) {
    st.SkipWithError(e.what());
  }
}

void bm_neighbour_build(benchmark::State& st, std::string key, int threads) {
  guarded(st, [&](benchmark::State& st) {
    Threads scope(threads);
    const Prepared& p = prepared(key);
    Simulation sim(p.warm, p.scene.effects_fresh);
    for (auto _ : st) {
      sim.refresh_neighbours();
      benchmark::DoNotOptimize(sim.neighbours().builds());
    }
    counters(st, sim.state().p.size());
    // Candidate partners per fluid particle (cut-off 2h plus the skin, both directions).
    const auto& nb = sim.neighbours();
    st.counters["ff_pairs_per_fluid"] =
        static_cast<double>(nb.pair_count(drycell::Family::FluidFluid)) / std::max(1, sim.state().n_fluid());
  });
}

// compute_rates with a subset of the case's effects (no integration: the
// state stays the warmed one, the lists are built once).
void bm_pass(benchmark::State& st, std::string key, std::vector<std::string> keep, int threads) {
  guarded(st, [&](benchmark::State& st) {
    Threads scope(threads);
    const Prepared& p = prepared(key);
    const auto list = subset(p.scene.effects_fresh, keep);
    if (list.empty()) { st.SkipWithError("case lists none of these effects"); return; }
    if (const auto err = drycell::check_effect_list(list); !err.empty()) { st.SkipWithError(err.c_str()); return; }
    Simulation sim(p.warm, list);
    for (auto _ : st) {
      sim.compute_rates(p.dt);
      benchmark::DoNotOptimize(sim.state().p.f.data());
      benchmark::ClobberMemory();
    }
    counters(st, sim.state().p.size());
  });
}

void bm_step(benchmark::State& st, std::string key, std::vector<std::string> list, int threads, bool dried) {
  guarded(st, [&](benchmark::State& st) {
    Threads scope(threads);
    const Prepared& p = dried ? prepared_dried(key) : prepared(key);
    Simulation sim(p.warm, list);
    const long builds0 = sim.neighbours().builds();
    // The step as a run takes it: an adaptive dt is renewed every
    // check_interval steps (model/run_state.cpp). With the warm state's dt
    // kept, a fresh tissue still inflating outruns it and goes non-finite
    // after some 1,000 steps (Step/apple_dense_quick at min_time 0.5 s).
    const auto& rc = p.scene.run;
    double dt = p.dt;
    long n = 0;
    for (auto _ : st) {
      sim.step(dt);
      if (rc.dt <= 0 && rc.check_interval > 0 && ++n % rc.check_interval == 0) dt = rc.dt_factor * sim.stable_dt();
      benchmark::ClobberMemory();
    }
    if (!finite(sim.state())) { st.SkipWithError("state went non-finite"); return; }
    counters(st, sim.state().p.size());
    if (dried) {
      double x = 0;
      for (const auto& c : sim.state().cells) x += c.x_over_x0;
      st.counters["x_over_x0"] = x / std::max<size_t>(1, sim.state().cells.size());
    }
    // Neighbour list rebuilds per 1000 steps (part of the step's cost).
    st.counters["nb_builds_per_kstep"] =
        1000.0 * static_cast<double>(sim.neighbours().builds() - builds0) / std::max<double>(1, st.iterations());
  });
}

// One effect's apply() alone, on the warmed paper tissue with every list built.
void bm_effect(benchmark::State& st, std::string key, std::vector<std::string> list, std::string effect,
               int threads) {
  guarded(st, [&](benchmark::State& st) {
    Threads scope(threads);
    const Prepared& p = prepared(key);
    Simulation sim(p.warm, list);
    sim.compute_rates(p.dt);  // geometry, rho and pressure as in a step
    drycell::Effect* e = nullptr;
    for (const auto& u : sim.effects())
      if (u->name() == effect) e = u.get();
    if (!e) { st.SkipWithError("effect not listed"); return; }
    for (auto _ : st) {
      e->apply(sim.state(), sim.neighbours(), p.dt);
      benchmark::ClobberMemory();
    }
    counters(st, sim.state().p.size());
  });
}

// The machine's own limit: a loop with no shared data and no dependence
// between iterations, about as long per call as the paper tissue step. Its
// speed-up over 1 thread is the most any step can reach on this machine (on
// the development VM 1.80-1.87x, not 2: vCPU scheduling, clock, barriers),
// so the step's speed-up is read against it.
void bm_ceiling(benchmark::State& st, int threads) {
  Threads scope(threads);
  constexpr int kItems = 1 << 15;
  std::vector<double> a(kItems, 1.0);
  for (auto _ : st) {
#pragma omp parallel for schedule(static)
    for (int i = 0; i < kItems; ++i) {
      double x = a[i];
      for (int k = 0; k < 8; ++k) x = std::sqrt(x + 1.0);
      a[i] = 0.5 * x;
    }
    benchmark::DoNotOptimize(a.data());
    benchmark::ClobberMemory();
  }
  counters(st, kItems);
}

// Effect lists are known only after the case files are read; a case that
// does not load is still registered and then reported as skipped.
std::vector<std::string> listed(const std::string& file, bool dried = false) {
  try {
    const auto sc = drycell::load_scene(source_dir() + "/" + file);
    return dried ? sc.effects_dried : sc.effects_fresh;
  } catch (const drycell::CaseError&) {
    return {};
  }
}

bool exists(const std::string& file) { return std::ifstream(source_dir() + "/" + file).good(); }

// One state from set-up to equilibrium: what a user waits for. The steps are
// deterministic (a change is a change of the path, not noise); the wall time
// is the benchmark's own.
void bm_equilibrium(benchmark::State& st, std::string file, bool fast) {
  guarded(st, [&](benchmark::State& st) {
    Threads scope(1);
    drycell::Scene sc;
    try {
      sc = drycell::load_scene(source_dir() + "/" + file);
    } catch (const drycell::CaseError& e) {
      throw std::runtime_error(e.what());
    }
    sc.fast_settle = fast;
    drycell::StateResult r;
    int particles = 0;
    for (auto _ : st) {
      Simulation sim(drycell::scene_start_state(sc), sc.effects_fresh);
      particles = sim.state().p.size();
      r = drycell::run_state(sim, 1.0, 1.0, sc.drying, sc.run, nullptr);
    }
    if (r.stop_reason == "unstable") { st.SkipWithError(r.diag.message.c_str()); return; }
    st.counters["particles"] = particles;
    st.counters["omp_threads"] = omp_get_max_threads();
    st.counters["steps"] = static_cast<double>(r.steps);
    st.counters["simulated_s"] = r.sim_time;
    st.counters["equilibrium"] = r.equilibrium ? 1 : 0;
    st.counters["particle_steps_per_s"] =
        benchmark::Counter(static_cast<double>(particles) * static_cast<double>(r.steps), benchmark::Counter::kIsRate);
  });
}

void register_all() {
  auto opts = [](benchmark::internal::Benchmark* b) {
    b->UseRealTime()->Unit(benchmark::kMicrosecond);
  };
  auto sfx = [](int t) { return "/threads:" + std::to_string(t); };
  std::vector<int> thread_counts = {1, 2};
  if (omp_get_max_threads() > 2) thread_counts.push_back(omp_get_max_threads());

  for (int t : thread_counts)
    opts(benchmark::RegisterBenchmark(("Ceiling/parallel_compute" + sfx(t)).c_str(), bm_ceiling, t));

  std::vector<CaseSpec> present;
  for (const auto& c : cases()) {
    if (exists(c.file)) present.push_back(c);
    else std::fprintf(stderr, "drycell_bench: %s/%s not found: its benchmarks are not registered\n",
                      source_dir().c_str(), c.file.c_str());
  }
  // Passes and builds: 1 thread everywhere; tissues (above the solver's
  // OpenMP size thresholds) also at every other thread count.
  for (const auto& c : present)
    for (int t : thread_counts) {
      if (t > 1 && !c.tissue) continue;
      opts(benchmark::RegisterBenchmark(("NeighbourBuild/" + c.key + sfx(t)).c_str(), bm_neighbour_build, c.key, t));
      opts(benchmark::RegisterBenchmark(("FluidPass/" + c.key + sfx(t)).c_str(), bm_pass, c.key, kFluid, t));
      opts(benchmark::RegisterBenchmark(("WallPass/" + c.key + sfx(t)).c_str(), bm_pass, c.key, kWall, t));
      if (c.tissue)
        opts(benchmark::RegisterBenchmark(("TissuePass/" + c.key + sfx(t)).c_str(), bm_pass, c.key, kTissue, t));
    }
  for (const auto& c : present) {
    const auto list = listed(c.file);
    for (int t : thread_counts)
      opts(benchmark::RegisterBenchmark(("Step/" + c.key + sfx(t)).c_str(), bm_step, c.key, list, t, false));
    for (const auto& [from, to] : kSwaps) {
      const auto other = swapped(list, from, to);
      if (other.empty()) continue;
      opts(benchmark::RegisterBenchmark(("StepSwap/" + c.key + "/" + to + sfx(1)).c_str(), bm_step, c.key, other, 1, false));
    }
  }
  for (const auto& c : dried_cases())
    if (exists(c.file))
      for (int t : thread_counts)
        opts(benchmark::RegisterBenchmark(("StepDried/" + c.key + sfx(t)).c_str(), bm_step, c.key,
                                          listed(c.file, true), t, true));
  if (exists(kEquilibriumCase))
    for (const bool fast : {false, true})
      benchmark::RegisterBenchmark(("Equilibrium/apple_mini_quick/settle:" + std::string(fast ? "fast" : "dynamics") + sfx(1)).c_str(),
                                   bm_equilibrium, kEquilibriumCase, fast)
          ->UseRealTime()
          ->Unit(benchmark::kSecond)
          ->Iterations(1);
  // The per-effect breakdown runs at 1 thread: work per step, which a shared
  // machine reproduces to a few percent (bench/README.md "Noise").
  const auto paper = std::find_if(present.begin(), present.end(),
                                  [](const CaseSpec& c) { return c.key == kPaperTissue; });
  if (paper == present.end()) return;
  const auto all = listed(paper->file);
  for (const auto& e : all) {
    const auto rest = without(all, e);
    // A removal that leaves a dependency unmet is not a valid composition.
    if (!drycell::check_effect_list(rest).empty()) continue;
    opts(benchmark::RegisterBenchmark(("StepWithout/" + e + sfx(1)).c_str(), bm_step, paper->key, rest, 1, false));
  }
  // Each effect alone at every thread count too: which loops scale.
  for (int t : thread_counts) {
    for (const auto& e : all)
      opts(benchmark::RegisterBenchmark(("Effect/" + e + sfx(t)).c_str(), bm_effect, paper->key, all, e, t));
    for (const auto& [from, to] : kSwaps)
      if (const auto other = swapped(all, from, to); !other.empty())
        opts(benchmark::RegisterBenchmark(("Effect/" + to + sfx(t)).c_str(), bm_effect, paper->key, other, to, t));
  }
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::AddCustomContext("drycell_git_revision", drycell::git_revision());
  benchmark::AddCustomContext("drycell_build_flags", drycell::build_flags());
  benchmark::AddCustomContext("omp_max_threads", std::to_string(omp_get_max_threads()));
  benchmark::AddCustomContext("warm_steps", std::to_string(kWarmSteps));
  register_all();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
