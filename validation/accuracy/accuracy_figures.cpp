#include "accuracy_figures.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

namespace drycell::accuracy {

using validation::Blocks;
using validation::Figure;
using validation::SeriesRow;

namespace {

// |e| where a log axis can draw it, NaN otherwise.
double loggable(double e) { return std::isfinite(e) && std::abs(e) > 0 ? std::abs(e) : NAN; }

std::string label(const CostPoint& p) {  // "resolution dt=.. K=.." beside each point
  std::ostringstream o;
  o.precision(6);
  o << p.resolution << " dt=" << p.dt_s << " K=" << p.K_Pa << (p.settle == "dynamics" ? "" : " " + p.settle);
  return o.str();
}

std::vector<std::string> scenes_of(const std::vector<CostPoint>& pts, bool resolution_ladder) {
  std::set<std::string> s;
  for (const auto& p : pts)
    if (!resolution_ladder || p.ladder == "resolution") s.insert(p.scene);
  return {s.begin(), s.end()};
}

// File: block 0 the series table (per scene its Pareto front, joined in
// order of wall time, and its dominated runs; last the point labels), then
// one block per series: wall_time_s, |error_A|, |error_P|, label.
Figure cost_figure(const std::vector<CostPoint>& pts) {
  std::vector<SeriesRow> table;
  std::vector<std::vector<CostPoint>> blocks;
  int j = 0;
  for (const auto& sc : scenes_of(pts, false)) {
    ++j;
    std::vector<CostPoint> front, dominated, fast;
    for (const auto& p : pts)
      if (p.scene == sc) {
        (p.pareto ? front : dominated).push_back(p);
        if (p.settle != "dynamics") fast.push_back(p);
      }
    std::stable_sort(front.begin(), front.end(),
                     [](const CostPoint& a, const CostPoint& b) { return a.wall_time < b.wall_time; });
    table.push_back({static_cast<int>(blocks.size()) + 1, "pareto", sc + " Pareto", j, 0, 0});
    blocks.push_back(front);
    if (!dominated.empty()) {
      table.push_back({static_cast<int>(blocks.size()) + 1, "dominated", sc + " dominated", j, 0, 0});
      blocks.push_back(dominated);
    }
    // The settle = "fast" runs marked again (docs/time-to-solution.md): the
    // same errors and wall times, drawn as triangles over their circles.
    if (!fast.empty()) {
      table.push_back({static_cast<int>(blocks.size()) + 1, "fast", sc + " settle fast", j, 0, 0});
      blocks.push_back(fast);
    }
  }
  table.push_back({static_cast<int>(blocks.size()) + 1, "labels", "", 0, 0, 0});
  blocks.push_back(pts);
  Blocks b;
  validation::series_block(b, table);
  for (const auto& rows : blocks) {
    b.block("wall_time_s,error_A,error_P,label");
    for (const auto& p : rows) b.row(p.wall_time, loggable(p.error_A), loggable(p.error_P), label(p));
  }
  return {"fig_accuracy_cost", "accuracy.gp", "replica", "Accuracy against cost (wall time)", b.str()};
}

// File: block 0 the series table (one scene of the resolution ladder a row),
// then per scene its runs but the reference, by resolution: resolution,
// |error_A|, |error_area_um2|, |error_pressure|.
Figure convergence_figure(const std::vector<CostPoint>& pts) {
  const auto scenes = scenes_of(pts, true);
  std::vector<SeriesRow> table;
  for (size_t k = 0; k < scenes.size(); ++k)
    table.push_back({static_cast<int>(k) + 1, "scene", scenes[k], static_cast<int>(k) + 1, 0, 0});
  Blocks b;
  validation::series_block(b, table);
  for (const auto& sc : scenes) {
    std::vector<CostPoint> rows;
    for (const auto& p : pts)
      if (p.scene == sc && p.ladder == "resolution" && !p.reference) rows.push_back(p);
    std::stable_sort(rows.begin(), rows.end(),
                     [](const CostPoint& a, const CostPoint& q) { return a.resolution < q.resolution; });
    b.block("resolution,error_A,error_area_um2,error_pressure");
    for (const auto& p : rows)
      b.row(p.resolution, loggable(p.error_A), loggable(p.error_area), loggable(p.error_pressure));
  }
  return {"fig_accuracy_convergence", "convergence.gp", "replica", "Convergence with resolution", b.str()};
}

}  // namespace

std::vector<Figure> accuracy_figures(const std::vector<CostPoint>& pts, std::vector<bool>& drawable) {
  auto has = [&](bool ladder_only) {
    return std::any_of(pts.begin(), pts.end(), [&](const CostPoint& p) {
      return std::isfinite(p.wall_time) && std::isfinite(loggable(p.error_A)) &&
             (!ladder_only || (p.ladder == "resolution" && !p.reference));
    });
  };
  drawable = {has(false), has(true)};
  return {cost_figure(pts), convergence_figure(pts)};
}

}  // namespace drycell::accuracy
