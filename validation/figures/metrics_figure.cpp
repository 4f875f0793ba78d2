// Paper Figs. 7 and 10 and the single cells' metrics (reports/metrics.gp).
// File layout: block 0 the plot title; block 1 the six panels (quantity,
// column, label, the literature's stated directions as the panel's note,
// lines joined by '|'); block 2 the series table; then one data block per
// series (x, the six metrics, the interior-cell metrics, equilibrium, band).
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "report_figures.hpp"
#include "series.hpp"
#include "validation/checks/case_set.hpp"

namespace drycell::validation {

namespace {

struct Panel {
  const char* quantity;
  const char* column;
  const char* label;
};
const Panel kPanels[] = {{"A/A0", "A", "area"},         {"D/D0", "D", "equivalent diameter"},
                         {"P/P0", "P", "perimeter"},    {"R/R0", "R", "roundness"},
                         {"EL/EL0", "EL", "elongation"}, {"C/C0", "C", "compactness"}};
const char* kDataHeader = "x,A,D,P,R,EL,C,iA,iD,iP,iR,iEL,iC,equilibrium,band";

bool wanted(const std::vector<std::string>& materials, const std::string& m) {
  return std::find(materials.begin(), materials.end(), m) != materials.end();
}

void state_row(Blocks& b, double x, const StateRow& s) {
  b.row(x, s.A, s.D, s.P, s.R, s.EL, s.C, s.iA, s.iD, s.iP, s.iR, s.iEL, s.iC, s.equilibrium ? 1 : 0, NAN);
}

int panel_of(const std::string& quantity) {
  for (int k = 0; k < 6; ++k)
    if (quantity == kPanels[k].quantity) return k;
  return -1;
}

// One literature value in its panel's column, NaN elsewhere.
void value_row(Blocks& b, const std::string& quantity, double x, double v, double band) {
  double col[6];
  for (int k = 0; k < 6; ++k) col[k] = quantity == kPanels[k].quantity ? v : NAN;
  b.row(x, col[0], col[1], col[2], col[3], col[4], col[5], NAN, NAN, NAN, NAN, NAN, NAN, 1, band);
}

struct Series {
  std::string kind, title;
  int style = 0, mark = 0;
  std::vector<std::pair<double, StateRow>> rows;  // x, state
};

Figure metrics_file(const std::string& name, const std::string& plot_title, const std::string& contents,
                    bool tissue, const std::vector<Series>& model, const Reference& ref,
                    const std::vector<std::string>& materials) {
  Blocks b;
  b.block("title").row(plot_title);
  b.block("panel,quantity,column,label,note");
  for (int k = 0; k < 6; ++k) {
    std::string note;
    for (const auto& t : ref.trends)
      if (wanted(materials, t.material) && t.quantity == kPanels[k].quantity)
        note += (note.empty() ? "" : "|") + (tissue ? "" : t.material + " ") + t.source + " (" + t.x_range +
                "): " + t.direction;
    b.row(k + 1, kPanels[k].quantity, kPanels[k].column, kPanels[k].label, note);
  }
  // Legend order: model series, the key entries, digitised curves, literature points.
  std::vector<SeriesRow> table;
  int block = 3;
  bool crossed = false;
  for (const auto& s : model) {
    table.push_back({block++, s.kind, s.title, s.style, s.mark, 0});
    for (const auto& [x, st] : s.rows) crossed = crossed || !st.equilibrium;
  }
  if (tissue) table.push_back({-1, "interior_key", "dashed: interior cells only", 0, 0, 0});
  if (crossed) table.push_back({-1, "cross_key", "state not at equilibrium", 0, 0, 0});
  std::vector<const RefCurve*> curves;
  std::set<std::pair<std::string, std::string>> curve_ids;
  for (const auto& c : ref.curves)
    if (wanted(materials, c.material)) curves.push_back(&c), curve_ids.insert({c.source, c.figure});
  std::stable_sort(curves.begin(), curves.end(), [](const RefCurve* a, const RefCurve* b) {
    return std::make_pair(a->source, a->figure) < std::make_pair(b->source, b->figure);
  });
  std::set<std::pair<std::string, std::string>> titled;
  for (const RefCurve* c : curves) {
    const int j = 1 + static_cast<int>(std::distance(curve_ids.begin(), curve_ids.find({c->source, c->figure})));
    const bool first = titled.insert({c->source, c->figure}).second;
    table.push_back({block++, "curve", first ? c->source + " " + c->figure + " (digitised)" : "", j, 0, 0});
  }
  std::set<std::string> sources;  // normalised quantities only (A/A0 ..., not absolute sizes)
  for (const auto& p : ref.points)
    if (wanted(materials, p.material) && p.quantity.find('/') != std::string::npos) sources.insert(p.source);
  int j = 0;
  for (const auto& s : sources) table.push_back({block++, "literature", s + " (experiment)", ++j, 0, 0});
  series_block(b, table);

  for (const auto& s : model) {
    b.block(kDataHeader);
    for (const auto& [x, st] : s.rows) state_row(b, x, st);
  }
  for (const RefCurve* c : curves) {
    b.block(kDataHeader);
    std::vector<size_t> order(c->x.size());
    for (size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t q) { return c->x[a] < c->x[q]; });
    for (size_t k : order) value_row(b, c->quantity, c->x[k], c->value[k], k < c->band.size() ? c->band[k] : NAN);
  }
  for (const auto& s : sources) {
    b.block(kDataHeader);
    for (const auto& p : ref.points)
      if (p.source == s && wanted(materials, p.material) && panel_of(p.quantity) >= 0)
        value_row(b, p.quantity, p.x, p.value, NAN);
  }
  return {name, "metrics.gp", "replica", contents, b.str()};
}

}  // namespace

std::optional<Figure> tissue_metrics_figure(const std::vector<CaseRun>& runs, const Reference& ref,
                                            const std::string& material) {
  auto cases = best_resolution(select(runs, {material, "tissue"}));
  if (cases.empty()) return std::nullopt;
  // Porosity order (dense first), then name: the legend reads like the paper's.
  std::stable_sort(cases.begin(), cases.end(), [](const CaseRun* a, const CaseRun* b) {
    return std::make_pair(porosity_rank(*a), a->name) < std::make_pair(porosity_rank(*b), b->name);
  });
  std::vector<int> taken;
  std::vector<Series> model;
  for (const CaseRun* c : cases) {
    Series s{"tissue", c->variant + " (" + c->resolution + ")", tissue_slot(*c, runs, taken), 0, {}};
    for (const auto& st : by_x_nominal(*c)) s.rows.push_back({st.x_measured, st});
    model.push_back(std::move(s));
  }
  const bool apple = material == "apple";
  std::string m = material;
  if (!m.empty()) m[0] = static_cast<char>(std::toupper(m[0]));
  const std::string fig = apple ? "paper Fig. 7" : material == "grape" ? "paper Fig. 10" : "";
  const std::string name = apple ? "fig7_apple_tissue_metrics"
                           : material == "grape" ? "fig10_grape_tissue_metrics" : "fig_" + material + "_tissue_metrics";
  return metrics_file(name,
                      m + " tissue: normalised cell metrics against moisture (" + (fig.empty() ? "" : fig + "; ") +
                          "solid: mean over all cells)",
                      m + " tissue: normalised cell metrics against moisture" + (fig.empty() ? "" : " (" + fig + ")"),
                      true, model, ref, {material});
}

std::optional<Figure> single_cell_metrics_figure(const std::vector<CaseRun>& runs, const Reference& ref) {
  // One series per (material, resolution); each case adds its states, the
  // first row of a nominal state wins (every dried cell repeats the fresh one).
  std::map<std::pair<std::string, std::string>, Series> groups;
  for (const auto& r : runs) {
    if (r.scene != "single_cell" || (r.material != "apple" && r.material != "grape")) continue;
    Series& s = groups.try_emplace({r.material, r.resolution}).first->second;
    s.kind = "cell", s.title = "single " + r.material + " (" + r.resolution + ")";
    s.style = material_slot(r.material), s.mark = resolution_slot(r.resolution);
    for (const auto& st : r.states)
      if (std::none_of(s.rows.begin(), s.rows.end(), [&](const auto& q) { return q.second.x_nominal == st.x_nominal; }))
        s.rows.push_back({st.x_measured, st});
  }
  if (groups.empty()) return std::nullopt;
  std::vector<Series> model;
  for (auto& [key, s] : groups) {
    std::stable_sort(s.rows.begin(), s.rows.end(),
                     [](const auto& a, const auto& b) { return a.second.x_nominal < b.second.x_nominal; });
    model.push_back(std::move(s));
  }
  return metrics_file("fig_single_cell_metrics",
                      "Single cells (apple and grape): normalised cell metrics against moisture",
                      "Single cells: normalised cell metrics against moisture", false, model, ref, {"apple", "grape"});
}

}  // namespace drycell::validation
