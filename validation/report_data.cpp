#include "report_data.hpp"

#include <cmath>
#include <ctime>
#include <filesystem>
#include <iomanip>
#include <sstream>
#include <sys/wait.h>

#include "io/atomic_file.hpp"
#include "io/case_runner.hpp"

namespace drycell::validation {
namespace fs = std::filesystem;

namespace {

std::string clean(std::string t) {
  for (char& c : t)
    if (c == ',' || c == '\n' || c == '|') c = ';';
  return t;
}

std::string sweeps_csv(const std::vector<CaseRun>& runs) {
  std::ostringstream o;
  o << std::setprecision(8);
  o << "case,material,scene,variant,resolution,x_nominal,x_measured,A,D,P,R,EL,C,iA,iD,iP,iR,iEL,iC,porosity,"
       "porosity_norm,pore_A_norm,tissue_A_norm,pressure_Pa,consistency,steps,wall_time_s,equilibrium\n";
  for (const auto& r : runs)
    for (const auto& s : r.states)
      o << r.name << "," << r.material << "," << r.scene << "," << r.variant << "," << r.resolution << ","
        << s.x_nominal << "," << s.x_measured << "," << s.A << "," << s.D << "," << s.P << "," << s.R << "," << s.EL
        << "," << s.C << "," << s.iA << "," << s.iD << "," << s.iP << "," << s.iR << "," << s.iEL << "," << s.iC
        << "," << s.porosity << "," << s.porosity_norm << "," << s.pore_A_norm << "," << s.tissue_A_norm << ","
        << s.pressure << "," << s.consistency << "," << s.steps << "," << s.wall_time << ","
        << (s.equilibrium ? 1 : 0) << "\n";
  return o.str();
}

std::string checks_csv(const std::vector<CheckResult>& cs) {
  std::ostringstream o;
  o << "id,group,check,subject,verdict,measured,expected,tolerance,required,reason\n";
  for (const auto& c : cs)
    o << c.id << "," << c.group << "," << clean(c.check) << "," << clean(c.subject) << "," << c.verdict << ","
      << clean(c.measured) << "," << clean(c.expected) << "," << clean(c.tolerance) << "," << (c.required ? 1 : 0)
      << "," << clean(c.reason) << "\n";
  return o.str();
}

std::string runs_csv(const std::vector<CaseRun>& runs) {
  std::ostringstream o;
  o << std::setprecision(6);
  o << "case,particles,cells,states,steps,wall_time_s,reused\n";
  for (const auto& r : runs)
    o << r.name << "," << (r.states.empty() ? 0 : r.states.front().particles) << ","
      << (r.states.empty() ? 0 : r.states.front().cells) << "," << r.states.size() << "/" << r.expected_states << ","
      << r.steps() << "," << r.wall_time() << "," << (r.reused ? 1 : 0) << "\n";
  return o.str();
}

std::string pictures_csv(const std::vector<CaseRun>& runs) {
  std::ostringstream o;
  o << "case,material,variant,x_nominal,xyz\n";
  for (const auto& r : runs) {
    if (r.scene != "tissue") continue;
    for (const auto& s : r.states) {
      const std::string xyz = r.folder + "/" + state_dir_name(s.x_nominal) + "/final.xyz";
      if (fs::exists(xyz))
        o << r.name << "," << r.material << "," << r.variant << "," << std::fixed << std::setprecision(2) << s.x_nominal
          << "," << fs::absolute(xyz).string() << "\n";
    }
  }
  return o.str();
}

std::string summary_md(const std::vector<CaseRun>& runs, const std::vector<CheckResult>& cs, const ReportOptions& opt) {
  std::ostringstream o;
  int pass = 0, fail = 0, na = 0, req_fail = 0;
  for (const auto& c : cs) {
    if (c.verdict == "PASS") ++pass;
    else if (c.verdict == "FAIL") ++fail, req_fail += c.required ? 1 : 0;
    else ++na;
  }
  std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  o << "# DryCell validation: profile `" << opt.profile << "`\n\n" << opt.description << "\n\n";
  o << "Made " << date << " by git revision " << git_revision() << " in " << std::fixed << std::setprecision(0)
    << opt.wall_time << " s. Figures: `validation.pdf` and the PNGs beside this file.\n\n";
  o << "**Verdict: " << (req_fail ? "FAIL" : "PASS") << "** - " << pass << " PASS, " << fail << " FAIL (" << req_fail
    << " of them required), " << na << " NOT APPLICABLE. Required groups fail the profile; the others\n"
    << "(literature and the paper's claims) are findings about the model, reported with their numbers.\n\n";
  o << "| id | check | subject | verdict | measured | expected | tolerance | required |\n|---|---|---|---|---|---|---|---|\n";
  for (const auto& c : cs)
    o << "| " << c.id << " | " << clean(c.check) << " | " << clean(c.subject) << " | " << c.verdict << " | "
      << clean(c.measured) << " | " << clean(c.expected) << " | " << clean(c.tolerance) << " | "
      << (c.required ? "yes" : "no") << " |\n";
  o << "\n## Runs\n\n| case | particles | states | steps | wall time (s) | reused |\n|---|---|---|---|---|---|\n";
  for (const auto& r : runs)
    o << "| " << r.name << " | " << (r.states.empty() ? 0 : r.states.front().particles) << " | " << r.states.size()
      << "/" << r.expected_states << " | " << r.steps() << " | " << std::setprecision(1) << r.wall_time() << " | "
      << (r.reused ? "yes" : "no") << " |\n";
  o << "\n## Why each tolerance\n\n";
  std::string last;
  for (const auto& c : cs)
    if (c.group != last) {
      last = c.group;
      o << "- **" << c.group << "**: " << clean(c.reason) << "\n";
    }
  return o.str();
}

}  // namespace

void write_report_data(const std::vector<CaseRun>& runs, const std::vector<CheckResult>& checks,
                       const ReportOptions& opt) {
  const std::string data = opt.out_dir + "/data";
  fs::create_directories(data);
  atomic_write(data + "/sweeps.csv", sweeps_csv(runs));
  atomic_write(data + "/checks.csv", checks_csv(checks));
  atomic_write(data + "/runs.csv", runs_csv(runs));
  atomic_write(data + "/pictures.csv", pictures_csv(runs));
  atomic_write(data + "/profile.txt", opt.profile + "\n" + opt.description + "\n");
  fs::copy_file(opt.root + "/reference_data/literature_points.csv", data + "/literature_points.csv",
                fs::copy_options::overwrite_existing);
  fs::copy_file(opt.root + "/reference_data/literature_trends.csv", data + "/literature_trends.csv",
                fs::copy_options::overwrite_existing);
  atomic_write(opt.out_dir + "/summary.md", summary_md(runs, checks, opt));
}

int make_figures(const ReportOptions& opt) {
  const std::string cmd = "bash '" + opt.root + "/reports/make_report.sh' '" + opt.out_dir + "/data' '" + opt.out_dir + "'";
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128;
}

}  // namespace drycell::validation
