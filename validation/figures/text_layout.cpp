#include "text_layout.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace drycell::validation {

namespace {

// The page (reports/common.gp pdfterm: 13.333 x 8.333 in, 960 pt wide) as
// pdfcairo draws it: DejaVu Sans Mono at 2/3 of its nominal size, 0.602 em a
// character, so a Text (13) character is 5.22 pt and a Small (10) one 4.01 pt
// (measured with pdftotext -bbox). reports/text_page.gp uses the same sizes.
constexpr double kLeft = 0.03, kHeadingY = 0.955, kTop = 0.90, kBody = 0.84;
constexpr double kTextChar = 5.219 / 960, kSmallChar = 4.0145 / 960;

double char_width(Font f) { return f == Font::Small ? kSmallChar : kTextChar; }

std::string pad(const std::string& s, int w, bool right) {
  std::string t(std::max(0, w - static_cast<int>(s.size())), ' ');
  return right ? t.append(s) : s + t;
}

std::string rtrim(std::string s) {
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

std::vector<std::string> words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> ws;
  for (std::string w; in >> w;) ws.push_back(w);
  return ws;
}

int longest_word(const std::string& text) {
  int n = 0;
  for (const auto& w : words(text)) n = std::max(n, static_cast<int>(w.size()));
  return n;
}

}  // namespace

const char* font_name(Font f) {
  switch (f) {
    case Font::Heading: return "heading";
    case Font::Small: return "small";
    default: return "text";
  }
}

int line_width(Font f) { return static_cast<int>((1 - 2 * kLeft) / char_width(f)); }

std::vector<std::string> wrap(const std::string& text, int width) {
  width = std::max(width, 1);
  std::vector<std::string> lines;
  std::string line;
  for (std::string w : words(text)) {
    if (!line.empty() && line.size() + 1 + w.size() <= static_cast<std::size_t>(width)) {
      line += " " + w;
      continue;
    }
    if (!line.empty()) lines.push_back(line);
    // Only a word longer than the whole line is cut.
    while (w.size() > static_cast<std::size_t>(width)) lines.push_back(w.substr(0, width)), w.erase(0, width);
    line = w;
  }
  lines.push_back(line);
  return lines;
}

Block paragraph(const std::string& text, int width, int indent, int hanging, const std::string& colour) {
  Block b;
  for (const auto& l : wrap(text, width - indent - hanging))
    b.push_back({std::string(indent + (b.empty() ? 0 : hanging), ' ') + l, colour});
  return b;
}

Table::Table(std::vector<Column> cols, const std::vector<std::vector<std::string>>& rows, int line_width)
    : cols_(std::move(cols)) {
  std::vector<int> floor(cols_.size());
  for (std::size_t i = 0; i < cols_.size(); ++i) {
    floor[i] = longest_word(cols_[i].header);
    for (const auto& r : rows)
      if (i < r.size()) floor[i] = std::max(floor[i], longest_word(r[i]));
    w_.push_back(std::max(cols_[i].width, floor[i]));
  }
  // Too wide for the line: the free-text columns give way a character at a
  // time, the widest first, none below its longest word.
  for (int excess = width() - line_width; excess > 0; --excess) {
    int widest = -1;
    for (std::size_t i = 0; i < cols_.size(); ++i)
      if (cols_[i].flex && w_[i] > floor[i] && (widest < 0 || w_[i] > w_[widest])) widest = static_cast<int>(i);
    if (widest < 0) break;
    --w_[widest];
  }
}

int Table::width() const {
  int n = 0;
  for (int w : w_) n += w;
  return n + 2 * (static_cast<int>(w_.size()) - 1);
}

std::vector<Line> Table::header() const {
  std::string h, rule;
  for (std::size_t i = 0; i < cols_.size(); ++i) {
    if (i) h += "  ", rule += "  ";
    h += pad(cols_[i].header, w_[i], cols_[i].right);
    rule += std::string(w_[i], '-');
  }
  return {{rtrim(h)}, {rule}};
}

Block Table::row(const std::vector<std::string>& cells, const std::string& colour) const {
  std::vector<std::vector<std::string>> wrapped;
  std::size_t n = 1;
  for (std::size_t i = 0; i < cols_.size(); ++i) {
    wrapped.push_back(wrap(i < cells.size() ? cells[i] : "", w_[i]));
    n = std::max(n, wrapped.back().size());
  }
  Block b;
  for (std::size_t k = 0; k < n; ++k) {
    std::string s;
    for (std::size_t i = 0; i < cols_.size(); ++i) {
      if (i) s += "  ";
      s += pad(k < wrapped[i].size() ? wrapped[i][k] : "", w_[i], cols_[i].right);
    }
    b.push_back({rtrim(s), colour});
  }
  return b;
}

std::vector<Page> paginate(const TextFlow& flow) {
  // The body lines of each page, cut at block boundaries.
  const int lpp = std::max(flow.lines_per_page, 4);
  const int first_extra = flow.first_page.empty() ? 0 : static_cast<int>(flow.first_page.size()) + 1;
  const int header = static_cast<int>(flow.page_header.size());
  std::vector<std::vector<Line>> bodies(1);
  auto room = [&] { return std::max(1, lpp - header - (bodies.size() == 1 ? first_extra : 0)); };
  for (const auto& b : flow.blocks) {
    const int used = static_cast<int>(bodies.back().size());
    if (used > 0 && used + static_cast<int>(b.size()) > room()) bodies.emplace_back();
    for (const auto& l : b) {  // a block longer than a page runs on to the next
      if (static_cast<int>(bodies.back().size()) >= room()) bodies.emplace_back();
      bodies.back().push_back(l);
    }
  }
  const double dy = kBody / lpp;
  std::vector<Page> pages;
  for (std::size_t p = 0; p < bodies.size(); ++p) {
    Page page;
    std::string title = flow.title;
    if (bodies.size() > 1) title += "   (page " + std::to_string(p + 1) + "/" + std::to_string(bodies.size()) + ")";
    page.push_back({kLeft, kHeadingY, Font::Heading, "black", title});
    double y = kTop;
    auto put = [&](const Line& l) {
      const std::size_t lead = l.text.find_first_not_of(' ');
      if (lead != std::string::npos)  // a blank line only moves y
        page.push_back({kLeft + lead * char_width(flow.font), y, flow.font, l.colour, l.text.substr(lead)});
      y -= dy;
    };
    if (p == 0 && first_extra) {
      for (const auto& l : flow.first_page) put(l);
      put({});
    }
    for (const auto& l : flow.page_header) put(l);
    for (const auto& l : bodies[p]) put(l);
    pages.push_back(std::move(page));
  }
  return pages;
}

std::string page_data(const Page& page) {
  std::string o = "x\ty\tfont\tcolour\ttext\n";
  char xy[64];
  for (const auto& l : page) {
    std::string t = l.text;
    for (char& c : t)
      if (c == '\t' || c == '\n' || c == '\r') c = ' ';
      else if (c == '"') c = '\'';
    std::snprintf(xy, sizeof xy, "%.4f\t%.4f\t", l.x, l.y);
    o += xy + std::string(font_name(l.font)) + "\t" + l.colour + "\t" + t + "\n";
  }
  return o;
}

}  // namespace drycell::validation
