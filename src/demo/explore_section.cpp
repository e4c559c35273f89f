// The demo's explore section: both strategies of ch. 3 (greedy nearest frontier and the TSP-guided tour over a
// user's topo-metric graph) explore a generated building from a few seeded starts.

#include <cmath>

#include "demo/format.hpp"
#include "hnav/core/io.hpp"
#include "hnav/demo/demo.hpp"
#include "hnav/explore/benchmark.hpp"
#include "hnav/explore/figures.hpp"
#include "hnav/viz/picture.hpp"

namespace hnav::demo {
namespace {

std::string runPicture(const explore::SimulationSummary& run, const explore::TopoMetricGraph& graph,
                       const Color& color, const std::filesystem::path& path) {
  MapPicture picture(run.final_map, 1.6);
  const auto nodes = graph.positions();
  const auto edges = graph.edgePairs();
  picture.drawGraph(nodes, edges, paletteColor(2), paletteColor(2).withAlpha(0.6), 4.0, 1.5);
  picture.drawPath(run.trajectory, color, 2.5);
  if (!run.trajectory.empty()) {
    const std::vector<Eigen::Vector2d> start = {run.trajectory.front()};
    picture.drawPoints(start, paletteColor(1), 6.0, colors::kBlack);
  }
  const std::vector<LegendEntry> legend = {{"user's graph", paletteColor(2), LegendEntry::Kind::kLine},
                                           {run.strategy + " trajectory", color, LegendEntry::Kind::kLine},
                                           {"start", paletteColor(1), LegendEntry::Kind::kPoint}};
  picture.drawLegend(legend);
  picture.drawScaleBar();
  const std::string png = picture.encodePng();
  writeFileAtomic(path, png);
  return png;
}

}  // namespace

nlohmann::json addExploreSection(HtmlReport& report, const DemoOptions& options, Progress* progress) {
  SilentProgress silent;
  Progress* p = progress != nullptr ? progress : &silent;
  ReportSection& section = report.addSection("explore", "explore — exploration guided by a topo-metric graph");
  p->update(0.0, "explore: artificial map");
  const explore::ArtificialMap map = explore::makeArtificialMap(2, options.seed);
  explore::BenchmarkOptions bench_options;
  bench_options.starts = 3;
  bench_options.seed = options.seed;
  ScopedProgress runs_progress(p, 0.05, 0.9);
  const explore::BenchmarkSummary bench =
      explore::runBenchmark(map.plan.map, map.graph, bench_options, &runs_progress);

  const std::filesystem::path dir = options.out / "explore";
  writeJsonAtomic(dir / "bench.json", bench.toJson());
  section.paragraph("A robot with a 360° laser (8 m) explores the unknown building '" + map.name +
                    "' twice from each of " + std::to_string(bench.runs.size()) +
                    " seeded starts: once choosing the nearest frontier (greedy, the ROS exploration stack's "
                    "rule), once following an optimal TSP tour over the graph a person would sketch (rooms and "
                    "doors, green). Travelled distance includes the return to the start.");
  section.metrics({{"greedy, mean", fixed(bench.mean_greedy_m, 1) + " m"},
                   {"TSP-guided, mean", fixed(bench.mean_tsp_m, 1) + " m"},
                   {"gain", fixed(bench.gain_percent, 1) + " %"},
                   {"p (paired t-test)", fixed(bench.test.p_value, 3)},
                   {"explored, worst run", fixed(100.0 * bench.explored_fraction_min, 2) + " %"},
                   {"TSP time per run", fixed(1000.0 * bench.tsp_seconds, 1) + " ms"}});
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < bench.runs.size(); ++i) {
    const auto& r = bench.runs[i];
    rows.push_back({std::to_string(i + 1), "(" + fixed(r.start.x(), 1) + ", " + fixed(r.start.y(), 1) + ")",
                    fixed(r.greedy.travelled_m, 1), fixed(r.tsp.travelled_m, 1),
                    fixed(100.0 * (r.greedy.travelled_m - r.tsp.travelled_m) / r.greedy.travelled_m, 1),
                    fixed(100.0 * r.greedy.explored_fraction, 2) + " / " + fixed(100.0 * r.tsp.explored_fraction, 2)});
  }
  section.table({"start", "position (m)", "greedy (m)", "TSP-guided (m)", "gain %", "explored % (greedy / TSP)"}, rows);
  if (!bench.runs.empty()) {
    p->update(0.92, "explore: pictures");
    const auto& first = bench.runs.front();
    section.pngFigure(runPicture(first.greedy, map.graph, paletteColor(5), dir / "greedy.png"),
                      "Greedy nearest frontier, start 1: final map and trajectory (" +
                          fixed(first.greedy.travelled_m, 1) + " m).");
    section.pngFigure(runPicture(first.tsp, map.graph, paletteColor(0), dir / "tsp.png"),
                      "TSP-guided, start 1: final map and trajectory (" + fixed(first.tsp.travelled_m, 1) + " m).");
    const std::string svg = explore::progressFigure(first).encodeSvg();
    writeFileAtomic(dir / "explored-area.svg", svg);
    section.svgFigure(svg, "Explored area as the robot travels (as Fig. 3.8 of the thesis).");
  }
  p->update(1.0, "explore: done");
  nlohmann::json numbers = {{"map", map.name},
                            {"mean_greedy_m", bench.mean_greedy_m},
                            {"mean_tsp_m", bench.mean_tsp_m},
                            {"gain_percent", bench.gain_percent},
                            {"p_value", bench.test.p_value},
                            {"explored_fraction_min", bench.explored_fraction_min},
                            {"failures", bench.failures}};
  return numbers;
}

}  // namespace hnav::demo
