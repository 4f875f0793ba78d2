#include "report_data.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iomanip>
#include <sstream>
#include <sys/wait.h>

#include "io/atomic_file.hpp"
#include "validation/settling.hpp"
#include "io/provenance.hpp"
#include "validation/head_revision.hpp"
#include "io/run_folder.hpp"
#include "figures/report_figures.hpp"
#include "calibration_table.hpp"
#include "readings.hpp"
#include "report_pages.hpp"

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

// runs.csv's columns and rows as text: the file and the appendix page show the same cells.
std::vector<std::string> runs_header() {
  return {"case", "particles", "cells", "states", "steps", "wall_time_s", "reused"};
}
std::vector<std::vector<std::string>> runs_rows(const std::vector<CaseRun>& runs) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& r : runs) {
    std::ostringstream wall;
    wall << std::setprecision(6) << r.wall_time();
    rows.push_back({r.name, std::to_string(r.states.empty() ? 0 : r.states.front().particles),
                    std::to_string(r.states.empty() ? 0 : r.states.front().cells),
                    std::to_string(r.states.size()) + "/" + std::to_string(r.expected_states),
                    std::to_string(r.steps()), wall.str(), r.reused ? "1" : "0"});
  }
  return rows;
}

std::string csv_line(const std::vector<std::string>& cells) {
  std::string o;
  for (const auto& c : cells) o += (o.empty() ? "" : ",") + c;
  return o + "\n";
}

std::string runs_csv(const std::vector<CaseRun>& runs) {
  std::string o = csv_line(runs_header());
  for (const auto& r : runs_rows(runs)) o += csv_line(r);
  return o;
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  return date;
}

// The checkout (checks, figures) and, if older, the drycell code's own revision.
std::string made_by() {
  const std::string head = head_revision(), code = git_revision();
  if (head.rfind(code, 0) == 0) return "git revision " + head;
  return "git revision " + head + " (the drycell program's code: " + code + ")";
}

// Page 1's line about the runs.
std::string runs_line(const std::vector<CaseRun>& runs) {
  double wall = 0;
  int reused = 0;
  for (const auto& r : runs) wall += r.wall_time(), reused += r.reused ? 1 : 0;
  char t[160];
  std::snprintf(t, sizeof t, "Runs: %zu cases, %d reused from earlier runs, total wall time %.0f s (%.2f h).",
                runs.size(), reused, wall, wall / 3600);
  return t;
}

std::string summary_md(const std::vector<CaseRun>& runs, const std::vector<CheckResult>& cs, const ReportOptions& opt,
                       const std::vector<std::pair<CaseRun, std::string>>& stability, const CalibrationTable& cal) {
  std::ostringstream o;
  int pass = 0, fail = 0, inc = 0, na = 0, req_fail = 0;
  for (const auto& c : cs) {
    if (c.verdict == Verdict::Pass) ++pass;
    else if (c.verdict == Verdict::Fail) ++fail, req_fail += c.required ? 1 : 0;
    else if (c.verdict == Verdict::Inconclusive) ++inc;
    else ++na;
  }
  o << "# DryCell validation: profile `" << opt.profile << "`\n\n" << opt.description << "\n\n";
  o << "Made " << utc_now() << " by " << made_by() << " in " << std::fixed << std::setprecision(0)
    << opt.wall_time << " s. Figures: `validation.pdf` and the PNGs beside this file.\n\n";
  o << "**Verdict: " << (req_fail ? "FAIL" : "PASS") << "** - " << pass << " PASS, " << fail << " FAIL (" << req_fail
    << " of them required), " << inc << " INCONCLUSIVE (a difference within the runs' own noise), " << na
    << " NOT APPLICABLE. Required groups fail the profile; the others\n"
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
  o << "\n## Stability map\n\nLowest X/X0 each tissue sweep reached with equilibrium and no instability, in order "
       "(the paper's tissues: 0.3). Rows from other profiles' run folders on this machine are marked with their "
       "profile.\n\n| case | resolution | from profile | lowest listed | lowest reached | first failure |\n"
       "|---|---|---|---|---|---|\n";
  o << std::setprecision(2);
  for (const auto& [r, src] : stability) {
    const Reach a = reach_of(r);
    o << "| " << r.name << " | " << r.resolution << " | " << src << " | " << a.lowest_listed << " | " << a.lowest_ok
      << " | " << (std::isnan(a.first_fail) ? std::string("none") : std::to_string(a.first_fail).substr(0, 4) + " (" + clean(a.why) + ")")
      << " |\n";
  }
  o << settling_md(runs);
  o << readings_md(runs, opt.ref ? *opt.ref : Reference{}, opt.judged_reading);
  if (!opt.accuracy_md.empty()) o << "\n" << opt.accuracy_md;
  o << calibration_md(cal);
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

std::string checks_csv(const std::vector<CheckResult>& cs) {
  std::ostringstream o;
  o << "id,group,check,subject,verdict,measured,expected,tolerance,required,reason\n";
  for (const auto& c : cs)
    o << c.id << "," << c.group << "," << clean(c.check) << "," << clean(c.subject) << "," << c.verdict << ","
      << clean(c.measured) << "," << clean(c.expected) << "," << clean(c.tolerance) << "," << (c.required ? 1 : 0)
      << "," << clean(c.reason) << "\n";
  return o.str();
}

namespace {

int rank(Verdict v) {  // the worse verdict wins a cell of the matrix
  switch (v.kind()) {
    case Verdict::Fail: return 3;
    case Verdict::Inconclusive: return 2;
    case Verdict::Pass: return 1;
    default: return 0;
  }
}

std::string cut(std::string t, std::size_t n) {
  t = clean(t);
  return t.size() <= n ? t : t.substr(0, n - 3) + "...";
}

// The verdict by check group, groups in check order.
std::vector<GroupVerdict> group_verdicts(const std::vector<CheckResult>& cs) {
  std::vector<GroupVerdict> gs;
  for (const auto& c : cs) {
    auto it = std::find_if(gs.begin(), gs.end(), [&](const GroupVerdict& g) { return g.group == c.group; });
    if (it == gs.end()) {
      gs.emplace_back().group = c.group;
      it = gs.end() - 1;
    }
    it->required = it->required || c.required;
    ++it->checks;
    switch (c.verdict.kind()) {
      case Verdict::Pass: ++it->pass; break;
      case Verdict::Fail: ++it->fail; break;
      case Verdict::Inconclusive: ++it->inconclusive; break;
      default: ++it->not_applicable;
    }
  }
  for (auto& g : gs)
    g.verdict = g.fail ? "FAIL" : g.inconclusive ? "INCONCLUSIVE" : g.pass ? "PASS" : "NOT APPLICABLE";
  return gs;
}

}  // namespace

std::string group_verdicts_csv(const std::vector<CheckResult>& cs) {
  std::ostringstream o;
  o << "group,required,checks,pass,fail,inconclusive,not_applicable,verdict\n";
  for (const auto& g : group_verdicts(cs))
    o << g.group << "," << (g.required ? 1 : 0) << "," << g.checks << "," << g.pass << "," << g.fail << ","
      << g.inconclusive << "," << g.not_applicable << "," << g.verdict << "\n";
  return o.str();
}

std::string verdict_matrix_csv(const std::vector<CheckResult>& cs) {
  // (case, group) -> worst verdict, cases and groups in order of first appearance.
  std::vector<std::pair<std::pair<std::string, std::string>, Verdict>> cells;
  for (const auto& c : cs) {
    const std::string k = c.case_name.empty() ? "(literature_and_claims)" : c.case_name;
    auto it = std::find_if(cells.begin(), cells.end(),
                           [&](const auto& e) { return e.first.first == k && e.first.second == c.group; });
    if (it == cells.end()) cells.push_back({{k, c.group}, c.verdict});
    else if (rank(c.verdict) > rank(it->second)) it->second = c.verdict;
  }
  std::ostringstream o;
  o << "case,group,verdict\n";
  for (const auto& [k, v] : cells) o << clean(k.first) << "," << clean(k.second) << "," << v << "\n";
  return o.str();
}

std::string findings_txt(const std::vector<CaseRun>& runs, const std::vector<CheckResult>& cs, const Reference& ref) {
  std::ostringstream o;
  int n[4] = {0, 0, 0, 0}, req = 0, req_fail = 0;
  for (const auto& c : cs) {
    ++n[c.verdict.kind()];
    if (c.required) ++req, req_fail += c.verdict == Verdict::Fail ? 1 : 0;
  }
  o << "Verdict: " << (req_fail ? "FAIL" : "PASS") << ". " << cs.size() << " checks: " << n[Verdict::Pass]
    << " PASS, " << n[Verdict::Fail] << " FAIL, " << n[Verdict::Inconclusive] << " INCONCLUSIVE, "
    << n[Verdict::NotApplicable] << " NOT APPLICABLE; " << req_fail << " of the " << req
    << " required (health) checks fail.\n";
  std::string failed;
  for (const auto& c : cs)
    if (c.required && c.verdict == Verdict::Fail) failed += (failed.empty() ? "" : "; ") + c.id + " " + c.subject;
  if (!failed.empty()) o << "Required checks that fail: " << cut(failed, 400) << ".\n";
  // The other groups that do not fail the profile (literature, the judged
  // reading's moisture and fluid order): one sentence each, naming what fails.
  std::vector<std::string> groups;
  for (const auto& c : cs)
    if (!c.required && c.group != "claim" && c.group.find("_other_reading") == std::string::npos &&
        std::find(groups.begin(), groups.end(), c.group) == groups.end())
      groups.push_back(c.group);
  // Checks that do not pass, one entry per check text with its subjects.
  auto not_passing = [](std::vector<std::pair<std::string, std::string>>& list, const CheckResult& c) {
    const std::string what = clean(c.check) + " (expected " + clean(c.expected) + ")";
    auto it = std::find_if(list.begin(), list.end(), [&](const auto& e) { return e.first == what; });
    if (it == list.end()) list.push_back({what, clean(c.subject)});
    else it->second += "; " + clean(c.subject);
  };
  auto joined = [](const std::vector<std::pair<std::string, std::string>>& list) {
    std::string t;
    for (const auto& [what, subjects] : list) t += (t.empty() ? "" : "; ") + what + ": " + subjects;
    return t;
  };
  for (const auto& g : groups) {
    int judged = 0, agree = 0, na = 0;
    std::vector<std::pair<std::string, std::string>> off;
    for (const auto& c : cs) {
      if (c.group != g || c.required) continue;
      if (c.verdict == Verdict::NotApplicable) { ++na; continue; }
      ++judged;
      if (c.verdict == Verdict::Pass) ++agree;
      else not_passing(off, c);
    }
    if (judged == 0) o << g << " (not required): no check could be judged";
    else o << g << " (not required): " << agree << " of " << judged << " judged checks pass";
    if (na) o << " (" << na << " not applicable)";
    if (!off.empty()) o << "; not passing: " << cut(joined(off), 320);
    o << ".\n";
  }
  // The paper's claims: one sentence each, with the numbers; the untested ones together.
  std::vector<std::string> untested;
  for (const auto& c : cs) {
    if (c.group != "claim") continue;
    if (c.verdict == Verdict::NotApplicable) {
      if (std::find(untested.begin(), untested.end(), clean(c.check)) == untested.end()) untested.push_back(clean(c.check));
      continue;
    }
    const char* how = c.verdict == Verdict::Pass ? "Reproduces the paper"
                      : c.verdict == Verdict::Fail ? "Does not reproduce the paper" : "Undecided (within the runs' noise)";
    o << how << ": " << clean(c.check) << " (" << clean(c.subject) << "; expected " << clean(c.expected)
      << "): " << cut(c.measured, 200) << ".\n";
  }
  if (!untested.empty()) {
    std::string t;
    for (const auto& u : untested) t += (t.empty() ? "" : "; ") + u;
    o << "Claims not tested (no cases for them in this run set): " << cut(t, 400) << ".\n";
  }
  o << "Drying readings: " << readings_finding(runs, ref) << "\n";
  return o.str();
}

namespace {

PagesInput pages_input(const std::vector<CaseRun>& runs, const std::vector<CheckResult>& checks,
                       const ReportOptions& opt, const FigureSet& figures, const std::string& findings,
                       const CalibrationTable& cal) {
  PagesInput in;
  in.root = opt.root, in.out_dir = opt.out_dir, in.data_dir = opt.out_dir + "/data";
  in.profile = opt.profile, in.description = opt.description, in.runs_line = runs_line(runs);
  in.made = utc_now() + " by " + made_by();
  in.groups = group_verdicts(checks);
  std::istringstream f(findings);
  for (std::string l; std::getline(f, l);) in.findings.push_back(l);
  in.checks = checks;
  in.runs_header = runs_header(), in.runs_rows = runs_rows(runs);
  in.figures = figures.figures, in.skipped = figures.skipped;
  in.calibration_header = calibration_header(), in.calibration_rows = calibration_text_rows(cal);
  for (const auto& u : cal.unreadable) in.calibration_notes.push_back("Not shown (could not be read): " + u);
  in.calibration_notes.push_back(calibration_note(cal));
  return in;
}

}  // namespace

void write_report_data(const std::vector<CaseRun>& runs, const std::vector<CheckResult>& checks,
                       const ReportOptions& opt) {
  const std::string data = opt.out_dir + "/data";
  fs::create_directories(data);
  const Reference none;
  const Reference& ref = opt.ref ? *opt.ref : none;
  const auto stability = stability_runs(runs, opt.root, opt.profile, opt.drycell);
  const CalibrationTable cal = read_calibration_studies(opt.root);
  atomic_write(data + "/sweeps.csv", sweeps_csv(runs));
  atomic_write(data + "/calibration.csv", calibration_csv(cal));
  atomic_write(data + "/checks.csv", checks_csv(checks));
  atomic_write(data + "/runs.csv", runs_csv(runs));
  atomic_write(data + "/group_verdicts.csv", group_verdicts_csv(checks));
  const std::string findings = findings_txt(runs, checks, ref);
  atomic_write(data + "/findings.txt", findings);
  // The figures: one data file each and their list; then the text pages and
  // the PDF's page list (pages.csv), the only list make_report.sh reads.
  const FigureSet figures = report_figures(runs, verdict_matrix_csv(checks), ref, stability, opt.extra_figures);
  write_figures(data, figures);
  write_pages(data, report_pages(pages_input(runs, checks, opt, figures, findings, cal)));
  atomic_write(opt.out_dir + "/summary.md", summary_md(runs, checks, opt, stability, cal));
}

int make_figures(const ReportOptions& opt) {
  const std::string cmd = "bash '" + opt.root + "/reports/make_report.sh' '" + opt.out_dir + "/data' '" + opt.out_dir + "'";
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128;
}

}  // namespace drycell::validation
