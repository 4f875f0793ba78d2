#pragma once
// The report's figures as data (issue 17 point 5): for every figure the C++
// writes one tidy file, <name>.dat, already selected, deduplicated and
// sorted, and one line in figures.csv (name, script, section, title); each
// reports/<script> only plots its file. See reports/README.md.
#include <sstream>
#include <string>
#include <vector>

namespace drycell::validation {

struct Figure {
  std::string name;     // fig_...: the PNG's name and the data file's (<name>.dat)
  std::string script;   // reports/<script> draws it
  std::string section;  // "replica" (paper-figure replicas) or "summary" (the verdict matrix)
  std::string title;    // the contents line
  std::string data;     // the text of <name>.dat
};

// The figures a report draws, and the ones it cannot with the reason.
struct FigureSet {
  std::vector<Figure> figures;
  std::vector<std::pair<std::string, std::string>> skipped;  // name, reason
  void add(Figure f) { figures.push_back(std::move(f)); }
  void skip(const std::string& name, const std::string& why) { skipped.push_back({name, why}); }
};

// gnuplot data blocks: comma separated, each block headed by its column
// names (gnuplot reads them as column headers), blocks separated by two blank
// lines so a script picks one with `index`. A block without rows gets one NaN
// row, so every index a script counts on exists. An empty text cell is
// written '-' (gnuplot 5.4 misreads empty fields).
class Blocks {
 public:
  explicit Blocks(int precision = 8) { o_.precision(precision); }
  Blocks& block(const std::string& header);
  // Starts a row; cells follow with <<, separated by commas.
  template <class... T>
  Blocks& row(const T&... cells) {
    ++rows_;
    int k = 0;
    ((o_ << (k++ ? "," : "") << cell(cells)), ...);
    o_ << "\n";
    return *this;
  }
  // A single blank line: gnuplot lifts the pen there (closed rings of walls).
  Blocks& gap() { o_ << "\n"; return *this; }
  std::string str();

 private:
  static std::string cell(const std::string& s);
  static std::string cell(const char* s) { return cell(std::string(s)); }
  static std::string cell(double v);
  static std::string cell(int v) { return std::to_string(v); }
  static std::string cell(long v) { return std::to_string(v); }
  static std::string cell(std::size_t v) { return std::to_string(v); }
  void close_block();
  std::ostringstream o_;
  std::string header_;
  int rows_ = 0;
  bool open_ = false;
};

// A series table row (the first blocks of most figure files): which data
// block it is (-1: a legend entry only), how the script draws it (kind), its
// legend title, palette slots (style: colour, mark: point type; reports/
// common.gp maps slots to colours) and the panel it belongs to (0: all).
struct SeriesRow {
  int block = -1;
  std::string kind, title;
  int style = 0, mark = 0, panel = 0;
};
inline const char* kSeriesHeader = "block,kind,title,style,mark,panel";
void series_block(Blocks& b, const std::vector<SeriesRow>& rows);

// figures.csv (name,script,section,title) and figures_skipped.txt ("name:
// reason" a line); writes every <name>.dat into dir.
std::string figures_csv(const std::vector<Figure>& figs);
void write_figures(const std::string& dir, const FigureSet& set);

}  // namespace drycell::validation
