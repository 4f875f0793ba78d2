// The report's text pages (issue 17 points 5 and 8): the C++ wraps, paginates
// and places every line (validation/figures/text_layout, validation/
// report_pages); reports/text_page.gp only draws the files. Small made-up
// inputs and the properties the pages must keep.
#include <gtest/gtest.h>

#include <sstream>

#include "validation/figures/text_layout.hpp"
#include "validation/report_pages.hpp"

using namespace drycell::validation;

namespace {

// The text column of a page file (tab separated, after the header line).
std::vector<std::string> texts(const std::string& data) {
  std::vector<std::string> out;
  std::istringstream in(data);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) out.push_back(line.substr(line.rfind('\t') + 1));
  return out;
}

std::string all_text(const ReportPages& p, const std::string& prefix) {
  std::string t;
  for (const auto& f : p.text)
    if (f.name.rfind(prefix, 0) == 0)
      for (const auto& l : texts(f.data)) t += l + "\n";
  return t;
}

CheckResult check(const std::string& id, const std::string& verdict, const std::string& reason = "") {
  CheckResult c;
  c.id = id, c.group = id.substr(0, id.rfind('-')), c.check = "a check with a fairly long description of what it does";
  c.subject = "apple_x06_coarse", c.verdict = Verdict(verdict), c.measured = "worst 0.0119 (X/X0=0.6 cell 0)";
  c.expected = "0", c.tolerance = "+-0.03", c.reason = reason;
  return c;
}

PagesInput input(int n_checks) {
  PagesInput in;
  in.root = "/home/u/drycell";
  in.data_dir = "/home/u/drycell/reports/out/p/data", in.out_dir = "/home/u/drycell/reports/out/p";
  in.profile = "p", in.description = "a test profile", in.made = "today";
  for (int i = 1; i <= n_checks; ++i)
    in.checks.push_back(check((i % 2 ? "consistency_other_reading-" : "fluid_order-") + std::to_string(i),
                              i % 3 ? "PASS" : "FAIL", "because of /home/u/drycell/docs/consistency.md"));
  in.groups = {{"consistency_other_reading", false, 2, 1, 1, 0, 0, "FAIL"}};
  in.findings = {"Verdict: PASS.", "A finding that names /home/u/drycell/runs/validation/p and /elsewhere/file."};
  in.runs_header = {"case", "steps"};
  in.runs_rows = {{"apple_x06_coarse", "100"}};
  for (const char* n : {"fig_a", "fig_b", "fig_matrix"})
    in.figures.push_back({n, "x.gp", std::string(n) == "fig_matrix" ? "summary" : "replica", std::string("Title ") + n, ""});
  in.skipped = {{"fig_c", "no runs under /home/u/drycell/runs"}};
  return in;
}

}  // namespace

TEST(ReportPages, WrapBreaksAtSpacesAndCutsOnlyAnOverlongWord) {
  EXPECT_EQ(wrap("alpha beta gamma delta", 11), (std::vector<std::string>{"alpha beta", "gamma delta"}));
  EXPECT_EQ(wrap("consistency_other_reading-12 x", 12),
            (std::vector<std::string>{"consistency_", "other_readin", "g-12 x"}));
  EXPECT_EQ(wrap("  ", 5), (std::vector<std::string>{""}));
  const Block p = paragraph("- one two three four", 14, 2, 2);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].text, "  - one two");
  EXPECT_EQ(p[1].text, "    three four");  // the hanging indent lines up with the text after "- "
}

// Every column is as wide as its longest word, so an id is never broken
// ("consis / tency-1" was the old report's); a table too wide for the line
// narrows its free-text columns instead.
TEST(ReportPages, TableKeepsIdsWholeAndFitsTheLine) {
  std::string long_text;
  for (int i = 0; i < 40; ++i) long_text += "lorem ";
  const std::vector<std::vector<std::string>> rows = {{"consistency_other_reading-12", long_text, "PASS"},
                                                      {"fluid_order-2", "short", "FAIL"}};
  const Table t({{"id", 4}, {"check", 120, false, true}, {"verdict", 4}}, rows, 100);
  EXPECT_EQ(t.widths()[0], 28);
  EXPECT_EQ(t.widths()[2], 7);  // "verdict", the header
  EXPECT_EQ(t.width(), 100);  // the check column gave way
  EXPECT_EQ(t.header()[0].text, "id" + std::string(26 + 2, ' ') + "check" + std::string(t.widths()[1] - 5 + 2, ' ') + "verdict");
  const Block b = t.row(rows[0], "grey");
  EXPECT_EQ(b.front().text.substr(0, 30), "consistency_other_reading-12  ");
  for (const auto& l : b) EXPECT_LE(static_cast<int>(l.text.size()), t.width());
  EXPECT_EQ(b.back().colour, "grey");
  EXPECT_EQ(t.row({"1", "2", "3"}).size(), 1u);
}

// Blocks stay whole, the table header repeats on every page, the summary is on
// the first only, and leading spaces become an x offset (gnuplot trims them).
TEST(ReportPages, PaginationKeepsBlocksWholeAndRepeatsTheHeader) {
  TextFlow f;
  f.title = "T";
  f.lines_per_page = 10;
  f.first_page = {{"summary"}};
  f.page_header = {{"head"}, {"----"}};
  for (int i = 0; i < 5; ++i)
    f.blocks.push_back({{"row" + std::to_string(i)}, {"  more" + std::to_string(i)}, {"  end" + std::to_string(i)}});
  const auto pages = paginate(f);
  // page 1: 10 - 2 (summary and a blank) - 2 (header) = 6 lines, two blocks; then 8: two blocks
  ASSERT_EQ(pages.size(), 3u);
  EXPECT_EQ(pages[0][0].text, "T   (page 1/3)");
  EXPECT_EQ(pages[0][0].font, Font::Heading);
  EXPECT_EQ(pages[0][1].text, "summary");
  EXPECT_EQ(pages[1][1].text, "head");  // no summary after page 1
  for (const auto& page : pages) {
    std::string rows;
    for (const auto& l : page) rows += l.text + ";";
    EXPECT_NE(rows.find("head;----;"), std::string::npos) << rows;
    for (int i = 0; i < 5; ++i) {  // a block's first line comes with the rest of it
      const std::string n = std::to_string(i);
      const bool starts_here = rows.find("row" + n + ";") != std::string::npos;
      EXPECT_TRUE(!starts_here || rows.find("row" + n + ";more" + n + ";end" + n) != std::string::npos) << rows;
    }
    for (std::size_t k = 2; k < page.size(); ++k) EXPECT_LT(page[k].y, page[k - 1].y);
  }
  const PageLine& row = pages[0][4], &more = pages[0][5];
  EXPECT_EQ(row.text, "row0");
  EXPECT_EQ(more.text, "more0");
  EXPECT_GT(more.x, row.x);
  // A block longer than a page is not lost: it runs on.
  TextFlow big;
  big.lines_per_page = 4;
  big.blocks.push_back(Block(9, Line{"x"}));
  const auto bp = paginate(big);
  ASSERT_EQ(bp.size(), 3u);
  EXPECT_EQ(bp[2].size(), 2u);  // heading and the ninth line
}

TEST(ReportPages, PageFileIsTabSeparatedWithoutQuotes) {
  const Page p = {{0.03, 0.9, Font::Small, "fail", "said \"no\"\tthen"}};
  EXPECT_EQ(page_data(p), "x\ty\tfont\tcolour\ttext\n0.0300\t0.9000\tsmall\tfail\tsaid 'no' then\n");
}

// Page numbers: page 1, the contents, one page per figure in figures.csv
// order, then the appendix; pages.csv lists them in that order.
TEST(ReportPages, ContentsNumbersThePagesInTheirOrder) {
  const ReportPages p = report_pages(input(60));
  std::vector<std::string> list;
  std::istringstream in(p.list);
  for (std::string l; std::getline(in, l);) list.push_back(l);
  int checks_pages = 0;
  for (const auto& f : p.text) checks_pages += f.name.rfind("page_checks_", 0) == 0;
  ASSERT_GT(checks_pages, 1);  // 60 checks with reasons do not fit one page
  ASSERT_EQ(list.size(), 1 + 2 + 3 + checks_pages + 1 + 1u);
  EXPECT_EQ(list[0], "name,script,kind");
  EXPECT_EQ(list[1], "page_verdicts_01,text_page.gp,text");
  EXPECT_EQ(list[2], "page_contents_01,text_page.gp,text");
  EXPECT_EQ(list[3], "fig_a,x.gp,figure");
  EXPECT_EQ(list[6], "page_checks_01,text_page.gp,text");
  EXPECT_EQ(list[list.size() - 2], "page_runs_01,text_page.gp,text");
  EXPECT_EQ(list.back(), "page_calibration_01,text_page.gp,text");
  const auto contents = texts(p.text[1].data);
  auto line_of = [&](const std::string& what) {
    for (const auto& l : contents)
      if (l.find(what) != std::string::npos) return l;
    return std::string("(no line with ") + what + ")";
  };
  EXPECT_EQ(line_of("Verdict by check group").substr(0, 6), "1  Ver");
  EXPECT_EQ(line_of("Title fig_a").substr(0, 14), "3  Title fig_a");
  EXPECT_EQ(line_of("Title fig_matrix").substr(0, 19), "5  Title fig_matrix");
  EXPECT_EQ(line_of("Appendix A").substr(0, 5), "6  Ap");
  EXPECT_EQ(line_of("Appendix B").substr(0, 3 + std::to_string(6 + checks_pages).size()),
            std::to_string(6 + checks_pages) + "  A");
  EXPECT_EQ(line_of("Appendix C").substr(0, 3 + std::to_string(7 + checks_pages).size()),
            std::to_string(7 + checks_pages) + "  A");
  EXPECT_NE(line_of("Title fig_a").find("fig_a.png"), std::string::npos);
  // Each appendix page says which page of how many it is.
  EXPECT_NE(texts(p.text[2].data)[0].find("(page 1/" + std::to_string(checks_pages) + ")"), std::string::npos);
}

// Ids are whole on one line of the check table; FAIL rows are drawn red.
TEST(ReportPages, ChecksAppendixKeepsEveryIdWhole) {
  const ReportPages p = report_pages(input(30));
  const std::string t = all_text(p, "page_checks_");
  for (const auto& c : input(30).checks) EXPECT_NE(t.find("\n" + c.id + " "), std::string::npos) << c.id;
  EXPECT_NE(t.find("PASS: 20,  FAIL: 10   (30 rows)"), std::string::npos) << t;
  bool red_fail = false;
  for (const auto& f : p.text)
    if (f.name == "page_checks_01")
      red_fail = f.data.find("\tfail\tfluid_order-6 ") != std::string::npos;
  EXPECT_TRUE(red_fail);
}

TEST(ReportPages, PathsAreShownRelativeToTheProject) {
  EXPECT_EQ(project_path("/home/u/drycell/reports/out/p/data", "/home/u/drycell/"), "reports/out/p/data");
  EXPECT_EQ(project_path("/home/u/drycell", "/home/u/drycell"), ".");
  EXPECT_EQ(project_path("/home/u/drycell2/x", "/home/u/drycell"), "/home/u/drycell2/x");
  const ReportPages p = report_pages(input(4));
  const std::string all = all_text(p, "page_");
  EXPECT_EQ(all.find("/home/u"), std::string::npos) << all;
  EXPECT_NE(all.find("data: reports/out/p/data"), std::string::npos) << all;
  EXPECT_NE(all.find("runs/validation/p and /elsewhere/file."), std::string::npos) << all;
  EXPECT_NE(all.find("fig_c: no runs under runs"), std::string::npos) << all;
  EXPECT_NE(all.find("Appendix A: checks  (reports/out/p/data/checks.csv)"), std::string::npos) << all;
  EXPECT_NE(all.find("reason: because of docs/consistency.md"), std::string::npos) << all;
}
