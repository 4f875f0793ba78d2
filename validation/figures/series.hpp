#pragma once
// How the figures choose and style their series from runs, in one place:
// the best resolution per tissue variant and the palette slots
// (reports/common.gp maps a slot to a colour and point type).
#include <string>
#include <vector>

#include "validation/results.hpp"

namespace drycell::validation {

// paper > quick > coarse > anything else.
int resolution_rank(const std::string& resolution);

// Per (material, variant) only the cases of the best resolution present, in
// the order of `cases`: a profile mixing resolutions never draws a variant twice.
std::vector<const CaseRun*> best_resolution(const std::vector<const CaseRun*>& cases);

// The tissue's colour slot, 1 (dense) to 5, by its porosity level among the
// material's porosity series (validation/checks/case_set.hpp); 0 (grey) for
// a tissue outside the series or a second case of a level already drawn.
// `taken` holds the slots used so far in the figure.
int tissue_slot(const CaseRun& c, const std::vector<CaseRun>& runs, std::vector<int>& taken);

int material_slot(const std::string& material);      // apple 1, grape 2, else 0
int resolution_slot(const std::string& resolution);  // coarse 1, quick 2, paper 3, else 0

// A case's states sorted by nominal X/X0, ascending.
std::vector<StateRow> by_x_nominal(const CaseRun& c);

}  // namespace drycell::validation
