#pragma once
/// @file
/// Frontiers (ch. 3.3.4): clusters of known-free cells next to unknown ones, their cost of eq. 3.1 (+ α4 · d of
/// eq. 3.2–3.3), and the FrontierAssigner that maps every cell to its nearest graph node by shortest path on a
/// coarse grid (one multi-source Dijkstra from all nodes, Fig. 3.2).

#include <span>
#include <vector>

#include <Eigen/Core>

#include "hnav/core/grid.hpp"
#include "hnav/explore/laser.hpp"

namespace hnav::explore {

/// One frontier: a connected set of frontier cells (8-connected) that share one assigned graph node.
struct Frontier {
  std::vector<Cell> cells;
  int node = -1;                 ///< assigned graph node index (-1 without an assignment)
  Cell goal;                     ///< the cell the robot drives to (nearest by path; set by the simulator)
  double distance_m = 0.0;       ///< path length from the robot to goal (+inf when unreachable)
  Eigen::Vector2d centroid;      ///< mean of the cells' centres, metres
};

/// Frontier cells of a map: known free with a 4-neighbour that is unknown.
GridMask frontierCells(const LogOddsMap& map);

class FrontierAssigner;

/// Clusters the frontier cells into frontiers: 8-connected, and (when `assigner` is given, built for this map's
/// size) split by assigned node. Clusters of fewer than `min_cells` cells are dropped. Deterministic order
/// (by lowest row-major index). Only the box of cells the scans touched is visited.
std::vector<Frontier> detectFrontiers(const LogOddsMap& map, const FrontierAssigner* assigner, int min_cells);

/// Weights of the frontier cost (eq. 3.1 + α4 · d), named as in the thesis.
struct FrontierCostWeights {
  double alpha1 = 1.0;    ///< per metre of path distance(r, f)
  double alpha2 = 0.3;    ///< per radian of orientation(r, f): |heading − bearing to f|
  double alpha3 = 0.0;    ///< per metre of information gain (frontier length); 0 as in ch. 3.4.6
  double alpha4 = 100.0;  ///< per metre of tour distance d to the node's last visit; dominates (eq. 3.3)

  /// True when every weight is finite and in [0, 1e9]; otherwise false with the reason in *why.
  bool isValid(std::string* why) const;
};

/// Eq. 3.1 + α4 · d: α1 · distance + α2 · orientation − α3 · gain + α4 · d. Orientation in radians [0, π].
double frontierCost(const FrontierCostWeights& w, double distance_m, double orientation_rad, double gain_m,
                    double tour_distance_m);

/// Absolute angle (radians, [0, π]) between `heading` and the bearing from `robot` to `target`.
double orientationDifference(const Eigen::Vector2d& robot, double heading, const Eigen::Vector2d& target);

/// Assigns cells to their nearest graph node by shortest path on a coarse grid (ch. 3.4.4).
class FrontierAssigner {
 public:
  /// `fine_width` × `fine_height` cells of `fine_resolution` (metres) with lower-left corner `origin`; the
  /// coarse grid has cells of `coarse_resolution` metres (≥ fine). Nodes in metres.
  FrontierAssigner(int fine_width, int fine_height, double fine_resolution, const Eigen::Vector2d& origin,
                   double coarse_resolution, std::vector<Eigen::Vector2d> nodes);

  /// Recomputes the assignment on the current map: a coarse cell is blocked when any of its fine cells is known
  /// occupied (unknown space is traversable: in unexplored areas only the graph guides the assignment). Nodes
  /// on blocked or enclosed coarse cells start from the nearest cell of a large open region.
  void update(const LogOddsMap& map);
  /// The coarse traversability of `map`: 0 where a coarse cell holds a known-occupied fine cell.
  GridMask coarseTraversable(const LogOddsMap& map) const;
  /// The same on an explicit coarse traversability mask (for tests). Nodes start from the nearest cell of an
  /// open region of at least kMinNodeRegionCells coarse cells (or of the largest region when none is that big).
  void update(const GridMask& coarse_traversable);

  /// Moves node `node`'s position (metres) for the next update (a node re-anchored on the map). Throws
  /// std::logic_error for an unknown node.
  void moveNode(int node, const Eigen::Vector2d& position);
  /// World position (metres) of the centre of a coarse cell.
  Eigen::Vector2d coarseCentre(Cell coarse) const;

  /// Node index of a fine cell (-1 when no node reaches it).
  int nodeOf(Cell fine) const;
  /// Path distance (metres) on the coarse grid from a fine cell to its node (+inf when none).
  double distanceOf(Cell fine) const;
  /// Size of the fine grid this assigner was built for.
  int fineWidth() const noexcept { return fine_w_; }
  int fineHeight() const noexcept { return fine_h_; }
  /// Coarse cell of a fine cell.
  Cell coarseOf(Cell fine) const;
  /// Fine cells per coarse cell side.
  int factor() const noexcept { return factor_; }
  /// Coarse cell side in metres.
  double coarseResolution() const noexcept { return coarse_resolution_; }
  int coarseWidth() const noexcept { return coarse_w_; }
  int coarseHeight() const noexcept { return coarse_h_; }
  /// The coarse cell of each node (after an update: moved to an open cell when needed).
  const std::vector<Cell>& nodeCells() const noexcept { return node_cells_; }

  /// Open coarse regions smaller than this (about 4.5 m² at 0.15 m) cannot hold a node's start.
  static constexpr std::size_t kMinNodeRegionCells = 200;

 private:
  int fine_w_, fine_h_, coarse_w_, coarse_h_, factor_;
  double coarse_resolution_;
  Eigen::Vector2d origin_;
  std::vector<Eigen::Vector2d> nodes_;
  std::vector<Cell> node_cells_;
  Grid2D<int> labels_;
  Grid2D<double> distance_;
};

}  // namespace hnav::explore
