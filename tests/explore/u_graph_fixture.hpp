#pragma once
/// @file
/// The small U-shaped graph and hand-made frontiers that the TourGuided choice tests share (0.1 m cells).

#include <Eigen/Core>

#include "hnav/core/occupancy_grid.hpp"
#include "hnav/explore/frontier.hpp"
#include "hnav/explore/laser.hpp"
#include "hnav/explore/strategy.hpp"
#include "hnav/explore/topo_metric_graph.hpp"

namespace hnav::explore::fixture {

/// A U of 4 m legs: 0 (1, 1) – 1 (5, 1) – 2 (5, 5) – 3 (1, 5), and a 5 m edge 3–0 that closes it. The open tour
/// from 0 is 0 → 1 → 2 → 3 (12 m; the other way round is 13 m), so d = 0, 4, 8, 12.
inline TopoMetricGraph uGraph() {
  TopoMetricGraph g;
  const Eigen::Vector2d at[4] = {{1, 1}, {5, 1}, {5, 5}, {1, 5}};
  for (int i = 0; i < 4; ++i) g.addNode({i, at[i], NodeLabel::kExplore, ""});
  g.addEdge(0, 1, 4.0);
  g.addEdge(1, 2, 4.0);
  g.addEdge(2, 3, 4.0);
  g.addEdge(3, 0, 5.0);
  return g;
}

/// A one-cell frontier of `node` at `centroid` (metres, 0.1 m cells), `distance_m` from the robot.
inline Frontier frontierAt(int node, double distance_m, Eigen::Vector2d centroid) {
  Frontier f;
  f.goal = {static_cast<int>(centroid.x() / 0.1), static_cast<int>(centroid.y() / 0.1)};
  f.cells = {f.goal};
  f.node = node;
  f.distance_m = distance_m;
  f.centroid = centroid;
  return f;
}

/// A 6 × 6 m map of 0.1 m cells, all free in truth and nothing observed yet.
inline LogOddsMap unknownMap() {
  MapMetadata md;
  md.resolution = 0.1;
  return LogOddsMap(OccupancyGrid(60, 60, md, OccupancyGrid::kFree));
}

/// TourGuided options for an open tour without edge checks, so that only the frontier choice acts.
inline TourGuidedOptions openTourNoReplan() {
  TourGuidedOptions options;
  options.tour.return_to_start = false;
  options.replan = false;
  return options;
}

}  // namespace hnav::explore::fixture
