// Where a dried state's steps go (validation/settling.cpp): the step from
// which the mean area stays within a tolerance of its end value.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "helpers.hpp"
#include "io/run_folder.hpp"
#include "io/run_tables.hpp"
#include "validation/settling.hpp"

using namespace drycell::validation;
namespace fs = std::filesystem;

namespace {

// An area relaxing as 0.8 + 0.1 exp(-step / 10,000), sampled every 1,000 steps to `end`.
void relaxing(long end, std::vector<long>& steps, std::vector<double>& A) {
  for (long s = 0; s <= end; s += 1000) steps.push_back(s), A.push_back(0.8 + 0.1 * std::exp(-double(s) / 1e4));
}

}  // namespace

TEST(Settling, AnExponentialSettlesWhereItsTailDropsBelowEachTolerance) {
  std::vector<long> steps;
  std::vector<double> A;
  relaxing(200000, steps, A);
  SettlingRow r;
  settle_steps(steps, A, r);
  EXPECT_EQ(r.steps, 200000);
  // 0.1 exp(-s/1e4) - its end value <= tol: s >= 1e4 ln(0.1 / tol), rounded up to a sample.
  EXPECT_EQ(r.within[0], 24000);  // 1e-2: 23,026
  EXPECT_EQ(r.within[1], 47000);  // 1e-3: 46,052
  EXPECT_EQ(r.within[2], 70000);  // 1e-4: 69,078
}

TEST(Settling, ALateExcursionMovesTheSettledStepPastIt) {
  std::vector<long> steps;
  std::vector<double> A;
  relaxing(200000, steps, A);
  A[150] += 5e-3;  // step 150,000: out of 1e-3, inside 1e-2
  SettlingRow r;
  settle_steps(steps, A, r);
  EXPECT_EQ(r.within[0], 24000);
  EXPECT_EQ(r.within[1], 151000);
  EXPECT_EQ(r.within[2], 151000);
}

TEST(Settling, ANonFiniteSampleIsNeverSettled) {
  std::vector<long> steps = {0, 1000, 2000};
  std::vector<double> A = {0.9, NAN, 0.9};
  SettlingRow r;
  settle_steps(steps, A, r);
  EXPECT_EQ(r.within[1], 2000);
  A = {0.9, 0.9, NAN};  // no end value: not settled at all
  settle_steps(steps, A, r);
  EXPECT_EQ(r.within[0], -1);
  EXPECT_EQ(r.within[1], -1);
}

// From a run folder: the fresh state's last area is the reference, the dried
// state's steps count from its first sample, and the summary table names it.
TEST(Settling, RowsFromARunFolder) {
  const fs::path dir = drycell::test::fresh_temp_dir("drycell_settling");
  auto write = [&](double x, long s0, double a0, double a1) {
    const fs::path sd = dir / drycell::state_folder_name(x);
    fs::create_directories(sd);
    std::ofstream o(sd / "timeseries.csv");
    o << drycell::csv_header(drycell::series_columns());
    const size_t n = drycell::series_columns().size();
    for (long k = 0; k <= 10; ++k) {
      // step, then mean_A (the 5th column), the rest 0.
      const double a = k < 5 ? a0 : a1;
      o << s0 + 1000 * k;
      for (size_t c = 1; c < n; ++c) o << "," << (c == 4 ? a : 0.0);
      o << "\n";
    }
  };
  write(1.0, 0, 2e-8, 2e-8);
  write(0.6, 10000, 1.4e-8, 1.3e-8);
  CaseRun run;
  run.name = "apple_dense_quick", run.material = "apple", run.scene = "tissue", run.folder = dir.string();
  run.reading = "prescribed_moisture";
  StateRow fresh, dried;
  fresh.x_nominal = 1.0, dried.x_nominal = 0.6, dried.equilibrium = true, dried.steps = 10050;
  run.states = {fresh, dried};
  const auto rows = settling_rows(run);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].steps, 10050);  // the state's own count, not its last sample's
  EXPECT_EQ(rows[0].within[1], 5000);  // the area stepped to its end value at the 6th sample
  EXPECT_NEAR(rows[0].final_A, 0.65, 1e-12);
  const std::string md = settling_md({run});
  EXPECT_NE(md.find("| apple_dense_quick | prescribed_moisture | 0.6 | 10050 | 5000 | 5000 | 5000 | 50.2 % | equilibrium |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("prescribed_moisture states at equilibrium, 50.2 % of 10050 steps"), std::string::npos) << md;
  const auto fig = settling_figure({run});
  ASSERT_TRUE(fig.has_value());
  EXPECT_NE(fig->data.find("10050,5000,0.6"), std::string::npos) << fig->data;
  // A state that did not reach equilibrium is listed, not counted or drawn.
  run.states[1].equilibrium = false;
  EXPECT_EQ(settling_md({run}).find("states at equilibrium"), std::string::npos);
  EXPECT_EQ(settling_figure({run})->data.find("10050,5000"), std::string::npos);
  fs::remove_all(dir);
}
