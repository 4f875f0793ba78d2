#include "series.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "validation/checks/case_set.hpp"

namespace drycell::validation {

int resolution_rank(const std::string& r) { return r == "paper" ? 3 : r == "quick" ? 2 : r == "coarse" ? 1 : 0; }

std::vector<const CaseRun*> best_resolution(const std::vector<const CaseRun*>& cases) {
  std::map<std::pair<std::string, std::string>, int> best;
  for (const CaseRun* c : cases) {
    int& b = best.try_emplace({c->material, c->variant}, -1).first->second;
    b = std::max(b, resolution_rank(c->resolution));
  }
  std::vector<const CaseRun*> out;
  for (const CaseRun* c : cases)
    if (resolution_rank(c->resolution) == best[{c->material, c->variant}]) out.push_back(c);
  return out;
}

int tissue_slot(const CaseRun& c, const std::vector<CaseRun>& runs, std::vector<int>& taken) {
  const auto series = select(runs, {c.material, c.scene, Porosity::Any, true});
  if (std::find(series.begin(), series.end(), &c) == series.end()) return 0;
  std::set<int> levels;
  for (const CaseRun* r : series) levels.insert(porosity_rank(*r));
  const int slot = 1 + static_cast<int>(std::distance(levels.begin(), levels.find(porosity_rank(c))));
  if (slot > 5 || std::find(taken.begin(), taken.end(), slot) != taken.end()) return 0;
  taken.push_back(slot);
  return slot;
}

int material_slot(const std::string& m) { return m == "apple" ? 1 : m == "grape" ? 2 : 0; }

int resolution_slot(const std::string& r) { return r == "coarse" ? 1 : r == "quick" ? 2 : r == "paper" ? 3 : 0; }

std::vector<StateRow> by_x_nominal(const CaseRun& c) {
  std::vector<StateRow> s = c.states;
  std::stable_sort(s.begin(), s.end(), [](const StateRow& a, const StateRow& b) { return a.x_nominal < b.x_nominal; });
  return s;
}

}  // namespace drycell::validation
