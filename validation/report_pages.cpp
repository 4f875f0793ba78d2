// What the report's text pages hold, and the page numbers of the contents.
#include "report_pages.hpp"

#include <cstdio>
#include <filesystem>

#include "figures/text_layout.hpp"
#include "io/atomic_file.hpp"

namespace drycell::validation {
namespace fs = std::filesystem;

namespace {

// Page 1 in the small font, to keep the findings on one page; the tables larger.
constexpr int kPageOneLines = 56, kTableLines = 44;

std::string colour_of(const std::string& verdict) {
  return verdict == "FAIL" ? "fail" : verdict == "PASS" ? "black" : "grey";
}

std::string trimmed_root(std::string root) {
  while (root.size() > 1 && root.back() == '/') root.pop_back();
  return root;
}

// Every path under the project inside a text, shown relative to it.
std::string relative_in(std::string text, const std::string& root) {
  const std::string prefix = trimmed_root(root) + "/";
  if (prefix.size() < 2) return text;
  for (std::size_t at; (at = text.find(prefix)) != std::string::npos;) text.erase(at, prefix.size());
  return text;
}

Block indented(Block b, int n) {
  for (auto& l : b)
    if (!l.text.empty()) l.text.insert(0, std::string(n, ' '));
  return b;
}

TextFlow verdict_page(const PagesInput& in) {
  TextFlow f;
  f.title = "DryCell validation report: profile " + in.profile;
  f.font = Font::Small;
  f.lines_per_page = kPageOneLines;
  const int w = line_width(f.font);
  auto text = [&](const std::string& s, int indent = 0, int hanging = 4) {
    f.blocks.push_back(paragraph(relative_in(s, in.root), w, indent, hanging));
  };
  auto blank = [&] { f.blocks.push_back({Line{}}); };
  if (!in.description.empty()) text(in.description);
  text("Made " + in.made + "; data: " + project_path(in.data_dir, in.root));
  if (!in.runs_line.empty()) text(in.runs_line);
  blank();
  text("Verdict by check group (required groups fail the profile; the others are findings about the model)");
  std::vector<std::vector<std::string>> rows;
  for (const auto& g : in.groups)
    rows.push_back({g.group, g.required ? "yes" : "no", std::to_string(g.checks), std::to_string(g.pass),
                    std::to_string(g.fail), std::to_string(g.inconclusive), std::to_string(g.not_applicable),
                    g.verdict});
  const Table t({{"group", 28}, {"required", 8}, {"checks", 7, true}, {"PASS", 6, true}, {"FAIL", 6, true},
                 {"INCONCLUSIVE", 13, true}, {"NOT APPLICABLE", 15, true}, {"verdict", 14}},
                rows, w - 2);
  f.blocks.push_back(indented(t.header(), 2));
  for (std::size_t i = 0; i < rows.size(); ++i) f.blocks.push_back(indented(t.row(rows[i], colour_of(rows[i][7])), 2));
  if (rows.empty()) text("(no checks)", 2);
  blank();
  text("Findings");
  for (const auto& s : in.findings)
    if (!s.empty()) text("- " + s, 2, 2);
  if (in.findings.empty()) text("(none)", 2);
  if (!in.skipped.empty()) {
    blank();
    text("Figures skipped (nothing to draw):");
    for (const auto& [name, why] : in.skipped) text(name + ": " + why, 4);
  }
  blank();
  text("Normalised metrics: A/A0 etc. against each case's fresh equilibrium; X/X0 on the figures is the nominal "
       "state (fig_measured_moisture shows the measured one). Tissue figures draw the best resolution per variant "
       "(paper > quick > coarse).");
  return f;
}

// The contents: page 1, each figure's page (a blank line where the section
// changes: replicas, then the summary), the appendix.
TextFlow contents_page(const PagesInput& in, int first_figure, int appendix_a, int appendix_b, int appendix_c) {
  TextFlow f;
  f.title = "Contents";
  f.lines_per_page = kTableLines;
  f.first_page = paragraph("Pages of validation.pdf; each figure is also a PNG file in " +
                               project_path(in.out_dir, in.root) + "/.",
                           line_width(f.font));
  std::vector<std::vector<std::string>> rows = {{"1", "Verdict by check group and findings", ""}};
  for (std::size_t i = 0; i < in.figures.size(); ++i) {
    if (i > 0 && in.figures[i].section != in.figures[i - 1].section) rows.push_back({});
    rows.push_back({std::to_string(first_figure + static_cast<int>(i)), in.figures[i].title,
                    in.figures[i].name + ".png"});
  }
  rows.push_back({});
  rows.push_back({std::to_string(appendix_a), "Appendix A: the full check table", ""});
  rows.push_back({std::to_string(appendix_b), "Appendix B: the run table", ""});
  rows.push_back({std::to_string(appendix_c), "Appendix C: calibration sensitivity (studies on this machine)", ""});
  const Table t({{"page", 5, true}, {"title", 84, false, true}, {"PNG", 20}}, rows, line_width(f.font));
  f.page_header = t.header();
  for (const auto& r : rows) f.blocks.push_back(r.empty() ? Block{Line{}} : t.row(r));
  return f;
}

TextFlow checks_appendix(const PagesInput& in) {
  TextFlow f;
  f.title = "Appendix A: checks  (" + project_path(in.data_dir + "/checks.csv", in.root) + ")";
  f.lines_per_page = kTableLines;
  const int w = line_width(f.font);
  // The verdict counts, in order of first appearance.
  std::vector<std::pair<std::string, int>> counts;
  std::vector<std::vector<std::string>> rows;
  auto rel = [&](const std::string& s) { return relative_in(s, in.root); };
  for (const auto& c : in.checks) {
    const std::string v = c.verdict.text();
    auto it = counts.begin();
    while (it != counts.end() && it->first != v) ++it;
    if (it == counts.end()) counts.push_back({v, 1});
    else ++it->second;
    rows.push_back({c.id, rel(c.check), rel(c.subject), v, rel(c.measured), rel(c.expected), rel(c.tolerance),
                    c.required ? "yes" : "no", rel(c.reason)});
  }
  std::string summary;
  for (const auto& [v, n] : counts) summary += (summary.empty() ? "" : ",  ") + v + ": " + std::to_string(n);
  f.first_page = {{summary + "   (" + std::to_string(rows.size()) + " rows)"}};
  const Table t({{"id", 4}, {"check", 44, false, true}, {"subject", 22}, {"verdict", 14}, {"measured", 26, false, true},
                 {"expected", 18, false, true}, {"tolerance", 14, false, true}, {"required", 8}},
                rows, w);
  f.page_header = t.header();
  for (const auto& r : rows) {
    Block b = t.row(r, colour_of(r[3]));
    if (!r[8].empty())
      for (auto& l : paragraph("reason: " + r[8], w, 10, 0, colour_of(r[3]))) b.push_back(l);
    f.blocks.push_back(b);
  }
  if (rows.empty()) f.blocks.push_back({{"(no checks)"}});
  return f;
}

TextFlow runs_appendix(const PagesInput& in) {
  TextFlow f;
  f.title = "Appendix B: runs  (" + project_path(in.data_dir + "/runs.csv", in.root) + ")";
  f.lines_per_page = kTableLines;
  std::vector<Column> cols;
  for (std::size_t i = 0; i < in.runs_header.size(); ++i)  // the case name, then numbers
    cols.push_back(i == 0 ? Column{in.runs_header[i], 40} : Column{in.runs_header[i], 10, true});
  const Table t(cols, in.runs_rows, line_width(f.font));
  f.page_header = t.header();
  for (const auto& r : in.runs_rows) f.blocks.push_back(t.row(r));
  if (in.runs_rows.empty()) f.blocks.push_back({{"(no runs)"}});
  return f;
}

TextFlow calibration_appendix(const PagesInput& in) {
  TextFlow f;
  f.title = "Appendix C: calibration sensitivity  (" + project_path(in.data_dir + "/calibration.csv", in.root) + ")";
  f.lines_per_page = kTableLines;
  const int w = line_width(f.font);
  for (const auto& n : in.calibration_notes)
    for (auto& l : paragraph(relative_in(n, in.root), w)) f.first_page.push_back(l);
  if (in.calibration_rows.empty()) return f;
  const int widths[] = {30, 6, 9, 16, 18, 26, 8, 18, 18};
  std::vector<Column> cols;
  for (std::size_t i = 0; i < in.calibration_header.size(); ++i)
    cols.push_back(Column{in.calibration_header[i], i < 9 ? widths[i] : 10, i >= 6});
  const Table t(cols, in.calibration_rows, w);
  f.page_header = t.header();
  for (const auto& r : in.calibration_rows) f.blocks.push_back(t.row(r));
  return f;
}

std::string page_name(const std::string& part, std::size_t i) {
  char n[64];
  std::snprintf(n, sizeof n, "page_%s_%02zu", part.c_str(), i + 1);
  return n;
}

}  // namespace

std::string project_path(const std::string& path, const std::string& root) {
  const std::string p = fs::path(path).lexically_normal().string(), r = trimmed_root(root);
  if (r.empty()) return p;
  if (p == r || p == r + "/") return ".";
  return p.compare(0, r.size() + 1, r + "/") == 0 ? p.substr(r.size() + 1) : p;
}

ReportPages report_pages(const PagesInput& in) {
  const auto verdicts = paginate(verdict_page(in));
  const auto checks = paginate(checks_appendix(in));
  const auto runs = paginate(runs_appendix(in));
  const auto calibration = paginate(calibration_appendix(in));
  const int contents_pages = static_cast<int>(paginate(contents_page(in, 0, 0, 0, 0)).size());
  const int first_figure = static_cast<int>(verdicts.size()) + contents_pages + 1;
  const int appendix_a = first_figure + static_cast<int>(in.figures.size());
  const int appendix_b = appendix_a + static_cast<int>(checks.size());
  const int appendix_c = appendix_b + static_cast<int>(runs.size());
  const auto contents = paginate(contents_page(in, first_figure, appendix_a, appendix_b, appendix_c));

  ReportPages out;
  out.list = "name,script,kind\n";
  auto add = [&](const std::string& part, const std::vector<Page>& pages) {
    for (std::size_t i = 0; i < pages.size(); ++i) {
      out.text.push_back({page_name(part, i), page_data(pages[i])});
      out.list += out.text.back().name + ",text_page.gp,text\n";
    }
  };
  add("verdicts", verdicts);
  add("contents", contents);
  for (const auto& fig : in.figures) out.list += fig.name + "," + fig.script + ",figure\n";
  add("checks", checks);
  add("runs", runs);
  add("calibration", calibration);
  return out;
}

void write_pages(const std::string& dir, const ReportPages& pages) {
  // An earlier report's page files (more checks, more pages) would linger otherwise.
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    if (n.rfind("page_", 0) == 0 && e.path().extension() == ".dat") fs::remove(e.path(), ec);
  }
  for (const auto& p : pages.text) atomic_write(dir + "/" + p.name + ".dat", p.data);
  atomic_write(dir + "/pages.csv", pages.list);
}

}  // namespace drycell::validation
