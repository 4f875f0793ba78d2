// The run folder's CSV schemas (io/run_tables.hpp): declared once, in handle
// order, with the names the run folders have always had; what the writer
// writes the reader reads back through the same table.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <set>
#include <sstream>

#include "helpers.hpp"
#include "io/run_tables.hpp"

namespace drycell {
namespace {

template <class Table>
std::set<std::string> names(const Table& t) {
  std::set<std::string> n;
  for (const auto& c : t) n.insert(c.name);
  return n;
}

TEST(RunTables, ColumnsAreInHandleOrderWithUniqueNames) {
  // The accessors throw std::logic_error for a table out of handle order.
  ASSERT_NO_THROW(sweep_columns());
  ASSERT_NO_THROW(cell_columns());
  ASSERT_NO_THROW(series_columns());
  EXPECT_EQ(names(sweep_columns()).size(), sweep_columns().size());
  EXPECT_EQ(names(cell_columns()).size(), cell_columns().size());
  EXPECT_EQ(names(series_columns()).size(), series_columns().size());
}

// The headers run folders, the validation and the report scripts know.
TEST(RunTables, HeadersAreThoseOfExistingRunFolders) {
  EXPECT_EQ(csv_header(sweep_columns()),
            "x_over_x0_nominal,x_over_x0_measured,A_over_A0,D_over_D0,P_over_P0,R_over_R0,EL_over_EL0,C_over_C0,"
            "interior_A_over_A0,interior_D_over_D0,interior_P_over_P0,interior_R_over_R0,interior_EL_over_EL0,"
            "interior_C_over_C0,porosity,porosity_over_porosity0,pore_A_over_A0,tissue_A_over_A0,mass_balance_error,"
            "mean_pressure_Pa,pressure_residual,consistency_interior,consistency_all,steps,simulated_time_s,"
            "wall_time_s,equilibrium,stop_reason,particles,cells,diagnostic\n");
  EXPECT_EQ(csv_header(cell_columns()),
            "cell,slot,on_boundary,A_m2,P_m,D_m,R,major_m,minor_m,EL,C,A_over_A0,P_over_P0,D_over_D0,R_over_R0,"
            "EL_over_EL0,C_over_C0,pressure_Pa,fluid_mass_kg,x_over_x0_measured,Z_m,consistency_interior_mean,"
            "consistency_interior_min,consistency_interior_max,consistency_all_mean,consistency_all_min,"
            "consistency_all_max,n_interior,fluid_fill,nearest_neighbour_ratio,fluid_mass_spread,h_over_spacing,"
            "turgor_pressure_Pa,consistency_interior_sd\n");
  // An unstable state's row has every measured column NaN: the 22 between
  // the nominal X/X0 and the run columns.
  int measured = 0;
  for (const auto& c : sweep_columns()) measured += c.measured ? 1 : 0;
  EXPECT_EQ(measured, 22);
  EXPECT_FALSE(sweep_columns().front().measured);
}

// A sweep row written by the table and read back by name through it, the
// unstable row included.
TEST(RunTables, ReaderReadsWhatTheWriterWrote) {
  State s = test::make_state(test::apple(), 6, {1});
  StateRecord ok, bad;
  ok.result.x_nominal = 1.0, ok.all.A = 0.123456789012, ok.interior.C = 0.5, ok.result.steps = 1234;
  ok.result.equilibrium = true, ok.result.stop_reason = "equilibrium";
  bad.result.x_nominal = 0.6, bad.all.A = 0.7, bad.result.diag.unstable = true, bad.result.stop_reason = "unstable";
  bad.result.diag.message = "fluid_escape at step 5, cell 0";
  std::ostringstream o;
  o << std::setprecision(9) << csv_header(sweep_columns());
  write_csv_row(o, sweep_columns(), SweepRowData{ok, s, {}});
  write_csv_row(o, sweep_columns(), SweepRowData{bad, s, {}}, true);
  const auto path = drycell::test::temp_path("drycell_run_tables.csv");
  std::ofstream(path) << o.str();
  const CsvTable t(path.string(), sweep_columns());
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.text(0, SweepCol::A), "0.123456789");
  EXPECT_EQ(t.number(0, SweepCol::iC), 0.5);
  EXPECT_EQ(t.text(0, SweepCol::steps), "1234");
  EXPECT_EQ(t.text(0, SweepCol::equilibrium), "1");
  EXPECT_EQ(t.text(0, SweepCol::particles), std::to_string(s.p.size()));
  EXPECT_EQ(t.number(1, SweepCol::x_nominal), 0.6);
  EXPECT_TRUE(std::isnan(t.number(1, SweepCol::A))) << "an unstable state's measurements are NaN";
  EXPECT_EQ(t.text(1, SweepCol::diagnostic), "fluid_escape at step 5; cell 0");
  std::filesystem::remove(path);
}

TEST(RunTables, ReaderNamesAMissingColumn) {
  const auto path = drycell::test::temp_path("drycell_run_tables_short.csv");
  std::ofstream(path) << "x_over_x0_nominal,A_over_A0\n1,1\n";
  try {
    const CsvTable t(path.string(), sweep_columns());
    FAIL() << "a sweep.csv without its columns must be refused";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no column x_over_x0_measured"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace drycell
