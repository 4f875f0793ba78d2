#pragma once
// How a check unit asks for cases: by what they are (material, scene,
// porosity, resolution, dryness states, drying reading), never by name.
// The runner fills the metadata from the case file (results.hpp); a run
// built by hand without it (a test) falls back on the library's naming
// (<material>_dense_..., <material>_porousNN_...), in this one place only.
#include <string>
#include <vector>

#include "validation/results.hpp"

namespace drycell::validation {

enum class Porosity { Any, Dense, Porous };

struct CaseQuery {
  std::string material, scene;
  Porosity porosity = Porosity::Any;
  // Only the porosity series: tissues of the same layout as the material's
  // first dense tissue (a smaller test tissue is not compared); none without
  // a dense tissue.
  bool series = false;
  // Only cases at this case's resolution (a profile may hold a design at
  // two: a claim compares like with like and takes the other as its noise).
  const CaseRun* resolution_of = nullptr;
};

// The cases of `runs` that match, in the order of `runs`.
std::vector<const CaseRun*> select(const std::vector<CaseRun>& runs, const CaseQuery& q);

// Cells of the tissue's layout before pores are removed (-1 if unknown).
int layout_cells(const CaseRun& c);

// How porous a case is made: the number of cells removed for pores (0 for
// a dense tissue or a single cell); orders porous tissues.
int porosity_rank(const CaseRun& c);
bool porous(const CaseRun& c);

// The same case design (scene, pores, drying reading and, for a single cell,
// its dryness states), whatever its material or resolution.
bool same_design(const CaseRun& a, const CaseRun& b);
bool same_resolution(const CaseRun& a, const CaseRun& b);
// What a report calls the resolution: the case name's label ("quick",
// "paper"), else "N a side".
std::string resolution_label(const CaseRun& c);

}  // namespace drycell::validation
