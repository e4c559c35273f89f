// One decision cycle of the exploration simulator (ch. 3.4.4) on an Intel-sized generated building at 0.05 m
// (880 × 840 cells): laser scan into the log-odds map, coarse frontier assignment at 0.15 m, frontier detection,
// the robot's distance field, and all of them together.
//   bench_explore --benchmark_filter=Decision

#include <benchmark/benchmark.h>

#include <vector>

#include "hnav/core/floor_plan.hpp"
#include "hnav/core/grid_search.hpp"
#include "hnav/explore/frontier.hpp"
#include "hnav/explore/laser.hpp"
#include "hnav/explore/topo_metric_graph.hpp"

namespace hnav::explore {
namespace {

// A building half seen: scans from every other room's anchor.
struct Scene {
  FloorPlan plan;
  GridMask walls;
  LogOddsMap map;
  TopoMetricGraph graph;
  Scene() : plan(makePlan()), walls(plan.map.obstacleMask()), map(plan.map), graph(graphFromFloorPlan(plan)) {
    for (std::size_t i = 0; i < plan.rooms.size(); i += 2) map.integrateScan(walls, plan.rooms[i].anchor(), {});
  }
  static FloorPlan makePlan() {
    FloorPlanOptions o;
    o.width_m = 43.0;
    o.height_m = 41.0;
    o.resolution = 0.05;
    return generateFloorPlan(o);
  }
  Cell robotCell() const { return *plan.map.worldToCell(plan.rooms.front().anchor()); }
};

const Scene& scene() {
  static const Scene s;
  return s;
}

FrontierAssigner makeAssigner(const Scene& s) {
  const auto& md = s.plan.map.metadata();
  return FrontierAssigner(s.map.width(), s.map.height(), md.resolution, {md.origin.x, md.origin.y}, 0.15,
                          s.graph.positions());
}

GridMask planningMask(const Scene& s) {
  GridMask m(s.map.width(), s.map.height(), 1);
  for (std::size_t i = 0; i < m.size(); ++i) m[i] = s.map.isOccupied(m.cellOf(i)) ? 0 : 1;
  return m;
}

void BM_DecisionScan(benchmark::State& state) {
  const Scene& s = scene();
  LogOddsMap map = s.map;
  for (auto _ : state) benchmark::DoNotOptimize(map.integrateScan(s.walls, s.plan.rooms[1].anchor(), {}));
}
BENCHMARK(BM_DecisionScan)->Unit(benchmark::kMillisecond);

void BM_DecisionAssignment(benchmark::State& state) {
  const Scene& s = scene();
  FrontierAssigner assigner = makeAssigner(s);
  for (auto _ : state) {
    assigner.update(s.map);
    benchmark::DoNotOptimize(assigner.fineLabels());
  }
}
BENCHMARK(BM_DecisionAssignment)->Unit(benchmark::kMillisecond);

void BM_DecisionFrontiers(benchmark::State& state) {
  const Scene& s = scene();
  FrontierAssigner assigner = makeAssigner(s);
  assigner.update(s.map);
  const Grid2D<int> labels = assigner.fineLabels();
  for (auto _ : state) benchmark::DoNotOptimize(detectFrontiers(s.map, labels, 5));
}
BENCHMARK(BM_DecisionFrontiers)->Unit(benchmark::kMillisecond);

void BM_DecisionRobotField(benchmark::State& state) {
  const Scene& s = scene();
  const GridMask mask = planningMask(s);
  const Cell sources[1] = {s.robotCell()};
  for (auto _ : state) benchmark::DoNotOptimize(gridDijkstra(mask, sources));
}
BENCHMARK(BM_DecisionRobotField)->Unit(benchmark::kMillisecond);

// Scan, assignment, frontiers, distance field and goal choice: what the simulator does once per second.
void BM_DecisionCycle(benchmark::State& state) {
  const Scene& s = scene();
  LogOddsMap map = s.map;
  FrontierAssigner assigner = makeAssigner(s);
  const GridMask mask = planningMask(s);
  const Cell sources[1] = {s.robotCell()};
  for (auto _ : state) {
    map.integrateScan(s.walls, s.plan.rooms[1].anchor(), {});
    assigner.update(map);
    const std::vector<Frontier> frontiers = detectFrontiers(map, assigner.fineLabels(), 5);
    const Grid2D<double> field = gridDijkstra(mask, sources);
    double best = 1e300;
    for (const Frontier& f : frontiers) {
      for (const Cell& c : f.cells) best = std::min(best, field[c]);
    }
    benchmark::DoNotOptimize(best);
  }
}
BENCHMARK(BM_DecisionCycle)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hnav::explore
