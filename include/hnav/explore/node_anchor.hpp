#pragma once
/// @file
/// Re-anchoring sketched nodes on the map as it becomes known (TourGuidedOptions::anchor_radius_m): a node a
/// person drew a metre off (in a wall, in the neighbouring room or in the corridor beside its room) contradicts
/// its own lines once the walls around it are seen — the walk to its neighbours is far longer than drawn. It is
/// moved to the cell near its drawn position where most of its lines are walkable as drawn.

#include <span>
#include <vector>

#include "hnav/core/grid.hpp"
#include "hnav/explore/topo_metric_graph.hpp"

namespace hnav::explore {

/// When a line counts as walkable as drawn, and how far a node may move (metres; cells of `cell_m` metres).
struct AnchorRule {
  double radius_m = 2.0;       ///< largest move from the drawn position
  double detour_factor = 2.0;  ///< a line holds when its path on the map is at most factor · drawn length + slack
  double slack_m = 1.0;
  double cell_m = 0.15;        ///< side of the cells of `open`
};

/// The cell each node is anchored at, given the traversable cells `open` (1 = free or unknown), each node's
/// `drawn` cell and `current` cell, and the person's lines `drawn_edges` (their drawn lengths). A node stays
/// where it is unless at least half of its lines fail at its current cell (the path to the neighbour's current
/// cell is missing or longer than the rule allows); then it moves to the open cell within radius_m of its drawn
/// cell where the most of its lines hold (ties: nearest the drawn cell), when that is more than hold now. The
/// most contradicted nodes are judged first (share of failing lines, then the more lines), each against the
/// others' cells as moved so far, so a room node does not follow a misplaced corridor node into the wrong room.
/// Throws std::logic_error when sizes do not match or an edge names an unknown node.
std::vector<Cell> anchorNodes(const GridMask& open, std::span<const Cell> drawn, std::span<const Cell> current,
                              std::span<const GraphEdge> drawn_edges, const AnchorRule& rule);

/// The wall-side rule (TourGuidedOptions::wall_side_radius_m): a node whose drawn lines mostly reach it through a
/// wall already seen close to it was drawn across that wall (a hall's door node drawn into the room, a room's node
/// into the next room). `blocked` marks the cells seen occupied (1). For each node with at least two lines, each
/// line is followed straight from the node towards its other end (cells of `current`); it crosses a seen wall
/// near the node when a blocked cell lies within radius_m of the node on it, and the line then comes from the
/// first cell past that wall that is not blocked. When more than half of the node's lines cross a wall near it,
/// the node moves to the mean of those cells (lines along a straight wall from both sides: right across it).
/// Nodes whose lines mostly arrive unobstructed stay. Returns every node's cell (unmoved ones as given).
/// Throws std::logic_error when an edge names an unknown node.
std::vector<Cell> wallSideCells(const GridMask& blocked, std::span<const Cell> current,
                                std::span<const GraphEdge> drawn_edges, double radius_m, double cell_m);

}  // namespace hnav::explore
