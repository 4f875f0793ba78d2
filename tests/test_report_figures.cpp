// The report's figure files (issue 17 point 5): the C++ chooses, orders and
// flags what each figure draws; the gnuplot scripts only plot. A small fixed
// set of runs and the exact text of the parts that carry those choices.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "helpers.hpp"
#include "io/run_tables.hpp"
#include "validation/figures/figure_data.hpp"
#include "validation/figures/report_figures.hpp"
#include "validation/runner.hpp"
#include "io/scene.hpp"
#include "validation/accuracy/accuracy_figures.hpp"
#include "validation/study/figures.hpp"

using namespace drycell::validation;

namespace {

StateRow state(double x, double a, bool equilibrium = true) {
  StateRow s;
  s.x_nominal = x, s.x_measured = x + 0.01 * (1 - x);
  s.A = a, s.D = a, s.P = a, s.R = 1, s.EL = 1, s.C = 1;
  s.iA = a, s.iD = a, s.iP = a, s.iR = 1, s.iEL = 1, s.iC = 1;
  s.porosity = 0, s.porosity_norm = NAN, s.pore_A_norm = NAN;
  s.equilibrium = equilibrium;
  s.cells = 12;
  return s;
}

CaseRun tissue(const std::string& variant, const std::string& res, int removed, std::vector<StateRow> states) {
  CaseRun c;
  c.name = "apple_" + variant + "_" + res;
  c.material = "apple", c.scene = "tissue", c.variant = variant, c.resolution = res;
  c.removed_cells = removed, c.layout_cells = 39;
  c.states = std::move(states);
  return c;
}

// The block of `text` with this index (blocks apart by two blank lines).
std::string block(const std::string& text, int index) {
  size_t at = 0;
  for (int k = 0; k < index; ++k) {
    at = text.find("\n\n\n", at);
    if (at == std::string::npos) return "";
    at += 3;
  }
  const size_t end = text.find("\n\n\n", at);
  return text.substr(at, end == std::string::npos ? std::string::npos : end + 1 - at);
}

std::vector<CaseRun> fixed_runs() {
  return {
      // states out of order on purpose: the figure sorts them
      tissue("dense", "coarse", 0, {state(1, 1), state(0.6, 0.7)}),
      tissue("dense", "quick", 0, {state(0.6, 0.72), state(1, 1), state(0.3, 0.5)}),
      tissue("holey", "quick", 8, {state(1, 1), state(0.6, 0.8), state(0.3, 0.6, false)}),
  };
}

}  // namespace

TEST(ReportData, TissueMetricsFigureChoosesSortsAndFlags) {
  const auto runs = fixed_runs();
  Reference ref;
  ref.trends.push_back({"mayor2005", "apple", "A/A0", "whole run", "decreasing"});
  ref.trends.push_back({"other2010", "apple", "A/A0", "X/X0 > 0.2", "steady"});
  ref.points.push_back({"karunasena2014a", "apple", "A/A0", "end", 0.2, 0.4});
  ref.points.push_back({"karunasena2014a", "apple", "A_um2", "fresh", 1.0, 20000});
  const auto f = tissue_metrics_figure(runs, ref, "apple");
  ASSERT_TRUE(f);
  EXPECT_EQ(f->name, "fig7_apple_tissue_metrics");
  EXPECT_EQ(f->script, "metrics.gp");
  // The panels carry the literature's directions, one line each ('|').
  EXPECT_NE(block(f->data, 1).find("1,A/A0,A,area,mayor2005 (whole run): decreasing|other2010 (X/X0 > 0.2): steady\n"),
            std::string::npos)
      << f->data;
  // Best resolution per variant (the coarse dense is left out), dense first
  // (black, slot 1), the porous one by its removed cells, whatever its name
  // (slot 2); the state off equilibrium gives the cross its legend entry.
  EXPECT_EQ(block(f->data, 2),
            "block,kind,title,style,mark,panel\n"
            "3,tissue,dense (quick),1,0,0\n"
            "4,tissue,holey (quick),2,0,0\n"
            "-1,interior_key,dashed: interior cells only,0,0,0\n"
            "-1,cross_key,state not at equilibrium,0,0,0\n"
            "5,literature,karunasena2014a (experiment),1,0,0\n");
  // Rows by nominal X/X0 ascending; x is the measured X/X0.
  EXPECT_EQ(block(f->data, 3),
            "x,A,D,P,R,EL,C,iA,iD,iP,iR,iEL,iC,equilibrium,band\n"
            "0.307,0.5,0.5,0.5,1,1,1,0.5,0.5,0.5,1,1,1,1,NaN\n"
            "0.604,0.72,0.72,0.72,1,1,1,0.72,0.72,0.72,1,1,1,1,NaN\n"
            "1,1,1,1,1,1,1,1,1,1,1,1,1,1,NaN\n");
  EXPECT_NE(block(f->data, 4).find("\n0.307,0.6,0.6,0.6,1,1,1,0.6,0.6,0.6,1,1,1,0,NaN\n"), std::string::npos) << f->data;
  // The literature's A/A0 point in the A column only; absolute sizes are not drawn.
  EXPECT_EQ(block(f->data, 5),
            "x,A,D,P,R,EL,C,iA,iD,iP,iR,iEL,iC,equilibrium,band\n"
            "0.2,0.4,NaN,NaN,NaN,NaN,NaN,NaN,NaN,NaN,NaN,NaN,NaN,1,NaN\n");
  EXPECT_FALSE(tissue_metrics_figure(runs, ref, "grape"));
}

TEST(ReportData, FigureListInPageOrderWithSkips) {
  const auto runs = fixed_runs();
  const std::vector<std::pair<CaseRun, std::string>> stability = {{runs[1], "smoke"}, {runs[2], "quick (unfinished)"}};
  const FigureSet set = report_figures(runs, "case,group,verdict\n", Reference{}, stability, {});
  std::vector<std::string> names;
  for (const auto& f : set.figures) names.push_back(f.name);
  EXPECT_EQ(names, (std::vector<std::string>{"fig7_apple_tissue_metrics", "fig_readings", "fig_measured_moisture",
                                             "fig_stability_map"}));
  ASSERT_GE(set.skipped.size(), 4u);
  EXPECT_EQ(set.skipped[0].first, "fig10_grape_tissue_metrics");
  const std::string list = figures_csv(set.figures);
  EXPECT_EQ(list.substr(0, list.find('\n', list.find('\n') + 1) + 1),
            "name,script,section,title\n"
            "fig7_apple_tissue_metrics,metrics.gp,replica,Apple tissue: normalised cell metrics against moisture "
            "(paper Fig. 7)\n");
  // The stability map: a row per sweep, labelled with the profile it came from.
  const std::string sm = set.figures.back().data;
  EXPECT_NE(sm.find("\napple_holey_quick (quick (unfinished)),apple_holey_quick,apple,1,quick,quick (unfinished),0.3,"
                    "0.6,0.3,"),
            std::string::npos)
      << sm;
}

TEST(ReportData, EmptyBlockIsOneNaNRow) {
  Blocks b;
  b.block("a,b").row(1.5, "x, y");
  b.block("c,d,e");
  b.block("f").row(NAN);
  EXPECT_EQ(b.str(), "a,b\n1.5,x; y\n\n\nc,d,e\nNaN,NaN,NaN\n\n\nf\nNaN\n");
}

// The stability map takes the other profiles' sweeps by what their case
// files say (scene, material, pores), not by folder name: the dense tissue
// and the most porous one of the series, not a less porous one, a single
// cell or a smaller tissue; a sweep still running is marked unfinished.
TEST(ReportData, StabilityMapChoosesOtherProfilesByCaseMetadata) {
  namespace fs = std::filesystem;
  const fs::path root = drycell::test::temp_path("drycell_stability_map");
  fs::remove_all(root);
  drycell::State s = drycell::test::make_state(drycell::test::apple(), 6, {2, 1});
  auto folder = [&](const std::string& name, const std::string& case_file, bool running) {
    const fs::path d = root / "runs" / "validation" / "other" / name;
    fs::create_directories(d / "state_1.00");
    drycell::StateRecord fresh;
    fresh.result.x_nominal = 1.0, fresh.result.equilibrium = true, fresh.result.stop_reason = "equilibrium";
    std::ostringstream o;
    o << drycell::csv_header(drycell::sweep_columns());
    drycell::write_csv_row(o, drycell::sweep_columns(), drycell::SweepRowData{fresh, s, {}});
    std::ofstream(d / "sweep.csv") << o.str();
    // a running sweep has only its states' summaries (and a checkpoint)
    std::ofstream(running ? d / "state_1.00" / "summary.json" : d / "summary.json")
        << "{\"case_file\": \"" << drycell::test::source_path(case_file) << "\", \"material\": \"apple\"}";
    if (running) std::ofstream(d / "checkpoint.bin") << "x";
  };
  folder("first", "cases/turgor/tissue/apple_dense_turgor_quick.toml", false);
  folder("second", "cases/turgor/tissue/apple_porous20_turgor_quick.toml", true);
  folder("third", "cases/turgor/tissue/apple_porous05_turgor_quick.toml", false);
  folder("fourth", "cases/turgor/single_cell/apple_x06_turgor_coarse.toml", false);
  folder("fifth", "cases/turgor/tissue/apple_mini_turgor_quick.toml", false);
  const auto rs = stability_runs({}, root.string(), "smoke");
  std::vector<std::string> got;
  for (const auto& [r, src] : rs) got.push_back(r.name + " " + src);
  EXPECT_EQ(got, (std::vector<std::string>{"first other", "second other (unfinished)"}));
  // Judged against a program: a folder whose key is today's key of its case,
  // material and program is current; one without a key, or with another, is stale.
  const std::string program = drycell::test::source_path("CMakeLists.txt");  // any file stands for the program
  const std::string dense = drycell::test::source_path("cases/turgor/tissue/apple_dense_turgor_quick.toml");
  std::ofstream(root / "runs" / "validation" / "other" / "first" / "input.key")
      << drycell::validation::input_key(dense, drycell::load_scene(dense).material_file, program)
      << " lowest_state 0.300000";
  // Finished, cut short by --lowest-state: its checkpoint at the next state
  // beside its key does not make it unfinished.
  std::ofstream(root / "runs" / "validation" / "other" / "first" / "checkpoint.bin") << "x";
  got.clear();
  for (const auto& [r, src] : stability_runs({}, root.string(), "smoke", program)) got.push_back(r.name + " " + src);
  EXPECT_EQ(got, (std::vector<std::string>{"first other", "second other (unfinished) (stale)"}));
  std::ofstream(root / "runs" / "validation" / "other" / "first" / "input.key") << "0123456789abcdef";
  got.clear();
  for (const auto& [r, src] : stability_runs({}, root.string(), "smoke", program)) got.push_back(r.name + " " + src);
  EXPECT_EQ(got.front(), "first other (stale)");
  // A run under way (its partial key, today's): its sweep.csv counts only if
  // written after the key, not an earlier run's left beside it.
  const fs::path first = root / "runs" / "validation" / "other" / "first";
  fs::remove(first / "checkpoint.bin");
  fs::remove(first / "input.key");
  std::ofstream(first / drycell::validation::kPartialKeyFile)
      << drycell::validation::input_key(dense, drycell::load_scene(dense).material_file, program);
  fs::last_write_time(first / "sweep.csv", fs::last_write_time(first / drycell::validation::kPartialKeyFile) -
                                               std::chrono::seconds(10));
  got.clear();
  for (const auto& [r, src] : stability_runs({}, root.string(), "smoke", program)) got.push_back(r.name + " " + src);
  EXPECT_EQ(got.front(), "first other (stale)");
  fs::last_write_time(first / "sweep.csv", fs::last_write_time(first / drycell::validation::kPartialKeyFile) +
                                               std::chrono::seconds(10));
  got.clear();
  for (const auto& [r, src] : stability_runs({}, root.string(), "smoke", program)) got.push_back(r.name + " " + src);
  EXPECT_EQ(got.front(), "first other");
  fs::remove_all(root);
}

// A study's figures: one ensemble figure per material and resolution, a
// series per panel and level with values only, the series table pointing
// past the title and itself; one tornado per material, its bars in order.
// The stability map's reach of a sweep: the lowest state in order with
// equilibrium; a physical limit (D32) ends it with its reason, like a guard.
TEST(ReportData, ReachEndsAtAPhysicalLimitWithItsReason) {
  CaseRun r;
  for (double x : {1.0, 0.3, 0.1, 0.05}) {
    StateRow s;
    s.x_nominal = x;
    s.equilibrium = x > 0.05;
    s.stop_reason = x > 0.05 ? "equilibrium" : "physical_limit";
    s.diagnostic = x > 0.05 ? "" : "physical_limit at step 1: the wall does not close around less fluid";
    r.states.push_back(s);
  }
  const Reach a = reach_of(r);
  EXPECT_EQ(a.lowest_ok, 0.1);
  EXPECT_EQ(a.first_fail, 0.05);
  EXPECT_EQ(a.lowest_listed, 0.05);
  EXPECT_EQ(a.why.rfind("physical_limit: physical_limit at step 1", 0), 0u) << a.why;
  // Planned to 0.01 (the stability profile): the map shows how far short it stopped.
  r.planned_states = {1.0, 0.3, 0.1, 0.05, 0.01};
  EXPECT_EQ(reach_of(r).lowest_listed, 0.01);
  EXPECT_EQ(reach_of(r).lowest_ok, 0.1);
  EXPECT_EQ(key_lowest_state("0c9506f83029faf6 lowest_state 0.300000"), 0.3);
  EXPECT_EQ(key_lowest_state("0c9506f83029faf6"), 0.0);
  EXPECT_EQ(key_inputs("0c9506f83029faf6 lowest_state 0.300000"), "0c9506f83029faf6");
}

TEST(ReportData, StudyFiguresListAndBlocks) {
  using drycell::study::EnsemblePoint;
  const double nan = NAN;
  std::vector<EnsemblePoint> pts = {
      {"apple", "dense", 6, 1.0, {1, 1, nan, nan}, {1, 1, nan, nan}, {1, 1, nan, nan}},
      {"apple", "dense", 6, 0.9, {0.9, 0.95, nan, nan}, {0.89, 0.94, nan, nan}, {0.91, 0.96, nan, nan}},
      {"apple", "pore1", 6, 0.9, {0.92, 0.96, 0.97, 0.95}, {0.9, 0.95, 0.96, 0.94}, {0.94, 0.97, 0.98, 0.96}},
  };
  const std::vector<drycell::study::TornadoBar> bars = {{"apple", "pore1", "k_wc", "A/A0", -0.5},
                                                        {"apple", "pore1", "k_d", "A/A0", 0.2},
                                                        {"apple", "pore1", "k_wc", "P/P0", nan}};
  const auto set = drycell::study::study_figures(pts, bars);
  ASSERT_EQ(set.figures.size(), 2u);
  EXPECT_EQ(set.figures[0].name, "fig_study_ensemble_apple_k6");
  EXPECT_EQ(block(set.figures[0].data, 1),
            "block,kind,title,style,mark,panel\n"
            "2,level,dense,1,0,1\n"
            "3,level,pore1,2,0,1\n"
            "4,level,pore1,2,0,2\n"
            "5,level,pore1,2,0,3\n");
  EXPECT_EQ(block(set.figures[0].data, 4), "x,mean,lo,hi\n0.9,0.97,0.96,0.98\n");
  EXPECT_EQ(set.figures[1].name, "fig_study_tornado_apple");
  EXPECT_EQ(block(set.figures[1].data, 1), "panel,output,bars,limit\n1,A/A0,2,0.6\n2,P/P0,0,1\n");
  EXPECT_EQ(block(set.figures[1].data, 2), "label,elasticity\nk_wc (pore1),-0.5\nk_d (pore1),0.2\n");
  EXPECT_EQ(block(set.figures[1].data, 3), "label,elasticity\nNaN,NaN\n");
}

// The accuracy study's figures: the Pareto front by wall time, errors a log
// axis can draw (|e|; zero is NaN), the reference left out of convergence.
TEST(ReportData, AccuracyFiguresSortAndDropTheReference) {
  using drycell::accuracy::CostPoint;
  const std::vector<CostPoint> pts = {
      {"cell", "resolution", 6, 1e-8, 2e7, 9.0, -0.01, 0.02, 0.03, 0.001, false, true},
      {"cell", "resolution", 4, 2e-8, 2e7, 2.0, 0.05, 0.04, 0.06, 0.002, false, true},
      {"cell", "dt", 6, 5e-9, 2e7, 20.0, 0.011, 0.02, 0.03, 0.001, false, false},
      {"cell", "resolution", 8, 8e-9, 2e7, 40.0, 0, 0, 0, 0, true, false},
  };
  std::vector<bool> drawable;
  const auto figs = drycell::accuracy::accuracy_figures(pts, drawable);
  ASSERT_EQ(figs.size(), 2u);
  EXPECT_EQ(drawable, (std::vector<bool>{true, true}));
  EXPECT_EQ(block(figs[0].data, 0),
            "block,kind,title,style,mark,panel\n1,pareto,cell Pareto,1,0,0\n2,dominated,cell dominated,1,0,0\n"
            "3,labels,-,0,0,0\n");
  EXPECT_EQ(block(figs[0].data, 1), "wall_time_s,error_A,error_P,label\n2,0.05,0.04,4 dt=2e-08 K=2e+07\n"
                                    "9,0.01,0.02,6 dt=1e-08 K=2e+07\n");
  EXPECT_NE(block(figs[0].data, 2).find("\n40,NaN,NaN,8 dt=8e-09 K=2e+07\n"), std::string::npos) << figs[0].data;
  EXPECT_EQ(block(figs[1].data, 1),
            "resolution,error_A,error_area_um2,error_pressure\n4,0.05,0.06,0.002\n6,0.01,0.03,0.001\n");
}
