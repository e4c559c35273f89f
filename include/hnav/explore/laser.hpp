#pragma once
/// @file
/// The simulated 360° laser and the robot's log-odds occupancy map. Rays are cast through the ground-truth grid
/// cell by cell (Amanatides–Woo traversal), so every cell a beam crosses is observed free and the wall cell that
/// stops it is observed occupied. Positions in metres; the grid's origin and resolution give the world frame.

#include <cstdint>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "hnav/core/grid.hpp"
#include "hnav/core/occupancy_grid.hpp"

namespace hnav::explore {

/// Options of the simulated laser.
struct LaserOptions {
  int beams = 360;          ///< beams spread evenly over 360°
  double max_range_m = 8.0; ///< beams stop after this distance

  /// True for 1..100000 beams and a range in (0, 10000] m; otherwise false with the reason in *why.
  bool isValid(std::string* why) const;
};

/// What one beam found: the cells it crossed (free) and the wall cell that stopped it, if any within range.
struct RayHit {
  std::vector<Cell> free_cells;
  bool hit = false;
  Cell wall;             ///< valid when hit
  double range_m = 0.0;  ///< distance from the origin to where the beam entered the wall cell, or max range
};

/// Casts one beam from `origin` (metres) along `angle` (radians) through `walls` (1 = wall; cells outside the
/// grid count as walls) of a grid with `resolution` and lower-left corner `grid_origin`.
RayHit castRay(const GridMask& walls, double resolution, const Eigen::Vector2d& grid_origin,
               const Eigen::Vector2d& origin, double angle, double max_range_m);

/// The robot's occupancy map: log-odds per cell, thresholded into free / occupied / unknown.
class LogOddsMap {
 public:
  /// An all-unknown map with the geometry (size, resolution, origin) of `like`.
  explicit LogOddsMap(const OccupancyGrid& like);

  /// Integrates one full scan from `origin` (metres) against the ground-truth `walls`. Returns the number of
  /// cells whose state (free / occupied / unknown) changed; cells that became occupied are appended to
  /// `new_occupied` when given.
  int integrateScan(const GridMask& walls, const Eigen::Vector2d& origin, const LaserOptions& laser,
                    std::vector<Cell>* new_occupied = nullptr);

  /// Sets a cell to the state an external map reports (a ROS OccupancyGrid: OccupancyGrid::kFree, kOccupied or
  /// kUnknown), as if the robot's own scans had observed it; returns 1 when its state changed. Cells that become
  /// occupied are appended to `new_occupied` when given.
  int assignState(Cell c, std::int8_t state, std::vector<Cell>* new_occupied = nullptr);
  bool isFree(Cell c) const { return log_odds_[c] < -kThreshold; }
  bool isOccupied(Cell c) const { return log_odds_[c] > kThreshold; }
  bool isUnknown(Cell c) const { return !isFree(c) && !isOccupied(c); }
  int width() const noexcept { return log_odds_.width(); }
  int height() const noexcept { return log_odds_.height(); }
  /// Number of cells known free or occupied.
  std::size_t knownCells() const noexcept { return known_; }
  /// Lowest and highest corner of the box holding every cell a scan ever updated (outside it every cell is
  /// unknown); lo > hi while no scan has touched the map. Lets full-map passes skip the unseen part.
  std::pair<Cell, Cell> touchedBounds() const noexcept { return {touched_lo_, touched_hi_}; }
  /// The map as an OccupancyGrid (0 free, 100 occupied, -1 unknown) for pictures and saving.
  OccupancyGrid toOccupancyGrid() const;
  const OccupancyGrid& geometry() const noexcept { return geometry_; }

 private:
  static constexpr float kThreshold = 0.2f;  // |log-odds| beyond which a cell counts as known
  static constexpr float kHitUpdate = 0.85f;
  static constexpr float kMissUpdate = -0.4f;
  static constexpr float kClamp = 4.0f;
  int update(Cell c, float delta, std::vector<Cell>* new_occupied);

  OccupancyGrid geometry_;  // empty cells; keeps size, resolution and origin
  Grid2D<float> log_odds_;
  std::size_t known_ = 0;
  Cell touched_lo_{1 << 30, 1 << 30}, touched_hi_{-1, -1};
};

}  // namespace hnav::explore
