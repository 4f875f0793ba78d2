#pragma once
// Text pages as data (issue 17 point 5): wraps text and tables into lines,
// paginates them and places every line on the page, so that
// reports/text_page.gp draws the file as it is (one label per line). It knows
// nothing of checks or runs: validation/report_pages.cpp says what the pages hold.
#include <string>
#include <vector>

namespace drycell::validation {

// The page fonts; text_page.gp maps each to a font (monospace but the heading).
enum class Font { Heading, Text, Small };
const char* font_name(Font f);  // "heading", "text", "small": the file's font column
// Characters of a Text or Small line across the page (the left margin kept).
int line_width(Font f);

// One line of text; its leading spaces become an x offset (gnuplot trims them).
// colour is a slot text_page.gp maps to a colour: "black", "fail" (red), "grey".
struct Line {
  std::string text;
  std::string colour = "black";
};
// Lines that stay on one page (a table row with its wrapped cells, a paragraph).
using Block = std::vector<Line>;

// Breaks text at spaces into lines of at most `width` characters. A word is
// only cut when it alone is longer than a line.
std::vector<std::string> wrap(const std::string& text, int width);
// A paragraph: `indent` spaces before the first line, `indent + hanging` before the others.
Block paragraph(const std::string& text, int width, int indent = 0, int hanging = 0,
                const std::string& colour = "black");

struct Column {
  std::string header;
  int width = 8;       // at least; widened to the column's longest word
  bool right = false;  // right aligned (numbers)
  bool flex = false;   // free text: gives up width when the table is wider than the line
};

// A table of fixed-width columns, two spaces apart. Every column is as wide as
// its longest word, so no id or name is broken; if the table is then wider
// than the line, the flex columns are narrowed (not below their longest word).
class Table {
 public:
  Table(std::vector<Column> cols, const std::vector<std::vector<std::string>>& rows, int line_width);
  std::vector<Line> header() const;  // the column names and a rule
  Block row(const std::vector<std::string>& cells, const std::string& colour = "black") const;
  int width() const;  // characters, separators included
  const std::vector<int>& widths() const { return w_; }

 private:
  std::vector<Column> cols_;
  std::vector<int> w_;
};

// A sequence of blocks under one heading, cut into pages.
struct TextFlow {
  std::string title;              // each page's heading; "(page i/n)" added when there are more
  Font font = Font::Text;
  int lines_per_page = 44;
  std::vector<Line> first_page;   // above the header on the first page only (a summary)
  std::vector<Line> page_header;  // at the top of every page (a table's column names)
  std::vector<Block> blocks;
};

// One label of a page: x, y in screen fractions (0 at the bottom left).
struct PageLine {
  double x = 0, y = 0;
  Font font = Font::Text;
  std::string colour, text;
};
using Page = std::vector<PageLine>;

// Pages in order. A block is never split unless it alone is longer than a page.
std::vector<Page> paginate(const TextFlow& flow);
// The page's data file: tab separated x, y, font, colour, text with a header
// line; text holds no tab and no double quote (gnuplot reads a quote as the
// start of a quoted field: it becomes ').
std::string page_data(const Page& page);

}  // namespace drycell::validation
