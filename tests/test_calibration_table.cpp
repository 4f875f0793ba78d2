// The report's calibration table (issue 13 point 6): the sensitivity.csv of
// each calibration study run on the machine, with its runs' revision; other
// studies ignored; a malformed file named in the report, never fatal.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "helpers.hpp"
#include "validation/calibration_table.hpp"

using namespace drycell::validation;
namespace fs = std::filesystem;

namespace {

const char* kHeader = "material,level,parameter,output,base_value,low_value,high_value,y_base,y_low,y_high,elasticity,method,layouts\n";

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

}  // namespace

TEST(CalibrationTable, ReadsTheCalibrationStudiesOfThisMachine) {
  const fs::path root = drycell::test::fresh_temp_dir("drycell_calibration_table");
  const fs::path study = root / "runs" / "studies" / "calibration_cells";
  write(study / "report" / "sensitivity.csv",
        std::string(kHeader) +
            "apple,base,lj_calibration,A/A0,100,50,200,0.3402,0.3451,0.3320,-0.03,central,1\n"
            "grape,base,fluid_wall_gap,A/A0,1,0.8,,0.3254,0.3300,,0.1,one-sided,1\n");
  write(study / "runs" / "apple_base_L00_k8" / "state_1.00" / "summary.json", "{\"git_revision\": \"90dc991abcdef0123\"}");
  // Not a calibration study: not in the table.
  write(root / "runs" / "studies" / "porosity" / "report" / "sensitivity.csv",
        std::string(kHeader) + "apple,dense,k_wc,A/A0,1,0.8,1.2,0.5,0.4,0.6,1,central,1\n");
  const CalibrationTable t = read_calibration_studies(root.string());
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_TRUE(t.unreadable.empty());
  EXPECT_EQ(t.rows[0].study, "calibration_cells");
  EXPECT_EQ(t.rows[0].revision, "90dc991abcdef0123");
  EXPECT_EQ(t.rows[0].parameter, "lj_calibration");
  EXPECT_DOUBLE_EQ(t.rows[0].y_high, 0.3320);
  EXPECT_TRUE(std::isnan(t.rows[1].high_value));  // varied to one side only
  const std::string md = calibration_md(t);
  EXPECT_NE(md.find("| calibration_cells @90dc991abcde | apple | base | lj_calibration | A/A0 | 50 / 100 / 200 | 0.3402 | "
                    "0.3451 (+0.0049) | 0.3320 (-0.0082) |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| 0.8 / 1 / - | 0.3254 | 0.3300 (+0.0046) | - |"), std::string::npos) << md;
  EXPECT_EQ(md.find("k_wc"), std::string::npos) << md;
  EXPECT_NE(calibration_csv(t).find("calibration_cells,90dc991abcdef0123,grape,base,fluid_wall_gap,A/A0,1,0.8,nan"),
            std::string::npos)
      << calibration_csv(t);
}

TEST(CalibrationTable, AMalformedStudyIsNamedNotFatal) {
  const fs::path root = drycell::test::fresh_temp_dir("drycell_calibration_table_bad");
  const fs::path bad = root / "runs" / "studies" / "calibration_tissues" / "report" / "sensitivity.csv";
  write(bad, std::string(kHeader) + "apple,dense,lj_calibration,A/A0,100,50,200,oops,0.4,0.5,1,central,1\n");
  write(root / "runs" / "studies" / "calibration_cells" / "report" / "sensitivity.csv",
        std::string(kHeader) + "apple,base,k_wc,P/P0,40000,32000,48000,0.8692,0.8737,0.8659,-0.1,central,1\n");
  const CalibrationTable t = read_calibration_studies(root.string());
  ASSERT_EQ(t.rows.size(), 1u);  // the good study is still shown
  ASSERT_EQ(t.unreadable.size(), 1u);
  EXPECT_NE(t.unreadable[0].find(bad.string()), std::string::npos) << t.unreadable[0];
  EXPECT_NE(t.unreadable[0].find("y_base"), std::string::npos) << t.unreadable[0];
  EXPECT_NE(calibration_md(t).find("Not shown (could not be read): " + bad.string()), std::string::npos);
}

TEST(CalibrationTable, WithoutAStudyTheReportSaysSo) {
  const fs::path root = drycell::test::fresh_temp_dir("drycell_calibration_table_none");
  const CalibrationTable t = read_calibration_studies(root.string());
  EXPECT_TRUE(t.rows.empty());
  EXPECT_NE(calibration_md(t).find("No calibration study has been run on this machine."), std::string::npos);
}
