#pragma once
/// @file
/// The ladder that the edge-correction tests share: an empty 12 × 6 m map at 0.1 m, nodes 0 (1, 1.5), 1 (5, 1.5),
/// 2 (9, 1.5) below and 3, 4, 5 above them at y = 4.5, rails 0–1–2 and 3–4–5 and 3 m rungs 0–3, 1–4, 2–5 (lengths
/// Euclidean). A wall along y = 3 (row 30) cuts the rungs as it comes into view.

#include <utility>

#include <Eigen/Core>

#include "hnav/core/occupancy_grid.hpp"
#include "hnav/explore/laser.hpp"
#include "hnav/explore/topo_metric_graph.hpp"

namespace hnav::explore::fixture {

/// The free 12 × 6 m ground truth (0.1 m cells).
inline OccupancyGrid ladderTruth() {
  MapMetadata md;
  md.resolution = 0.1;
  return OccupancyGrid(120, 60, md, OccupancyGrid::kFree);
}

/// The ladder graph.
inline TopoMetricGraph ladderGraph() {
  TopoMetricGraph g;
  const Eigen::Vector2d at[6] = {{1, 1.5}, {5, 1.5}, {9, 1.5}, {1, 4.5}, {5, 4.5}, {9, 4.5}};
  for (int i = 0; i < 6; ++i) g.addNode({i, at[i], NodeLabel::kExplore, ""});
  for (const auto& [a, b] : {std::pair{0, 1}, {1, 2}, {3, 4}, {4, 5}, {0, 3}, {1, 4}, {2, 5}}) g.addEdge(a, b, -1.0);
  return g;
}

/// Marks cells x0 ≤ x < x1 of row 30 (y = 3 m) occupied on the robot's map.
inline void ladderWall(LogOddsMap& map, int x0, int x1) {
  for (int x = x0; x < x1; ++x) map.assignState({x, 30}, OccupancyGrid::kOccupied);
}

}  // namespace hnav::explore::fixture
