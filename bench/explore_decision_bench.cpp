// One decision cycle of the exploration simulator (ch. 3.4.4) at 0.05 m on the Intel lab map
// ($HNAV_DATA_DIR/maps/intel.yaml, 888 × 848 cells, graph data/graphs/intel.graph.yaml) half explored; without the
// data, on a generated building of the same size. The cycle is what simulateExploration() does once per second:
// a laser scan into the log-odds map, the TSP-guided strategy's frontier assignment at 0.15 m, frontier
// detection, the robot's exact distance field and the goal choice (reachableFrontiers + choose). Its parts are
// timed separately as well.
//   bench_explore --benchmark_filter=Decision

#include <benchmark/benchmark.h>

#include <ctime>
#include <filesystem>
#include <functional>
#include <limits>
#include <queue>
#include <memory>
#include <vector>

#include "hnav/core/distance_transform.hpp"
#include "hnav/core/floor_plan.hpp"
#include "hnav/core/grid_search.hpp"
#include "hnav/core/io.hpp"
#include "hnav/core/progress.hpp"
#include "hnav/explore/frontier.hpp"
#include "hnav/explore/laser.hpp"
#include "hnav/explore/map_metric.hpp"
#include "hnav/explore/path_smoothing.hpp"
#include "hnav/explore/robot_planner.hpp"
#include "hnav/explore/simulator.hpp"
#include "hnav/explore/strategy.hpp"
#include "hnav/explore/topo_metric_graph.hpp"

namespace hnav::explore {
namespace {

// Without the data: a generated building of the Intel map's size (seeded, so the same each call).
FloorPlan generatedBuilding() {
  FloorPlanOptions o;
  o.width_m = 44.0;
  o.height_m = 42.0;
  o.resolution = 0.05;
  return generateFloorPlan(o);
}

// The map, its graph and a robot's state after scanning from every other graph node.
struct Scene {
  OccupancyGrid truth;
  TopoMetricGraph graph;
  GridMask walls;
  LogOddsMap map;
  std::unique_ptr<RobotPlanner> planner;
  std::unique_ptr<TourGuided> strategy;
  Eigen::Vector2d robot;
  double time_s = 1.0;

  Scene() : truth(load()), graph(loadGraph(truth)), walls(truth.obstacleMask()), map(truth) {
    const auto& nodes = graph.nodes();
    for (std::size_t i = 0; i < nodes.size(); i += 2) map.integrateScan(walls, nodes[i].position, {});
    robot = nodes.front().position;
    const GridMask occupied = [&] {
      GridMask m(map.width(), map.height(), 0);
      for (std::size_t i = 0; i < m.size(); ++i) m[i] = map.isOccupied(m.cellOf(i)) ? 1 : 0;
      return m;
    }();
    const GridMask blocked = inflateObstacles(occupied, 0.2 / truth.resolution());
    planner = std::make_unique<RobotPlanner>(map.width(), map.height(), truth.resolution(), 3);
    for (std::size_t i = 0; i < blocked.size(); ++i) {
      if (blocked[i]) planner->block(blocked.cellOf(i));
    }
    strategy = std::make_unique<TourGuided>(graph, TourGuidedOptions{});
    strategy->begin(input());
    // The first checks of the graph's edges on this half-seen map find blocked ones and re-plan the tour (the
    // TSP time is Table 3.2's business); warm up past them so the cycle below measures the steady state, in
    // which the edges are still checked every 5 s.
    for (int i = 0; i < 12; ++i, time_s += 1.0) strategy->prepare(input());
  }
  static OccupancyGrid load() {
    if (const auto file = findDataFile("maps/intel.yaml")) return loadMap(*file);
    return generatedBuilding().map;
  }
  static TopoMetricGraph loadGraph(const OccupancyGrid& truth) {
    const auto file = std::filesystem::path(HNAV_BENCH_SOURCE_DIR) / "data/graphs/intel.graph.yaml";
    if (findDataFile("maps/intel.yaml")) return loadTopoMetricGraph(file, &truth);
    return graphFromFloorPlan(generatedBuilding());
  }
  DecisionInput input() const {
    return DecisionInput{map, robot, *truth.worldToCell(robot), 0.0, time_s, nullptr};
  }
};

Scene& scene() {
  static Scene s;
  return s;
}

void BM_DecisionScan(benchmark::State& state) {
  Scene& s = scene();
  LogOddsMap map = s.map;
  for (auto _ : state) benchmark::DoNotOptimize(map.integrateScan(s.walls, s.robot, {}));
}
BENCHMARK(BM_DecisionScan)->Unit(benchmark::kMillisecond);

void BM_DecisionAssignment(benchmark::State& state) {
  Scene& s = scene();
  const auto& md = s.truth.metadata();
  FrontierAssigner assigner(s.map.width(), s.map.height(), md.resolution, {md.origin.x, md.origin.y}, 0.15,
                            s.graph.positions());
  for (auto _ : state) {
    assigner.update(s.map);
    benchmark::DoNotOptimize(assigner.nodeOf(*s.truth.worldToCell(s.robot)));
  }
}
BENCHMARK(BM_DecisionAssignment)->Unit(benchmark::kMillisecond);

// map_metric's searches on the half-explored map: one 0.15 m Dijkstra (unknown free) from each of the graph's
// nodes, as at the start of a run (a re-plan searches only from the nodes still on the tour, on the worker).
void BM_DecisionMapMetric(benchmark::State& state) {
  Scene& s = scene();
  const auto& md = s.truth.metadata();
  FrontierAssigner assigner(s.map.width(), s.map.height(), md.resolution, {md.origin.x, md.origin.y}, 0.15,
                            s.graph.positions());
  assigner.update(s.map);
  std::vector<int> all(static_cast<std::size_t>(s.graph.numNodes()));
  for (int v = 0; v < s.graph.numNodes(); ++v) all[static_cast<std::size_t>(v)] = v;
  for (auto _ : state) {
    const Eigen::MatrixXd d = mapNodeDistances(assigner.coarseTraversable(s.map), assigner.nodeCells(), all, 0.15);
    benchmark::DoNotOptimize(d(0, 1));
  }
  state.counters["nodes"] = static_cast<double>(all.size());
}
BENCHMARK(BM_DecisionMapMetric)->Unit(benchmark::kMillisecond);

void BM_DecisionFrontiers(benchmark::State& state) {
  Scene& s = scene();
  for (auto _ : state) benchmark::DoNotOptimize(detectFrontiers(s.map, s.strategy->assigner(), 5));
}
BENCHMARK(BM_DecisionFrontiers)->Unit(benchmark::kMillisecond);

// The robot's distance field at the assignment resolution (0.15 m), as the simulator computes it.
void BM_DecisionRobotField(benchmark::State& state) {
  Scene& s = scene();
  const Cell robot = *s.truth.worldToCell(s.robot);
  for (auto _ : state) {
    s.planner->computeField(robot);
    benchmark::DoNotOptimize(s.planner->distance(robot));
  }
  state.counters["cells"] = static_cast<double>(s.planner->lastFieldExpansions());
}
BENCHMARK(BM_DecisionRobotField)->Unit(benchmark::kMillisecond);

// Baselines of the field above, same robot and mask at the fine 0.05 m resolution: the exact three-bucket
// Dijkstra kept in the searcher, and a textbook binary-heap Dijkstra returning a grid.
GridMask fineMask(const Scene& s) {
  GridMask open(s.map.width(), s.map.height(), 0);
  for (std::size_t i = 0; i < open.size(); ++i) open[i] = s.planner->traversable(open.cellOf(i)) ? 1 : 0;
  return open;
}

// Binary-heap Dijkstra with the same moves (no corner cutting), for the baseline.
Grid2D<double> heapDijkstra(const GridMask& open, Cell source) {
  Grid2D<double> dist(open.width(), open.height(), std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  dist[source] = 0.0;
  queue.push({0.0, dist.index(source)});
  auto free = [&](int x, int y) { return open.inBounds(x, y) && open(x, y) != 0; };
  while (!queue.empty()) {
    const auto [d, i] = queue.top();
    queue.pop();
    if (d > dist[i]) continue;
    const Cell c = dist.cellOf(i);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if ((dx == 0 && dy == 0) || !free(c.x + dx, c.y + dy)) continue;
        if (dx != 0 && dy != 0 && (!free(c.x + dx, c.y) || !free(c.x, c.y + dy))) continue;
        const double nd = d + (dx != 0 && dy != 0 ? kDiagonalStepCells : kOrthogonalStepCells);
        const std::size_t j = dist.index(c.x + dx, c.y + dy);
        if (nd < dist[j]) dist[j] = nd, queue.push({nd, j});
      }
    }
  }
  return dist;
}

void BM_DecisionRobotFieldFine(benchmark::State& state) {
  Scene& s = scene();
  GridSearcher searcher(fineMask(s));
  const Cell sources[1] = {*s.truth.worldToCell(s.robot)};
  for (auto _ : state) {
    searcher.computeField(sources);
    benchmark::DoNotOptimize(searcher.fieldDistance(sources[0]));
  }
  state.counters["cells"] = static_cast<double>(searcher.lastExpansions());
}
BENCHMARK(BM_DecisionRobotFieldFine)->Unit(benchmark::kMillisecond);

void BM_DecisionRobotFieldFineHeap(benchmark::State& state) {
  Scene& s = scene();
  const GridMask open = fineMask(s);
  const Cell sources[1] = {*s.truth.worldToCell(s.robot)};
  for (auto _ : state) benchmark::DoNotOptimize(heapDijkstra(open, sources[0]));
}
BENCHMARK(BM_DecisionRobotFieldFineHeap)->Unit(benchmark::kMillisecond);

// CPU time of the calling thread (a background re-plan's worker is not the decision cycle's).
double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Scan, assignment, frontiers, distance field and goal choice: what the simulator does once per second. Arg 0:
// the default TourGuidedOptions (map_metric, re-plans for obstructed edges only); Arg 1: map_shortcuts with the 10 s re-plan (one cycle in ten starts a re-plan,
// solved on a worker thread and taken at the next cycle; the others search a slice of the shortcuts); Arg 2: the
// same with the re-plan solved in the cycle (replan_in_background off); Args 3 and 4: the same two with map_metric
// instead of map_shortcuts (the searches from every node still on the tour go with the solve). Counter
// max_cycle_ms: the most
// expensive cycle, CPU time of the decision thread (the Time column includes waiting for the worker, which a
// robot deciding once per second never does).
void BM_DecisionCycle(benchmark::State& state) {
  Scene& s = scene();
  LogOddsMap map = s.map;
  const GridMask blacklist(map.width(), map.height(), 0);
  const int min_cells = 5;
  // The simulator's default preference for frontiers reached through observed space (3 of a coarse cell's 9
  // fine cells may be unknown), so the cycle includes its flood fill.
  const int observed_max_unknown = SimulatorOptions{}.observedMaxUnknownCells(s.planner->factor() * s.planner->factor());
  TourGuidedOptions o;
  const int64_t arg = state.range(0);
  if (arg != 0) o.replan_period_s = 10.0;
  o.map_shortcuts = arg == 1 || arg == 2;
  o.map_metric = arg == 0 || arg >= 3;
  o.replan_in_background = arg != 2 && arg != 4;
  TourGuided strategy(s.graph, o);
  double time_s = s.time_s;
  auto input = [&] { return DecisionInput{map, s.robot, *s.truth.worldToCell(s.robot), 0.0, time_s, nullptr}; };
  strategy.begin(input());
  for (int i = 0; i < 12; ++i, time_s += 1.0) strategy.prepare(input());  // past the first edge checks
  double worst_s = 0.0;
  for (auto _ : state) {
    const double start_s = threadCpuSeconds();
    map.integrateScan(s.walls, s.robot, {});
    time_s += 1.0;
    DecisionInput in = input();
    strategy.prepare(in);
    const std::vector<Frontier> frontiers = reachableFrontiers(map, strategy, *s.planner, in.robot_cell,
                                                               blacklist, min_cells, observed_max_unknown);
    in.frontiers = &frontiers;
    benchmark::DoNotOptimize(strategy.choose(in));
    worst_s = std::max(worst_s, threadCpuSeconds() - start_s);
  }
  state.counters["max_cycle_ms"] = 1e3 * worst_s;
}
BENCHMARK(BM_DecisionCycle)->Arg(0)->Arg(1)->Arg(2)->Arg(3)->Arg(4)->Unit(benchmark::kMillisecond)->Iterations(50);

// The periodic re-plan of issue 15's report runs (map_shortcuts, replan_period_s 10 s) on the half-explored map.
// Baseline (Arg 0, the code before the spread refresh): one re-plan that searches every node's shortcuts (one
// 0.15 m Dijkstra per node through observed free space) and solves the exact TSP over the remaining nodes, all
// in one decision. Arg 1: one period of ten 1 s decisions as prepare() runs them now, the searches spread over
// the nine decisions between two re-plans; counter max_decision_ms is its most expensive decision (what adds to
// that cycle), mean_decision_ms the average (CPU time of the decision thread; the re-plan solved on a worker).
void BM_DecisionPeriodicReplan(benchmark::State& state) {
  Scene& s = scene();
  const bool spread = state.range(0) != 0;
  TourGuidedOptions o;
  o.map_metric = false;
  o.map_shortcuts = true;
  o.replan_period_s = spread ? 10.0 : 0.0;
  TourGuided strategy(s.graph, o);
  double time_s = s.time_s;
  auto in = [&] { return DecisionInput{s.map, s.robot, *s.truth.worldToCell(s.robot), 0.0, time_s, nullptr}; };
  strategy.begin(in());
  double worst_s = 0.0, total_s = 0.0;
  int decisions = 0;
  for (auto _ : state) {
    for (int k = 0; k < (spread ? 10 : 1); ++k) {
      time_s += 1.0;
      const double start_s = threadCpuSeconds();
      if (spread) strategy.prepare(in());
      else strategy.replan(in());
      const double took = threadCpuSeconds() - start_s;
      worst_s = std::max(worst_s, took), total_s += took, ++decisions;
    }
  }
  state.counters["max_decision_ms"] = 1e3 * worst_s;
  state.counters["mean_decision_ms"] = 1e3 * total_s / std::max(1, decisions);
}
BENCHMARK(BM_DecisionPeriodicReplan)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(5);

// What follows the choice: the exact A* path to the farthest reachable frontier goal and its string pulling for
// the next second of driving (SimulatorOptions::smoothing_lookahead_m), timed apart.
void BM_DecisionPathAndSmoothing(benchmark::State& state) {
  Scene& s = scene();
  const GridMask blacklist(s.map.width(), s.map.height(), 0);
  DecisionInput in = s.input();
  const std::vector<Frontier> frontiers = reachableFrontiers(s.map, *s.strategy, *s.planner, in.robot_cell, blacklist, 5);
  const Frontier* far = nullptr;
  for (const Frontier& f : frontiers) {
    if ((far == nullptr || f.distance_m > far->distance_m) && s.planner->path(in.robot_cell, f.goal)) far = &f;
  }
  if (far == nullptr) {
    state.SkipWithError("no frontier with a path");
    return;
  }
  const double res = s.truth.resolution();
  const auto lookahead = static_cast<std::size_t>(SimulatorOptions{}.smoothing_lookahead_m / res);
  std::size_t cells = 0;
  for (auto _ : state) {
    const auto path = s.planner->path(in.robot_cell, far->goal);
    if (!path) break;
    const DrivePath drive = smoothPath(path->cells, [&](Cell c) { return s.planner->traversable(c) && !s.map.isUnknown(c); },
                                       lookahead, 0.5 / res + 1.0);
    cells = path->cells.size();
    benchmark::DoNotOptimize(drive.cells.size());
  }
  state.counters["path_cells"] = static_cast<double>(cells);
}
BENCHMARK(BM_DecisionPathAndSmoothing)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hnav::explore
