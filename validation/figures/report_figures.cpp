// Which figures the validation report has, in page order (reports/README.md).
#include "report_figures.hpp"

#include "validation/readings.hpp"
#include "validation/settling.hpp"

namespace drycell::validation {

FigureSet report_figures(const std::vector<CaseRun>& runs, const std::string& verdict_matrix, const Reference& ref,
                         const std::vector<std::pair<CaseRun, std::string>>& stability,
                         const std::vector<Figure>& extra) {
  FigureSet set;
  auto add = [&](std::optional<Figure> f, const std::string& name, const std::string& why) {
    if (f) set.add(std::move(*f));
    else set.skip(name, why);
  };
  add(tissue_metrics_figure(runs, ref, "apple"), "fig7_apple_tissue_metrics", "no apple tissue runs");
  add(tissue_metrics_figure(runs, ref, "grape"), "fig10_grape_tissue_metrics", "no grape tissue runs");
  set.add({"fig_readings", "readings.gp", "replica",
           "The two drying readings: A/A0 against measured moisture, with the literature", readings_data(runs, ref)});
  add(porosity_figure(runs, ref), "fig12_porosity", "no porous tissue states with a porosity value");
  add(single_cell_metrics_figure(runs, ref), "fig_single_cell_metrics", "no single-cell runs");
  add(moisture_figure(runs), "fig_measured_moisture", "no states with a nominal and a measured X/X0");
  bool pictures = false;
  for (const auto& r : runs) {
    if (r.scene != "tissue") continue;
    for (const auto& s : r.states) {
      std::string why;
      if (auto f = tissue_picture(r, s, why)) set.add(std::move(*f)), pictures = true;
    }
  }
  if (!pictures) set.skip("tissue pictures", "no tissue state with a snapshot (final.xyz)");
  add(stability_figure(stability), "fig_stability_map", "no tissue sweeps");
  add(settling_figure(runs), "fig_settling", "no dried tissue state with samples");
  for (const auto& f : extra) set.add(f);
  if (verdict_matrix.find('\n') + 1 >= verdict_matrix.size()) set.skip("fig_verdict_matrix", "no checks");
  else set.add({"fig_verdict_matrix", "verdicts.gp", "summary", "Verdict matrix: case by check group", verdict_matrix});
  return set;
}

}  // namespace drycell::validation
