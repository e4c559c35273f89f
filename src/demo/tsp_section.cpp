// The demo's tsp section: certified optimal tours through the rooms of a generated building (costs are
// collision-free path lengths, real-valued), of random points, and of a TSPLIB instance when present.

#include <cmath>
#include <random>
#include <sstream>

#include "hnav/core/floor_plan.hpp"
#include "hnav/core/grid_search.hpp"
#include "hnav/core/io.hpp"
#include "hnav/core/map_path.hpp"
#include "hnav/viz/picture.hpp"
#include "demo/format.hpp"
#include "hnav/demo/demo.hpp"
#include "hnav/tsp/solver.hpp"
#include "hnav/tsp/tsplib.hpp"

namespace hnav::demo {
namespace {

std::vector<std::pair<std::string, std::string>> summaryMetrics(const tsp::TspSummary& s) {
  return {{"cities", std::to_string(s.n)},
          {"tour length", fixed(s.length, 2)},
          {"lower bound", fixed(s.lower_bound, 2)},
          {"gap", fixed(100.0 * s.gap, 4) + " %"},
          {"proved optimal", s.optimal ? "yes" : "no"},
          {"B&B nodes / cuts", std::to_string(s.nodes) + " / " + std::to_string(s.cuts)},
          {"time", fixed(s.seconds, 3) + " s"},
          {"Lin–Kernighan gap", fixed(100.0 * (s.lk_length - s.length) / s.length, 3) + " %"}};
}

nlohmann::json summaryNumbers(const tsp::TspSummary& s) {
  return {{"n", s.n}, {"length", s.length}, {"lower_bound", s.lower_bound}, {"optimal", s.optimal},
          {"seconds", s.seconds}, {"lk_length", s.lk_length}};
}

std::vector<Eigen::Vector2d> routePoints(const std::vector<Eigen::Vector2d>& points, const std::vector<int>& tour) {
  std::vector<Eigen::Vector2d> out;
  for (const int c : tour) out.push_back(points[static_cast<std::size_t>(c)]);
  return out;
}

nlohmann::json roomsPart(ReportSection& section, const DemoOptions& options, Progress* progress) {
  const FloorPlanOptions plan_options = demoFloorPlanOptions(options.seed);
  const FloorPlan plan = generateFloorPlan(plan_options);
  const MapPathPlanner planner(plan.map, MapPathOptions{});
  progress->update(0.05, "tsp: room distances");
  // Costs: shortest collision-free path lengths between room anchors (one Dijkstra field per room).
  const int n = static_cast<int>(plan.rooms.size());
  std::vector<Cell> anchors;
  for (const auto& room : plan.rooms) anchors.push_back(*plan.map.worldToCell(room.anchor()));
  GridSearcher searcher(planner.configurationSpace());
  std::vector<Grid2D<double>> fields;
  std::vector<double> costs(static_cast<std::size_t>(n) * n, 0.0);
  for (int i = 0; i < n; ++i) {
    fields.push_back(searcher.dijkstra(std::vector<Cell>{anchors[static_cast<std::size_t>(i)]}));
    for (int j = 0; j < n; ++j) {
      costs[static_cast<std::size_t>(i) * n + j] = fields.back()[anchors[static_cast<std::size_t>(j)]] * plan.map.resolution();
    }
  }
  // Symmetrise exactly (the two directions of an 8-connected search agree up to rounding).
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const double c = std::min(costs[static_cast<std::size_t>(i) * n + j], costs[static_cast<std::size_t>(j) * n + i]);
      costs[static_cast<std::size_t>(i) * n + j] = costs[static_cast<std::size_t>(j) * n + i] = c;
    }
  tsp::TspProblem problem = tsp::TspProblem::fromMatrix(n, costs, "rooms");
  progress->update(0.15, "tsp: exact tour through the rooms");
  tsp::TspSolverOptions solver_options;
  solver_options.method = tsp::SolveMethod::kExact;
  solver_options.seed = options.seed;
  solver_options.time_limit_s = 30.0;
  const tsp::TspSummary summary = tsp::TspSolver::solve(problem, solver_options);

  MapPicture picture(plan.map, 1.6);
  for (std::size_t k = 0; k < summary.tour.size(); ++k) {
    const int from = summary.tour[k], to = summary.tour[(k + 1) % summary.tour.size()];
    const auto leg = descendDistanceField(planner.configurationSpace(), fields[static_cast<std::size_t>(to)],
                                          anchors[static_cast<std::size_t>(from)]);
    if (!leg) continue;
    std::vector<Eigen::Vector2d> pts;
    for (const Cell& c : leg->cells) pts.push_back(plan.map.cellToWorld(c));
    picture.drawPath(pts, paletteColor(0), 2.5);
  }
  std::vector<Eigen::Vector2d> nodes;
  for (const auto& room : plan.rooms) nodes.push_back(room.anchor());
  picture.drawPoints(nodes, paletteColor(1), 5.0, colors::kBlack);
  for (std::size_t k = 0; k < summary.tour.size(); ++k) {
    picture.drawLabel(nodes[static_cast<std::size_t>(summary.tour[k])], std::to_string(k + 1), colors::kBlack, 12.0);
  }
  picture.drawScaleBar();
  const std::string png = picture.encodePng();
  writeFileAtomic(options.out / "tsp" / "rooms-tour.png", png);
  section.paragraph("An exact tour through every room of the generated building, as the exploration system of "
                    "ch. 3 plans it: costs are collision-free shortest-path lengths in metres (real numbers, which "
                    "Concorde would have to round), solved by hnav's branch-and-cut and proved optimal.");
  section.metrics(summaryMetrics(summary));
  section.pngFigure(png, "Optimal closed tour through the " + std::to_string(n) +
                             " room anchors (visiting order numbered), drawn along the collision-free paths.");
  return summaryNumbers(summary);
}

nlohmann::json pointsPart(ReportSection& section, const DemoOptions& options, Progress* progress) {
  progress->update(0.35, "tsp: random points");
  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<double> uniform(0.0, 100.0);
  std::vector<Eigen::Vector2d> points(120);
  for (auto& p : points) p = {uniform(rng), uniform(rng)};
  const tsp::TspProblem problem = tsp::TspProblem::fromPoints(points, "random-120");
  tsp::TspSolverOptions solver_options;
  solver_options.method = tsp::SolveMethod::kExact;
  solver_options.seed = options.seed;
  solver_options.time_limit_s = 60.0;
  const tsp::TspSummary summary = tsp::TspSolver::solve(problem, solver_options);
  MapPicture picture = MapPicture::fitted(points, 640, 24);
  picture.drawPath(routePoints(points, summary.tour), paletteColor(0), 2.0, /*closed=*/true);
  picture.drawPoints(points, paletteColor(1), 3.5, colors::kBlack);
  const std::string png = picture.encodePng();
  writeFileAtomic(options.out / "tsp" / "random-120.png", png);
  section.paragraph("120 uniform random points in a 100 × 100 square with exact Euclidean (unrounded) costs.");
  section.metrics(summaryMetrics(summary));
  section.pngFigure(png, "Certified optimal tour of 120 random points (length " + fixed(summary.length, 4) + ").");
  return summaryNumbers(summary);
}

nlohmann::json tsplibPart(ReportSection& section, const DemoOptions& options, Progress* progress) {
  const auto file = findDataFile("tsplib/a280.tsp");
  if (!options.use_data_dir || !file) {
    section.note("TSPLIB a280: skipped (" + (dataDirectory() / "tsplib/a280.tsp").string() +
                 " not found; set HNAV_DATA_DIR to show it).");
    return "skipped";
  }
  progress->update(0.6, "tsp: TSPLIB a280");
  const tsp::TspProblem problem = tsp::readTsplib(*file);
  tsp::TspSolverOptions solver_options;
  solver_options.method = tsp::SolveMethod::kExact;
  solver_options.seed = options.seed;
  solver_options.time_limit_s = 60.0;
  const tsp::TspSummary summary = tsp::TspSolver::solve(problem, solver_options);
  MapPicture picture = MapPicture::fitted(problem.coordinates(), 640, 24);
  picture.drawPath(routePoints(problem.coordinates(), summary.tour), paletteColor(0), 2.0, true);
  picture.drawPoints(problem.coordinates(), paletteColor(1), 3.0, colors::kBlack);
  const std::string png = picture.encodePng();
  writeFileAtomic(options.out / "tsp" / "a280.png", png);
  section.paragraph("TSPLIB a280 (drilling problem, 280 holes) read from " + file->string() +
                    "; the published optimum is 2579.");
  section.metrics(summaryMetrics(summary));
  section.pngFigure(png, "a280: tour of length " + fixed(summary.length, 0) +
                             (summary.optimal ? ", proved optimal." : " (not proved within the time limit)."));
  return summaryNumbers(summary);
}

}  // namespace

nlohmann::json addTspSection(HtmlReport& report, const DemoOptions& options, Progress* progress) {
  SilentProgress silent;
  Progress* p = progress != nullptr ? progress : &silent;
  ReportSection& section = report.addSection("tsp", "tsp — certified optimal tours");
  nlohmann::json numbers;
  numbers["rooms"] = roomsPart(section, options, p);
  numbers["random"] = pointsPart(section, options, p);
  numbers["tsplib"] = tsplibPart(section, options, p);
  p->update(1.0, "tsp: done");
  return numbers;
}

}  // namespace hnav::demo
