// Tests for hnav/core/grid_search.hpp. The reference is the generic Graph Dijkstra (itself checked against
// Floyd–Warshall in test_graph.cpp) on a graph built here from the mask, move by move.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

#include "hnav/core/graph.hpp"
#include "hnav/core/grid_search.hpp"

namespace hnav {
namespace {

constexpr double kInfCost = std::numeric_limits<double>::infinity();
constexpr double kTol = 1e-9;

GridMask randomMask(std::mt19937& rng, int width, int height, double blocked_fraction) {
  GridMask mask(width, height, 1);
  std::bernoulli_distribution blocked(blocked_fraction);
  for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = blocked(rng) ? 0 : 1;
  return mask;
}

bool isOpen(const GridMask& mask, int x, int y) { return mask.inBounds(x, y) && mask(x, y) != 0; }

/// Whether one step a → b is a legal 8-connected move on `mask` (no corner cutting).
bool legalMove(const GridMask& mask, Cell a, Cell b) {
  const int dx = b.x - a.x;
  const int dy = b.y - a.y;
  if (std::abs(dx) > 1 || std::abs(dy) > 1 || (dx == 0 && dy == 0)) return false;
  if (!isOpen(mask, a.x, a.y) || !isOpen(mask, b.x, b.y)) return false;
  if (dx != 0 && dy != 0) return isOpen(mask, a.x + dx, a.y) && isOpen(mask, a.x, a.y + dy);
  return true;
}

/// The grid as a Graph: one node per cell (row-major index), one edge per legal move.
Graph gridGraph(const GridMask& mask) {
  Graph graph(static_cast<int>(mask.size()));
  for (int y = 0; y < mask.height(); ++y) {
    for (int x = 0; x < mask.width(); ++x) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const Cell a{x, y};
          const Cell b{x + dx, y + dy};
          if (!legalMove(mask, a, b)) continue;
          graph.addEdge(static_cast<int>(mask.index(a)), static_cast<int>(mask.index(b)),
                        dx != 0 && dy != 0 ? std::sqrt(2.0) : 1.0);
        }
      }
    }
  }
  return graph;
}

/// Checks that `path` goes from a to b by legal moves and that its length is the sum of its steps.
void expectValidPath(const GridMask& mask, const GridPath& path, Cell a, Cell b) {
  ASSERT_FALSE(path.cells.empty());
  EXPECT_EQ(path.cells.front(), a);
  EXPECT_EQ(path.cells.back(), b);
  double sum = 0.0;
  for (std::size_t i = 1; i < path.cells.size(); ++i) {
    const Cell p = path.cells[i - 1];
    const Cell q = path.cells[i];
    ASSERT_TRUE(legalMove(mask, p, q)) << "(" << p.x << "," << p.y << ") -> (" << q.x << "," << q.y << ")";
    sum += (p.x != q.x && p.y != q.y) ? std::sqrt(2.0) : 1.0;
  }
  EXPECT_NEAR(sum, path.length_cells, kTol);
}

Cell randomCell(std::mt19937& rng, const GridMask& mask) {
  return Cell{static_cast<int>(rng() % static_cast<unsigned>(mask.width())),
              static_cast<int>(rng() % static_cast<unsigned>(mask.height()))};
}

TEST(GridSearch, EmptyGridDistancesAreOctile) {
  const GridMask mask(12, 7, 1);
  const Cell source{3, 2};
  const std::vector<Cell> sources = {source};
  const Grid2D<double> d = gridDijkstra(mask, sources);
  for (int y = 0; y < 7; ++y) {
    for (int x = 0; x < 12; ++x) EXPECT_NEAR(d(x, y), octileDistance(source, Cell{x, y}), kTol);
  }
  EXPECT_NEAR(octileDistance(Cell{0, 0}, Cell{3, 1}), 2.0 + std::sqrt(2.0), kTol);
}

TEST(GridSearch, DijkstraMatchesGraphDijkstraOnRandomGrids) {
  std::mt19937 rng(42);
  const std::vector<std::pair<int, int>> sizes = {{1, 1}, {1, 17}, {23, 1}, {9, 9}, {31, 20}, {40, 37}};
  for (const auto& [w, h] : sizes) {
    for (double blocked : {0.0, 0.2, 0.4}) {
      const GridMask mask = randomMask(rng, w, h, blocked);
      const Graph graph = gridGraph(mask);
      std::vector<Cell> sources;
      const int count = 1 + static_cast<int>(rng() % 4);
      for (int i = 0; i < count; ++i) sources.push_back(randomCell(rng, mask));
      std::vector<int> source_nodes;
      for (const Cell& c : sources) {
        if (mask[c] != 0) source_nodes.push_back(static_cast<int>(mask.index(c)));
      }
      const ShortestPaths reference = dijkstra(graph, source_nodes);
      Grid2D<int> label;
      const Grid2D<double> d = gridDijkstra(mask, sources, &label);
      ASSERT_EQ(d.width(), w);
      ASSERT_EQ(label.height(), h);
      // Per-source reference fields, to check that each label names a nearest source.
      std::vector<Grid2D<double>> single;
      for (const Cell& c : sources) single.push_back(gridDijkstra(mask, std::vector<Cell>{c}));
      for (std::size_t i = 0; i < mask.size(); ++i) {
        const double expected = reference.distance[i];
        if (expected == kInfCost) {
          EXPECT_EQ(d[i], kInfCost);
          EXPECT_EQ(label[i], -1);
          continue;
        }
        EXPECT_NEAR(d[i], expected, kTol);
        ASSERT_GE(label[i], 0);
        ASSERT_LT(label[i], static_cast<int>(sources.size()));
        EXPECT_NEAR(single[static_cast<std::size_t>(label[i])][i], expected, kTol);
        for (const auto& s : single) EXPECT_GE(s[i], expected - kTol);
      }
    }
  }
}

TEST(GridSearch, BlockedSourcesAreIgnoredAndOutsideSourcesThrow) {
  GridMask mask(5, 1, 1);
  mask(2, 0) = 0;
  Grid2D<int> label;
  const std::vector<Cell> sources = {Cell{2, 0}, Cell{4, 0}};
  const Grid2D<double> d = gridDijkstra(mask, sources, &label);
  EXPECT_EQ(d(2, 0), kInfCost);
  EXPECT_EQ(label(2, 0), -1);
  EXPECT_EQ(d(0, 0), kInfCost);  // cut off by the wall
  EXPECT_DOUBLE_EQ(d(3, 0), 1.0);
  EXPECT_EQ(label(3, 0), 1);
  const std::vector<Cell> outside = {Cell{5, 0}};
  EXPECT_THROW(gridDijkstra(mask, outside), std::logic_error);
  const Grid2D<double> none = gridDijkstra(mask, std::span<const Cell>{});
  for (std::size_t i = 0; i < none.size(); ++i) EXPECT_EQ(none[i], kInfCost);
}

TEST(GridSearch, CornerCuttingIsRefused) {
  // . #      (0,1) blocked, (1,0) blocked: the diagonal (0,0) -> (1,1) squeezes between two walls.
  // # .
  GridMask pinch(2, 2, 1);
  pinch(1, 0) = 0;
  pinch(0, 1) = 0;
  EXPECT_FALSE(gridAStar(pinch, Cell{0, 0}, Cell{1, 1}).has_value());
  EXPECT_EQ(gridDijkstra(pinch, std::vector<Cell>{Cell{0, 0}})(1, 1), kInfCost);

  // One wall beside the diagonal is enough to forbid it: the path goes around, length 2, not √2.
  GridMask corner(2, 2, 1);
  corner(1, 0) = 0;
  const auto path = gridAStar(corner, Cell{0, 0}, Cell{1, 1});
  ASSERT_TRUE(path.has_value());
  EXPECT_NEAR(path->length_cells, 2.0, kTol);
  EXPECT_EQ(path->cells.size(), 3U);
  expectValidPath(corner, *path, Cell{0, 0}, Cell{1, 1});
  EXPECT_NEAR(gridDijkstra(corner, std::vector<Cell>{Cell{0, 0}})(1, 1), 2.0, kTol);
}

TEST(GridSearch, AStarEqualsDijkstraOnRandomGrids) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 12; ++trial) {
    const int w = 5 + static_cast<int>(rng() % 60);
    const int h = 1 + static_cast<int>(rng() % 50);
    const GridMask mask = randomMask(rng, w, h, 0.1 * (trial % 5));
    GridSearcher searcher(mask);
    for (int query = 0; query < 25; ++query) {
      const Cell a = randomCell(rng, mask);
      const Cell b = randomCell(rng, mask);
      const Grid2D<double> field = gridDijkstra(mask, std::vector<Cell>{a});
      const auto path = searcher.aStar(a, b);
      const auto fresh = gridAStar(mask, a, b);
      ASSERT_EQ(path.has_value(), fresh.has_value());
      if (field[b] == kInfCost) {
        EXPECT_FALSE(path.has_value());
        continue;
      }
      ASSERT_TRUE(path.has_value());
      EXPECT_NEAR(path->length_cells, field[b], kTol);
      EXPECT_NEAR(fresh->length_cells, field[b], kTol);
      expectValidPath(mask, *path, a, b);
      // Never shorter than the straight line between the cell centres, nor than the octile distance.
      EXPECT_GE(path->length_cells + kTol, std::hypot(b.x - a.x, b.y - a.y));
      EXPECT_GE(path->length_cells + kTol, octileDistance(a, b));
    }
  }
}

TEST(GridSearch, AStarEdgeCases) {
  GridMask mask(4, 3, 1);
  mask(3, 2) = 0;
  const auto same = gridAStar(mask, Cell{1, 1}, Cell{1, 1});
  ASSERT_TRUE(same.has_value());
  EXPECT_EQ(same->cells, (std::vector<Cell>{Cell{1, 1}}));
  EXPECT_EQ(same->length_cells, 0.0);
  EXPECT_FALSE(gridAStar(mask, Cell{0, 0}, Cell{3, 2}).has_value());  // blocked goal
  EXPECT_FALSE(gridAStar(mask, Cell{3, 2}, Cell{0, 0}).has_value());  // blocked start
  EXPECT_THROW(gridAStar(mask, Cell{-1, 0}, Cell{0, 0}), std::logic_error);
  EXPECT_THROW(gridAStar(mask, Cell{0, 0}, Cell{4, 0}), std::logic_error);
  EXPECT_THROW(gridAStar(mask, Cell{0, 0}, Cell{0, 3}), std::logic_error);
  const GridMask empty;
  EXPECT_THROW(gridAStar(empty, Cell{0, 0}, Cell{0, 0}), std::logic_error);
  EXPECT_EQ(gridDijkstra(empty, std::span<const Cell>{}).size(), 0U);
}

TEST(GridSearch, AStarAroundAWall) {
  // A vertical wall at x = 10 from y = 0 to y = 18 on a 21 × 20 grid; the gap is at the top row.
  GridMask mask(21, 20, 1);
  for (int y = 0; y < 19; ++y) mask(10, y) = 0;
  GridSearcher searcher(mask);
  const auto path = searcher.aStar(Cell{0, 0}, Cell{20, 0});
  ASSERT_TRUE(path.has_value());
  expectValidPath(mask, *path, Cell{0, 0}, Cell{20, 0});
  // (0,0) -> (9,19) is octile 10 + 9√2, then (9,19) -> (11,19) through the gap is 2 (the diagonals into the gap
  // would cut the wall's corner), then 10 + 9√2 down to (20,0).
  EXPECT_NEAR(path->length_cells, 2.0 * (10.0 + 9.0 * std::sqrt(2.0)) + 2.0, kTol);
  EXPECT_GT(searcher.lastExpansions(), 0U);
  GridSearcher moved(std::move(searcher));  // buffers travel with a move
  const auto again = moved.aStar(Cell{20, 0}, Cell{0, 0});
  ASSERT_TRUE(again.has_value());
  EXPECT_NEAR(again->length_cells, path->length_cells, kTol);
}

TEST(GridSearch, DescendingTheFieldGivesShortestPathsToTheNearestSource) {
  std::mt19937 rng(99);
  for (int trial = 0; trial < 8; ++trial) {
    const GridMask mask = randomMask(rng, 30 + trial, 25, 0.25);
    std::vector<Cell> sources = {randomCell(rng, mask), randomCell(rng, mask), randomCell(rng, mask)};
    Grid2D<int> label;
    const Grid2D<double> field = gridDijkstra(mask, sources, &label);
    for (int query = 0; query < 30; ++query) {
      const Cell from = randomCell(rng, mask);
      const auto path = descendDistanceField(mask, field, from);
      if (field[from] == kInfCost) {
        EXPECT_FALSE(path.has_value());
        continue;
      }
      ASSERT_TRUE(path.has_value());
      EXPECT_NEAR(path->length_cells, field[from], kTol);
      const Cell end = path->cells.back();
      EXPECT_EQ(field[end], 0.0);
      EXPECT_NE(std::find(sources.begin(), sources.end(), end), sources.end());
      expectValidPath(mask, *path, from, end);
    }
  }
  const GridMask mask(3, 3, 1);
  EXPECT_THROW(descendDistanceField(mask, Grid2D<double>(2, 3, 0.0), Cell{0, 0}), std::logic_error);
  EXPECT_THROW(descendDistanceField(mask, Grid2D<double>(3, 3, 1.0), Cell{0, 0}), std::logic_error);
}

}  // namespace
}  // namespace hnav

namespace hnav {
namespace {

// The field kept in the searcher equals the reference distances, follows mask edits, and fieldPath gives legal
// shortest paths from the source.
TEST(GridSearch, KeptFieldFollowsMaskEditsAndGivesShortestPaths) {
  std::mt19937 rng(7);
  for (int round = 0; round < 6; ++round) {
    GridMask mask = randomMask(rng, 30, 25, 0.25);
    GridSearcher searcher(mask);
    // Block a few more cells in both the mask and the searcher.
    for (int i = 0; i < 40; ++i) {
      const Cell c = randomCell(rng, mask);
      mask[c] = 0;
      searcher.setTraversable(c, false);
    }
    const Cell source = randomCell(rng, mask);
    mask[source] = 1;
    searcher.setTraversable(source, true);
    const Cell sources[1] = {source};
    searcher.computeField(sources);
    const ShortestPaths reference = dijkstra(gridGraph(mask), std::vector<int>{static_cast<int>(mask.index(source))});
    for (std::size_t i = 0; i < mask.size(); ++i) {
      const Cell c = mask.cellOf(i);
      const double expected = reference.distance[i];
      if (expected == kInfCost) {
        EXPECT_EQ(searcher.fieldDistance(c), kInfCost);
        EXPECT_FALSE(searcher.fieldPath(c).has_value());
        continue;
      }
      ASSERT_NEAR(searcher.fieldDistance(c), expected, kTol);
      const auto path = searcher.fieldPath(c);
      ASSERT_TRUE(path.has_value());
      expectValidPath(mask, *path, source, c);
      EXPECT_NEAR(path->length_cells, expected, kTol);
    }
    EXPECT_EQ(searcher.fieldDistance(Cell{-1, 0}), kInfCost);
    searcher.setTraversable(source, false);  // an edit makes the field stale
    EXPECT_EQ(searcher.fieldDistance(source), kInfCost);
  }
}

}  // namespace
}  // namespace hnav
