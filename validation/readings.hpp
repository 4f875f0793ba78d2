#pragma once
// The two drying readings side by side (issue 13): for each material, the
// single cell and the dense tissue under the turgor-controlled and the
// prescribed-moisture reading, on measured-X/X0 axes, with the literature's
// points; and the plain sentence of which reading the evidence supports.
#include <string>
#include <vector>

#include "reference.hpp"
#include "results.hpp"

namespace drycell::validation {

struct ReadingSeries {
  std::string material, scene, reading;   // scene: "single_cell" or "tissue" (dense only)
  std::vector<StateRow> rows;             // dried and fresh states at equilibrium, measured X/X0 descending
  std::vector<std::string> cases;
  double worst_moisture = 0;              // largest |measured - nominal| X/X0 over the dried states
  double worst_consistency = 0;           // largest |interior consistency| over the states
  const StateRow* driest() const { return rows.empty() ? nullptr : &rows.back(); }
};

// Every material x {single cell, dense tissue} x reading that has runs, in a
// fixed order (apple before grape, single cell before tissue, turgor before
// prescribed), so a figure can address each by its index.
std::vector<ReadingSeries> reading_series(const std::vector<CaseRun>& runs);

// gnuplot data: one block per (material, series) in the order of
// reading_series, five series per material (the four readings and the
// literature's A/A0 points), each block headed by its title; blocks are
// separated by two blank lines (gnuplot's `index`). An empty series is one
// NaN row, so every index exists.
std::string readings_data(const std::vector<CaseRun>& runs, const Reference& ref);

// The report section: a table of each series' driest state and the sentence.
std::string readings_md(const std::vector<CaseRun>& runs, const Reference& ref, const std::string& judged_reading);
// Just the sentence (one line, no markup): the report's first page shows it.
std::string readings_finding(const std::vector<CaseRun>& runs, const Reference& ref);

}  // namespace drycell::validation
