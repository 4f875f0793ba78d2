#pragma once
// The validation report's figures (reports/make_report.sh draws them in this
// order): each builder returns the figure's data file and its line in
// figures.csv, or nothing (with the reason) when it has nothing to draw.
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "figure_data.hpp"
#include "validation/reference.hpp"
#include "validation/results.hpp"

namespace drycell::validation {

// Paper Figs. 7 and 10: the six normalised metrics of one material's tissues
// against measured X/X0, best resolution per variant, with the literature.
std::optional<Figure> tissue_metrics_figure(const std::vector<CaseRun>& runs, const Reference& ref,
                                            const std::string& material);
// The same for the single cells of both materials, one series per material and resolution.
std::optional<Figure> single_cell_metrics_figure(const std::vector<CaseRun>& runs, const Reference& ref);
// Measured against nominal X/X0 per case (single cells left, tissues right).
std::optional<Figure> moisture_figure(const std::vector<CaseRun>& runs);
// Paper Fig. 12: porosity and pore area of the porous tissues.
std::optional<Figure> porosity_figure(const std::vector<CaseRun>& runs, const Reference& ref);
// One tissue snapshot: walls closed per cell, fluid points, micrometres.
std::optional<Figure> tissue_picture(const CaseRun& run, const StateRow& state, std::string& why_not);

// The tissue sweeps of the stability map: this profile's, plus the dense and
// most porous tissue of each material from the other profiles' run folders
// under runs/validation/ (chosen by their case files, as the checks choose).
// The second of each pair names the profile it came from, "(unfinished)"
// while its checkpoint is there, and "(stale)" when its input.key (or the
// running sweep's partial key) is not that of its case file, material file
// and `program` today: a row of an edited case or another build, shown but
// not passed off as current. No program given: not judged.
std::vector<std::pair<CaseRun, std::string>> stability_runs(const std::vector<CaseRun>& runs, const std::string& root,
                                                            const std::string& profile,
                                                            const std::string& program = "");
std::optional<Figure> stability_figure(const std::vector<std::pair<CaseRun, std::string>>& rs);

// Lowest dryness reached in order with equilibrium and no instability: the
// sweep stops being trusted at its first failing state.
struct Reach {
  double lowest_listed = 1, lowest_ok = 1, first_fail = std::numeric_limits<double>::quiet_NaN();
  std::string why;
};
Reach reach_of(const CaseRun& r);

// Every figure of the report in page order; `extra` (the accuracy study's)
// go after the stability map, the verdict matrix (its data: verdict_matrix_csv
// in report_data.hpp; a header only: no checks, no figure) last.
FigureSet report_figures(const std::vector<CaseRun>& runs, const std::string& verdict_matrix, const Reference& ref,
                         const std::vector<std::pair<CaseRun, std::string>>& stability,
                         const std::vector<Figure>& extra);

}  // namespace drycell::validation
