#pragma once
/// @file
/// Drafting a topo-metric graph from a floor-plan-like map, for a person to review and correct: nodes at
/// clearance maxima of the robot's free space (room centres, corridor middles) thinned to a spacing, extra nodes
/// where the free space is still far from every node (geodesic k-centre), and an edge wherever the regions of
/// two nodes (nearest node by path, one multi-source Dijkstra) touch.

#include <string>

#include "hnav/core/occupancy_grid.hpp"
#include "hnav/explore/topo_metric_graph.hpp"

namespace hnav::explore {

/// Options of draftGraph(). Metres.
struct GraphDraftOptions {
  double robot_radius_m = 0.2;    ///< free space is what a robot of this radius can reach
  double spacing_m = 3.0;         ///< nodes are at least this far apart (more in wide rooms)
  double coverage_m = 3.5;        ///< every reachable cell ends within this path distance of a node
  double min_clearance_m = 0.35;  ///< clearance-maximum nodes need this distance to walls
  int min_contact_cells = 3;      ///< two regions touching along fewer cells get no edge (slits, noise)

  /// True when the options are usable (spacing and coverage in [0.1, 1e4] m, radius and clearance in [0, 100] m,
  /// min_contact_cells ≥ 1); otherwise false with the reason in *error.
  bool isValid(std::string* error) const;
};

/// Drafts a graph of the largest connected free region of `map` (only free cells are free). Node ids are 0…n-1,
/// all explore-nodes. Throws InputError when the options are invalid or the map has no free region.
TopoMetricGraph draftGraph(const OccupancyGrid& map, const GraphDraftOptions& options = {});

}  // namespace hnav::explore
