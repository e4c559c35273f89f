#pragma once
/// @file
/// 2D occupancy grids in the ROS map_server format: a YAML file (image, resolution, origin, negate,
/// occupied_thresh, free_thresh, mode) beside a PGM (P5/P2) or PNG image. Cell values follow nav_msgs:
/// -1 unknown, 0 free, 100 occupied, 1..99 graded (mode "scale"), 0..255 raw (mode "raw").

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "hnav/core/geometry.hpp"
#include "hnav/core/grid.hpp"

namespace hnav {

/// How image pixels become cell values (map_server's `mode`).
enum class MapMode { kTrinary, kScale, kRaw };

/// The fields of a map_server YAML file.
struct MapMetadata {
  double resolution = 0.05;       ///< metres per cell, > 0
  Pose2 origin;                   ///< pose of the lower-left cell's lower-left corner in the world, (x, y, yaw)
  bool negate = false;            ///< white = occupied when true
  double occupied_thresh = 0.65;  ///< occupancy probability above which a pixel is occupied
  double free_thresh = 0.196;     ///< occupancy probability below which a pixel is free
  MapMode mode = MapMode::kTrinary;

  /// True for a resolution in (0, 1e4] m, a finite origin within 1e9 m of zero and thresholds with
  /// 0 ≤ free_thresh < occupied_thresh ≤ 1; otherwise false with the reason in *why.
  bool isValid(std::string* why) const;
};

/// An occupancy grid with its world frame. Cell (x, y): column x, row y, row 0 at the bottom of the map
/// (the image's last row), as in ROS.
class OccupancyGrid {
 public:
  static constexpr std::int8_t kUnknown = -1;
  static constexpr std::int8_t kFree = 0;
  static constexpr std::int8_t kOccupied = 100;

  OccupancyGrid() = default;
  /// A grid of width × height cells, all `value`. Throws InputError("map", …) when !metadata.isValid().
  OccupancyGrid(int width, int height, const MapMetadata& metadata, std::int8_t value = kUnknown);

  int width() const noexcept { return cells_.width(); }
  int height() const noexcept { return cells_.height(); }
  double resolution() const noexcept { return metadata_.resolution; }
  const MapMetadata& metadata() const noexcept { return metadata_; }
  Grid2D<std::int8_t>& cells() noexcept { return cells_; }
  const Grid2D<std::int8_t>& cells() const noexcept { return cells_; }

  std::int8_t at(Cell c) const { return cells_[c]; }
  bool inBounds(Cell c) const noexcept { return cells_.inBounds(c); }
  /// Free: a known value below 50 (exactly 0 in trinary maps); occupied: 50 and above; unknown: negative.
  bool isFree(Cell c) const { return cells_[c] >= 0 && cells_[c] < kOccupiedValueThreshold; }
  bool isOccupied(Cell c) const { return cells_[c] >= kOccupiedValueThreshold; }
  bool isUnknown(Cell c) const { return cells_[c] < 0; }

  /// The cell containing a world point (metres), or nullopt when it falls outside the grid.
  std::optional<Cell> worldToCell(const Eigen::Vector2d& world) const;
  /// The cell containing a world point, without bounds check (may lie outside the grid).
  Cell worldToCellUnchecked(const Eigen::Vector2d& world) const;
  /// The world position (metres) of a cell's centre.
  Eigen::Vector2d cellToWorld(Cell c) const;

  /// Counts of free, occupied and unknown cells.
  struct Counts {
    std::size_t free = 0, occupied = 0, unknown = 0;
  };
  Counts counts() const;

  /// Ground truth for simulation: 1 where the cell is free, 0 where occupied or unknown.
  GridMask freeMask() const;
  /// 1 where the cell is occupied or unknown (a wall for simulation), 0 where free.
  GridMask obstacleMask() const;

 private:
  /// Cell values at or above this count as occupied (nav_msgs convention used by costmaps: 50 and more).
  static constexpr std::int8_t kOccupiedValueThreshold = 50;
  MapMetadata metadata_;
  Grid2D<std::int8_t> cells_;
};

/// Reads a map_server YAML file and its image (path relative to the YAML's directory). Rejects, with an
/// InputError naming the file and the key, what map_server rejects: missing or invalid keys, non-positive or NaN
/// resolution, a non-numeric or non-finite origin, thresholds outside [0, 1] or free_thresh ≥ occupied_thresh,
/// an unknown mode, a missing, truncated or unreadable image, absurd dimensions.
OccupancyGrid loadMap(const std::filesystem::path& yaml_path);

/// Writes `grid` as map_saver does: `<stem>.yaml` plus `<stem>.pgm` (P5; 254 free, 0 occupied, 205 unknown),
/// both atomically. Returns the YAML path. Graded values ≥ 65 count as occupied, 0..25 as free (map_saver's defaults).
std::filesystem::path saveMap(const OccupancyGrid& grid, const std::filesystem::path& yaml_path);

}  // namespace hnav
