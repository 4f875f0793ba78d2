// The measured-moisture figure (reports/moisture.gp) and paper Fig. 12
// (reports/porosity.gp), from the cases' sweep tables.
#include <algorithm>
#include <cmath>

#include "report_figures.hpp"
#include "series.hpp"
#include "validation/checks/case_set.hpp"

namespace drycell::validation {

// File: block 0 the series table (one case a row, panel 1 single cells, 2
// tissues; style: the case's place in its panel), then per case its states by
// nominal X/X0: x_nominal, x_measured.
std::optional<Figure> moisture_figure(const std::vector<CaseRun>& runs) {
  std::vector<const CaseRun*> cases;
  for (const auto& r : runs)
    if ((r.scene == "single_cell" || r.scene == "tissue") &&
        std::any_of(r.states.begin(), r.states.end(),
                    [](const StateRow& s) { return std::isfinite(s.x_nominal) && std::isfinite(s.x_measured); }))
      cases.push_back(&r);
  if (cases.empty()) return std::nullopt;
  std::stable_sort(cases.begin(), cases.end(), [](const CaseRun* a, const CaseRun* b) {
    return std::make_pair(a->scene != "single_cell", a->name) < std::make_pair(b->scene != "single_cell", b->name);
  });
  Blocks b;
  std::vector<SeriesRow> table;
  int in_panel[3] = {0, 0, 0};
  for (size_t k = 0; k < cases.size(); ++k) {
    const int panel = cases[k]->scene == "single_cell" ? 1 : 2;
    table.push_back({static_cast<int>(k) + 1, "case", cases[k]->name, ++in_panel[panel], 0, panel});
  }
  series_block(b, table);
  for (const CaseRun* c : cases) {
    b.block("x_nominal,x_measured");
    for (const auto& s : by_x_nominal(*c)) b.row(s.x_nominal, s.x_measured);
  }
  return Figure{"fig_measured_moisture", "moisture.gp", "replica", "Measured against nominal moisture", b.str()};
}

namespace {

double value_of(const StateRow& s, bool pore) { return pore ? s.pore_A_norm : s.porosity_norm; }

bool has_value(const CaseRun& r, bool pore) {
  return std::any_of(r.states.begin(), r.states.end(), [&](const StateRow& s) { return std::isfinite(value_of(s, pore)); });
}

}  // namespace

// File: block 0 the panels (1 apple and 2 grape porosity, 3 apple and 4 grape
// pore area; the note: the literature's stated directions, '|' between
// lines); block 1 the series table; then per series x_measured, value (the
// states with a value, by nominal X/X0). Best resolution per variant.
std::optional<Figure> porosity_figure(const std::vector<CaseRun>& runs, const Reference& ref) {
  const char* mats[] = {"apple", "grape"};
  Blocks b;
  b.block("panel,material,column,note");
  for (int p = 0; p < 4; ++p) {
    const std::string m = mats[p % 2];
    std::string note;
    if (p < 2)
      for (const auto& t : ref.trends)
        if (t.material == m && t.quantity.find("porosity") != std::string::npos)
          note += (note.empty() ? "" : "|") + ("experiment " + t.source + ": total porosity " + t.direction);
    b.row(p + 1, m, p < 2 ? "porosity_norm" : "pore_A_norm", note);
  }
  std::vector<SeriesRow> table;
  std::vector<std::vector<std::pair<double, double>>> data;
  for (int p = 0; p < 4; ++p) {
    const bool pore = p >= 2;
    std::vector<const CaseRun*> cases;
    for (const CaseRun* c : select(runs, {mats[p % 2], "tissue", Porosity::Porous}))
      if (has_value(*c, pore)) cases.push_back(c);
    cases = best_resolution(cases);
    std::stable_sort(cases.begin(), cases.end(), [](const CaseRun* a, const CaseRun* q) {
      return std::make_pair(porosity_rank(*a), a->name) < std::make_pair(porosity_rank(*q), q->name);
    });
    std::vector<int> taken;
    for (const CaseRun* c : cases) {
      table.push_back({static_cast<int>(data.size()) + 2, "tissue", c->variant + " (" + c->resolution + ")",
                       tissue_slot(*c, runs, taken), 0, p + 1});
      data.emplace_back();
      for (const auto& s : by_x_nominal(*c))
        if (std::isfinite(value_of(s, pore))) data.back().push_back({s.x_measured, value_of(s, pore)});
    }
  }
  if (std::none_of(table.begin(), table.end(), [](const SeriesRow& r) { return r.panel <= 2; })) return std::nullopt;
  series_block(b, table);
  for (const auto& rows : data) {
    b.block("x_measured,value");
    for (const auto& [x, v] : rows) b.row(x, v);
  }
  return Figure{"fig12_porosity", "porosity.gp", "replica", "Porosity and pore area against moisture (paper Fig. 12)",
                b.str()};
}

}  // namespace drycell::validation
