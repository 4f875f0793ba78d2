#include "case_set.hpp"

#include <cstdlib>

namespace drycell::validation {

namespace {

// A hand-built run's pores from the library's variant name: porousNN is NN,
// anything else none.
int rank_from_name(const std::string& variant) {
  if (variant.rfind("porous", 0) != 0) return 0;
  return std::atoi(variant.c_str() + 6);
}

std::vector<double> states_of(const CaseRun& c) {
  if (!c.planned_states.empty()) return c.planned_states;
  std::vector<double> xs;
  for (const auto& s : c.states) xs.push_back(s.x_nominal);
  return xs;
}

}  // namespace

int porosity_rank(const CaseRun& c) { return c.removed_cells >= 0 ? c.removed_cells : rank_from_name(c.variant); }

bool porous(const CaseRun& c) { return porosity_rank(c) > 0; }

int layout_cells(const CaseRun& c) { return c.layout_cells; }

std::vector<const CaseRun*> select(const std::vector<CaseRun>& runs, const CaseQuery& q) {
  std::vector<const CaseRun*> out;
  const CaseRun* dense = nullptr;
  auto at_resolution = [&](const CaseRun& r) { return !q.resolution_of || same_resolution(r, *q.resolution_of); };
  if (q.series)
    for (const auto& r : runs)
      if (!dense && r.material == q.material && r.scene == q.scene && !porous(r) && at_resolution(r)) dense = &r;
  if (q.series && !dense) return out;
  for (const auto& r : runs) {
    if (r.material != q.material || r.scene != q.scene || !at_resolution(r)) continue;
    if (q.series && layout_cells(r) != layout_cells(*dense)) continue;
    if (q.porosity == Porosity::Dense && porous(r)) continue;
    if (q.porosity == Porosity::Porous && !porous(r)) continue;
    out.push_back(&r);
  }
  return out;
}

bool same_design(const CaseRun& a, const CaseRun& b) {
  if (a.scene != b.scene || porosity_rank(a) != porosity_rank(b) || a.reading != b.reading) return false;
  return a.scene == "tissue" || states_of(a) == states_of(b);
}

bool same_resolution(const CaseRun& a, const CaseRun& b) {
  if (a.per_side > 0 && b.per_side > 0) return a.per_side == b.per_side;
  return a.resolution == b.resolution;
}

std::string resolution_label(const CaseRun& c) {
  if (!c.resolution.empty()) return c.resolution;
  return c.per_side > 0 ? std::to_string(c.per_side) + " a side" : "resolution unknown";
}

}  // namespace drycell::validation
