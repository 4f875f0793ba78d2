#include "figure_data.hpp"

#include <algorithm>
#include <cmath>

#include "io/atomic_file.hpp"

namespace drycell::validation {

Blocks& Blocks::block(const std::string& header) {
  close_block();
  if (open_) o_ << "\n\n";
  open_ = true;
  header_ = header;
  o_ << header << "\n";
  return *this;
}

void Blocks::close_block() {
  if (!open_ || rows_ > 0) { rows_ = 0; return; }
  // No rows: one NaN per column, so the block still exists for `index`.
  const std::size_t n = 1 + std::count(header_.begin(), header_.end(), ',');
  for (std::size_t k = 0; k < n; ++k) o_ << (k ? "," : "") << "NaN";
  o_ << "\n";
}

std::string Blocks::str() {
  close_block();
  rows_ = 1;  // closed: a second str() adds nothing
  return o_.str();
}

std::string Blocks::cell(const std::string& s) {
  // Text cells hold no comma, quote or newline (gnuplot's CSV reading has no quoting).
  // An empty cell is '-': gnuplot 5.4's strcol misreads an empty field (it returns
  // part of the one before), and common.gp reads '-' back as empty.
  if (s.empty()) return "-";
  std::string t = s;
  for (char& c : t)
    if (c == ',' || c == '"' || c == '\n' || c == '\r') c = ';';
  return t;
}

std::string Blocks::cell(double v) {
  if (!std::isfinite(v)) return "NaN";
  std::ostringstream o;
  o.precision(8);
  o << v;
  return o.str();
}

void series_block(Blocks& b, const std::vector<SeriesRow>& rows) {
  b.block(kSeriesHeader);
  for (const auto& r : rows) b.row(r.block, r.kind, r.title, r.style, r.mark, r.panel);
}

std::string figures_csv(const std::vector<Figure>& figs) {
  std::string o = "name,script,section,title\n";
  for (const auto& f : figs) {
    std::string title = f.title;
    for (char& c : title)
      if (c == '\n') c = ' ';
    o += f.name + "," + f.script + "," + f.section + "," + title + "\n";  // title last: it may hold commas
  }
  return o;
}

void write_figures(const std::string& dir, const FigureSet& set) {
  for (const auto& f : set.figures) atomic_write(dir + "/" + f.name + ".dat", f.data);
  atomic_write(dir + "/figures.csv", figures_csv(set.figures));
  std::string sk;
  for (const auto& [name, why] : set.skipped) sk += name + ": " + why + "\n";
  atomic_write(dir + "/figures_skipped.txt", sk);
}

}  // namespace drycell::validation
