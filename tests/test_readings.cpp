// The report's side-by-side of the two drying readings (validation/readings.cpp):
// which series it finds, what its sentence says from the numbers.
#include <gtest/gtest.h>

#include <cmath>

#include "helpers.hpp"
#include "validation/readings.hpp"

using namespace drycell::validation;

namespace {

StateRow state(double nominal, double measured, double A, double consistency) {
  StateRow r;
  r.x_nominal = nominal, r.x_measured = measured, r.A = A, r.P = std::sqrt(A);
  r.consistency = consistency;
  r.equilibrium = true;
  return r;
}

CaseRun cell(const std::string& name, const std::string& reading, std::vector<StateRow> states) {
  CaseRun c;
  c.name = name, c.material = "apple", c.scene = "single_cell", c.reading = reading;
  c.states = std::move(states);
  return c;
}

std::vector<CaseRun> two_readings(double dry_consistency) {
  return {cell("apple_x03_quick", "turgor_controlled", {state(1, 1, 1, 0.001), state(0.3, 0.743, 0.55, 0.004)}),
          cell("apple_prescribed_quick", "prescribed_moisture",
               {state(1, 1, 1, 0.001), state(0.6, 0.6, 0.65, 0.02), state(0.3, 0.30004, 0.38, dry_consistency)})};
}

}  // namespace

TEST(Readings, BothSeriesOnMeasuredMoisture) {
  const auto s = reading_series(two_readings(0.12));
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].reading, "turgor_controlled");
  ASSERT_NE(s[0].driest(), nullptr);
  EXPECT_DOUBLE_EQ(s[0].driest()->x_measured, 0.743);
  EXPECT_NEAR(s[0].worst_moisture, 0.443, 1e-12);
  EXPECT_DOUBLE_EQ(s[1].driest()->x_measured, 0.30004);
  const std::string data = readings_data(two_readings(0.12), Reference{});
  // Ten blocks (two materials x five series); the grape ones hold one NaN row.
  size_t blocks = 0;
  for (size_t at = 0; (at = data.find("x_measured,A_over_A0", at)) != std::string::npos; ++at) ++blocks;
  EXPECT_EQ(blocks, 10u);
  EXPECT_NE(data.find("x,0.743,0.55"), std::string::npos) << data;
}

// The sentence reports the consistency of the prescribed states as it is:
// past 3 % it says from which moisture on; within 3 % it says so.
TEST(Readings, SentenceFollowsTheNumbers) {
  const std::string bad = readings_md(two_readings(0.12), Reference{}, "turgor_controlled");
  EXPECT_NE(bad.find("exceeds the paper's 3 % from measured X/X0 0.30"), std::string::npos) << bad;
  EXPECT_NE(bad.find("holds measured X/X0 0.743"), std::string::npos) << bad;
  const std::string good = readings_md(two_readings(0.01), Reference{}, "turgor_controlled");
  EXPECT_NE(good.find("within the paper's 3 % at every state"), std::string::npos) << good;
  EXPECT_EQ(good.find("exceeds"), std::string::npos) << good;
  // A state whose consistency could not be measured is not "within" it.
  const std::string unmeasured = readings_md(two_readings(NAN), Reference{}, "turgor_controlled");
  EXPECT_EQ(unmeasured.find("at every state"), std::string::npos) << unmeasured;
  EXPECT_NE(unmeasured.find("in 1 state(s) it could not be"), std::string::npos) << unmeasured;
}
