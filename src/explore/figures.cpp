#include "hnav/explore/figures.hpp"

#include "hnav/viz/color.hpp"
#include "hnav/core/error.hpp"

namespace hnav::explore {

ProgressCurve progressCurve(const SimulationSummary& run) {
  ProgressCurve c;
  c.label = run.strategy == "tsp" ? "TSP-guided" : "greedy";
  for (const ProgressSample& p : run.progress) {
    c.travelled_m.push_back(p.travelled_m);
    c.explored_m2.push_back(p.explored_m2);
  }
  return c;
}

Plot travelledDistanceFigure(const BenchmarkSummary& summary) {
  Plot plot("Travelled distance (greedy = 100 %)");
  plot.setYLabel("travelled distance [%]");
  const std::vector<double> greedy = {100.0}, tsp = {summary.tsp_relative_mean}, tsp_err = {summary.tsp_relative_ci95};
  plot.addBars({"map"}, "greedy", greedy);
  plot.addBars({"map"}, "TSP-guided", tsp, tsp_err);
  plot.setYRange(0.0, 130.0);
  return plot;
}

Plot noiseFigure(const std::vector<NoiseRun>& noise) {
  Plot plot("Robustness to noise on the node positions (greedy = 100 %)");
  plot.setXLabel("σ [m]");
  plot.setYLabel("TSP-guided travelled distance [%]");
  std::vector<double> sigmas, relative, ci;
  for (const NoiseRun& r : noise) {
    sigmas.push_back(r.sigma_m);
    relative.push_back(r.summary.tsp_relative_mean);
    ci.push_back(r.summary.tsp_relative_ci95);
  }
  const std::vector<double> hundred(sigmas.size(), 100.0);
  plot.addLine("greedy", sigmas, hundred, {}, std::nullopt, Marker::kNone);
  plot.addLine("TSP-guided", sigmas, relative, ci);
  return plot;
}

Plot progressFigure(const BenchmarkRun& run) {
  Plot plot("Exploration progress (first start)");
  plot.setXLabel("travelled distance [m]");
  plot.setYLabel("explored area [m²]");
  // The colours of the strategies' trajectory pictures in the demo page.
  for (const SimulationSummary* s : {&run.greedy, &run.tsp}) {
    const ProgressCurve c = progressCurve(*s);
    plot.addLine(c.label, c.travelled_m, c.explored_m2, {}, paletteColor(s == &run.tsp ? 0 : 5), Marker::kNone);
  }
  return plot;
}

std::vector<std::filesystem::path> writeBenchmarkFigures(const BenchmarkSummary& summary,
                                                         const std::vector<NoiseRun>& noise,
                                                         const std::filesystem::path& dir) {
  if (summary.runs.empty()) throw InputError("benchmark", "no runs to draw");
  std::vector<std::filesystem::path> files;
  auto save = [&](const Plot& plot, const std::string& name) {
    files.push_back(dir / (name + ".svg"));
    plot.saveSvg(files.back());
    files.push_back(dir / (name + ".png"));
    plot.savePng(files.back());
  };
  save(travelledDistanceFigure(summary), "fig3_6");
  save(progressFigure(summary.runs.front()), "fig3_8");
  if (!noise.empty()) save(noiseFigure(noise), "fig3_7");
  return files;
}

}  // namespace hnav::explore
