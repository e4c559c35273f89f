// Benchmarks for hnav/core graph search, grid search and the distance transform.
//   bench_core --benchmark_filter='Grid|Edt|Johnson|AllPairs'
// Grids are 900 × 850 (the size of the Intel map, 888 × 848) with 20 % random obstacle cells unless noted.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "hnav/core/distance_transform.hpp"
#include "hnav/core/graph.hpp"
#include "hnav/core/grid_search.hpp"

namespace hnav {
namespace {

constexpr int kWidth = 900;
constexpr int kHeight = 850;

GridMask randomTraversable(int width, int height, double blocked_fraction, unsigned seed) {
  std::mt19937 rng(seed);
  std::bernoulli_distribution blocked(blocked_fraction);
  GridMask mask(width, height, 1);
  for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = blocked(rng) ? 0 : 1;
  return mask;
}

/// The big benchmark grid with a far-apart start and goal that are connected.
struct GridScenario {
  GridMask traversable;
  Cell start;
  Cell goal;
};

const GridScenario& scenario() {
  static const GridScenario s = [] {
    GridScenario out{randomTraversable(kWidth, kHeight, 0.2, 1), Cell{5, 5}, Cell{kWidth - 6, kHeight - 6}};
    out.traversable[out.start] = 1;
    const std::vector<Cell> sources = {out.start};
    const Grid2D<double> field = gridDijkstra(out.traversable, sources);
    // Walk the goal back along the diagonal until it is reachable.
    while (!(field[out.goal] < std::numeric_limits<double>::infinity())) {
      --out.goal.x;
      --out.goal.y;
    }
    return out;
  }();
  return s;
}

/// Full-grid single-source Dijkstra: what a distance field from the robot costs.
void BM_GridDijkstra(benchmark::State& state) {
  const GridScenario& s = scenario();
  GridSearcher searcher(s.traversable);
  const std::vector<Cell> sources = {s.start};
  for (auto _ : state) benchmark::DoNotOptimize(searcher.dijkstra(sources));
  state.counters["expanded"] = static_cast<double>(searcher.lastExpansions());
}
BENCHMARK(BM_GridDijkstra)->Unit(benchmark::kMillisecond);

/// Multi-source Dijkstra with nearest-source labels (ch. 3: frontiers to graph nodes), 64 sources.
void BM_GridDijkstraMultiSourceLabels(benchmark::State& state) {
  const GridScenario& s = scenario();
  GridSearcher searcher(s.traversable);
  std::mt19937 rng(3);
  std::vector<Cell> sources;
  while (sources.size() < 64) {
    const Cell c{static_cast<int>(rng() % kWidth), static_cast<int>(rng() % kHeight)};
    if (s.traversable[c] != 0) sources.push_back(c);
  }
  Grid2D<int> label;
  for (auto _ : state) benchmark::DoNotOptimize(searcher.dijkstra(sources, &label));
}
BENCHMARK(BM_GridDijkstraMultiSourceLabels)->Unit(benchmark::kMillisecond);

/// A* corner to corner, reusing the searcher's buffers (the planner's case).
void BM_GridAStarCornerToCorner(benchmark::State& state) {
  const GridScenario& s = scenario();
  GridSearcher searcher(s.traversable);
  for (auto _ : state) benchmark::DoNotOptimize(searcher.aStar(s.start, s.goal));
  state.counters["expanded"] = static_cast<double>(searcher.lastExpansions());
}
BENCHMARK(BM_GridAStarCornerToCorner)->Unit(benchmark::kMillisecond);

/// A* between random connected pairs (mean over 32 queries per iteration): the typical planning query.
void BM_GridAStarRandomPairs(benchmark::State& state) {
  const GridScenario& s = scenario();
  GridSearcher searcher(s.traversable);
  const std::vector<Cell> sources = {s.start};
  const Grid2D<double> reach = gridDijkstra(s.traversable, sources);
  std::mt19937 rng(9);
  std::vector<Cell> cells;
  while (cells.size() < 64) {
    const Cell c{static_cast<int>(rng() % kWidth), static_cast<int>(rng() % kHeight)};
    if (reach[c] < std::numeric_limits<double>::infinity()) cells.push_back(c);
  }
  for (auto _ : state) {
    for (std::size_t i = 0; i < cells.size(); i += 2) benchmark::DoNotOptimize(searcher.aStar(cells[i], cells[i + 1]));
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(cells.size() / 2));
}
BENCHMARK(BM_GridAStarRandomPairs)->Unit(benchmark::kMillisecond);

/// The free function gridAStar: includes copying the mask into a fresh searcher.
void BM_GridAStarFreeFunction(benchmark::State& state) {
  const GridScenario& s = scenario();
  for (auto _ : state) benchmark::DoNotOptimize(gridAStar(s.traversable, s.start, s.goal));
}
BENCHMARK(BM_GridAStarFreeFunction)->Unit(benchmark::kMillisecond);

/// Obstacles (1 = obstacle) on a 900 × 850 grid shrunk by `divisor`, `percent` % of the cells: at 20 % and
/// divisor 1 they are exactly the blocked cells of the grid-search scenario (same seed).
GridMask randomObstacles(int divisor, int percent) {
  GridMask mask = randomTraversable(kWidth / divisor, kHeight / divisor, percent / 100.0, 1);
  for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = mask[i] != 0 ? 0 : 1;
  return mask;
}

/// Felzenszwalb–Huttenlocher EDT. Arguments: divisor of the side (1 = 900 × 850, 10 = 90 × 85), obstacle %.
void BM_EdtFelzenszwalb(benchmark::State& state) {
  const GridMask obstacles = randomObstacles(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  for (auto _ : state) benchmark::DoNotOptimize(euclideanDistanceTransform(obstacles));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(obstacles.size()));
}
BENCHMARK(BM_EdtFelzenszwalb)
    ->Args({1, 20})
    ->Args({1, 2})
    ->Args({10, 20})
    ->Args({10, 2})
    ->Unit(benchmark::kMillisecond);

/// Naive baseline: every cell against every obstacle cell, O(cells · obstacles), on the 90 × 85 grid only.
void BM_EdtNaive(benchmark::State& state) {
  const GridMask obstacles = randomObstacles(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  std::vector<Cell> sites;
  for (int y = 0; y < obstacles.height(); ++y) {
    for (int x = 0; x < obstacles.width(); ++x) {
      if (obstacles(x, y) != 0) sites.push_back(Cell{x, y});
    }
  }
  for (auto _ : state) {
    Grid2D<float> out(obstacles.width(), obstacles.height());
    for (int y = 0; y < obstacles.height(); ++y) {
      for (int x = 0; x < obstacles.width(); ++x) {
        int best = std::numeric_limits<int>::max();
        for (const Cell& c : sites) best = std::min(best, (x - c.x) * (x - c.x) + (y - c.y) * (y - c.y));
        out(x, y) = std::sqrt(static_cast<float>(best));
      }
    }
    benchmark::DoNotOptimize(out);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(obstacles.size()));
}
BENCHMARK(BM_EdtNaive)->Args({10, 20})->Args({10, 2})->Unit(benchmark::kMillisecond);

/// A random sparse directed graph: n nodes, about `degree` out-edges each, weights in [0, 10) or, with
/// `negative`, shifted by node potentials so some are negative but no cycle is.
Graph randomGraph(int n, int degree, bool negative) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> phi(static_cast<std::size_t>(n), 0.0);
  if (negative) {
    for (double& p : phi) p = 20.0 * unit(rng);
  }
  Graph graph(n);
  for (int u = 0; u < n; ++u) {
    for (int k = 0; k < degree; ++k) {
      const int v = static_cast<int>(rng() % static_cast<unsigned>(n));
      graph.addEdge(u, v, 10.0 * unit(rng) + phi[static_cast<std::size_t>(v)] - phi[static_cast<std::size_t>(u)]);
    }
  }
  return graph;
}

void BM_JohnsonAllPairs(benchmark::State& state) {
  const Graph graph = randomGraph(static_cast<int>(state.range(0)), 6, false);
  for (auto _ : state) benchmark::DoNotOptimize(johnsonAllPairs(graph));
}
BENCHMARK(BM_JohnsonAllPairs)->Arg(100)->Arg(400)->Unit(benchmark::kMillisecond);

void BM_JohnsonAllPairsNegativeEdges(benchmark::State& state) {
  const Graph graph = randomGraph(static_cast<int>(state.range(0)), 6, true);
  for (auto _ : state) benchmark::DoNotOptimize(johnsonAllPairs(graph));
}
BENCHMARK(BM_JohnsonAllPairsNegativeEdges)->Arg(100)->Arg(400)->Unit(benchmark::kMillisecond);

/// Baseline for Johnson on non-negative weights: the public single-source dijkstra() from every node.
void BM_AllPairsByRepeatedDijkstra(benchmark::State& state) {
  const Graph graph = randomGraph(static_cast<int>(state.range(0)), 6, false);
  for (auto _ : state) {
    for (int u = 0; u < graph.numNodes(); ++u) benchmark::DoNotOptimize(dijkstra(graph, u));
  }
}
BENCHMARK(BM_AllPairsByRepeatedDijkstra)->Arg(100)->Arg(400)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hnav

