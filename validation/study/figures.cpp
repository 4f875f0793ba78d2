#include "figures.hpp"

#include <algorithm>
#include <cmath>

namespace drycell::study {

using validation::Blocks;
using validation::Figure;
using validation::SeriesRow;

namespace {

// File: block 0 the plot title; block 1 the series table (per panel, 1 A/A0, 2 porosity, 3 pore
// area, one row per porosity level with values; style: the level's place),
// then per series its states: x (mean measured X/X0), mean, lo, hi.
Figure ensemble_figure(const std::vector<EnsemblePoint>& pts, const std::string& mat, int res) {
  std::vector<std::string> levels;  // in the order of ensemble.csv (cells removed)
  for (const auto& p : pts)
    if (p.material == mat && p.resolution == res && std::find(levels.begin(), levels.end(), p.level) == levels.end())
      levels.push_back(p.level);
  const int metric[3] = {0, 2, 3};  // A, porosity, pore area
  std::vector<SeriesRow> table;
  std::vector<std::vector<const EnsemblePoint*>> data;
  for (int panel = 1; panel <= 3; ++panel)
    for (size_t i = 0; i < levels.size(); ++i) {
      std::vector<const EnsemblePoint*> rows;
      for (const auto& p : pts)
        if (p.material == mat && p.resolution == res && p.level == levels[i] && std::isfinite(p.x_measured) &&
            std::isfinite(p.mean[metric[panel - 1]]))
          rows.push_back(&p);
      if (rows.empty()) continue;
      table.push_back({static_cast<int>(data.size()) + 2, "level", levels[i], static_cast<int>(i) + 1, 0, panel});  // after the title and this table
      data.push_back(rows);
    }
  Blocks b;
  b.block("title").row("Study ensemble: " + mat + " at " + std::to_string(res) +
                       " wall particles a side (mean and 95 % band over layouts)");  // no comma: one CSV cell
  validation::series_block(b, table);
  for (size_t k = 0; k < data.size(); ++k) {
    const int m = metric[table[k].panel - 1];
    b.block("x,mean,lo,hi");
    for (const EnsemblePoint* p : data[k]) b.row(p->x_measured, p->mean[m], p->lo[m], p->hi[m]);
  }
  const std::string name = "fig_study_ensemble_" + mat + "_k" + std::to_string(res);
  return {name, "study_ensemble.gp", "replica",
          "Study ensemble: " + mat + ", " + std::to_string(res) + " wall particles a side", b.str()};
}

// File: block 0 the plot title; block 1 the panels (1 A/A0, 2 P/P0: bars,
// the x range); blocks 2 and 3 the bars, largest first: label (parameter and
// level), elasticity.
Figure tornado_figure(const std::vector<TornadoBar>& sens, const std::string& mat) {
  const char* outputs[2] = {"A/A0", "P/P0"};
  std::vector<const TornadoBar*> bars[2];
  for (const auto& s : sens)
    for (int c = 0; c < 2; ++c)
      if (s.material == mat && s.output == outputs[c] && std::isfinite(s.elasticity)) bars[c].push_back(&s);
  Blocks b;
  b.block("title").row("Sensitivity at the driest state: " + mat);
  b.block("panel,output,bars,limit");
  for (int c = 0; c < 2; ++c) {
    double most = 0;
    for (const TornadoBar* s : bars[c]) most = std::max(most, std::abs(s->elasticity));
    b.row(c + 1, outputs[c], bars[c].size(), most > 0 ? 1.2 * most : 1.0);
  }
  for (int c = 0; c < 2; ++c) {
    b.block("label,elasticity");
    for (const TornadoBar* s : bars[c]) b.row(s->parameter + " (" + s->level + ")", s->elasticity);
  }
  return {"fig_study_tornado_" + mat, "study_tornado.gp", "replica", "Sensitivity at the driest state: " + mat, b.str()};
}

}  // namespace

validation::FigureSet study_figures(const std::vector<EnsemblePoint>& ensemble, const std::vector<TornadoBar>& sens) {
  validation::FigureSet set;
  std::vector<std::pair<std::string, int>> pairs;
  for (const auto& p : ensemble)
    if (std::find(pairs.begin(), pairs.end(), std::make_pair(p.material, p.resolution)) == pairs.end())
      pairs.emplace_back(p.material, p.resolution);
  for (const auto& [m, k] : pairs) set.add(ensemble_figure(ensemble, m, k));
  std::vector<std::string> mats;
  for (const auto& s : sens)
    if (std::find(mats.begin(), mats.end(), s.material) == mats.end()) mats.push_back(s.material);
  for (const auto& m : mats) set.add(tornado_figure(sens, m));
  return set;
}

}  // namespace drycell::study
