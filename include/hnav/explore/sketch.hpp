#pragma once
/// @file
/// A seeded model of a person sketching the topo-metric graph of ch. 3.3.1 on a floor plan: one node per room
/// (near its centre) and per place in front of a door or at a junction of corridors, straight lines between a
/// room's node and the corridor node in front of its door (they cross walls, as a person's lines do), some lines
/// forgotten and some drawn between rooms that are not connected, every node placed with some error, and every
/// length the Euclidean distance between the drawn nodes (so it underestimates the walk).

#include <cstdint>
#include <string>

#include "hnav/core/floor_plan.hpp"
#include "hnav/explore/topo_metric_graph.hpp"

namespace hnav::explore {

/// How carefully the person sketches.
struct SketchOptions {
  double position_sigma_m = 0.5;          ///< Gaussian error of every node position, metres
  double missing_edge_probability = 0.05; ///< each line is forgotten with this chance (never disconnecting)
  double extra_edge_probability = 0.05;   ///< each node gets a line to a nearby unconnected node with this chance
  double extra_edge_max_m = 6.0;          ///< extra lines join nodes at most this far apart
  double front_depth_m = 1.5;             ///< a door's corridor node lies this far in (at most mid-corridor)
  double merge_m = 1.2;                   ///< door nodes in one corridor closer than this become one node

  /// True when every field is in range (sigma in [0, 100] m, probabilities in [0, 1], lengths in (0, 100]).
  bool isValid(std::string* why) const;
};

/// The graph a careful person would draw for a generated building (no noise, nothing missing): a node at each
/// room's centre (rooms with corridor = false), a node in front of each door of a corridor or hall, one at each
/// junction where corridors overlap, consecutive nodes of a corridor joined along its long axis, a room's node
/// joined to the corridor nodes in front of its doors and to the rooms it shares a door with. Lengths Euclidean.
TopoMetricGraph idealSketch(const FloorPlan& plan, const SketchOptions& options = {});

/// The person's errors applied to a graph (an ideal sketch or a shipped hand-made graph): node positions moved
/// by Gaussian noise (kept inside `map`), lines forgotten as long as the explore-nodes stay connected, extra
/// lines between nearby nodes, all lengths Euclidean. Seeded; throws InputError when !options.isValid().
TopoMetricGraph sketchGraph(const TopoMetricGraph& graph, const OccupancyGrid& map, const SketchOptions& options,
                            std::uint64_t seed);

}  // namespace hnav::explore
