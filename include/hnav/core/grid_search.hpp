#pragma once
/// @file
/// Shortest paths on 8-connected grids: multi-source Dijkstra distance fields, A* with the octile heuristic and
/// descent along a distance field. Moves cost 1 (orthogonal) and √2 (diagonal) in cell units; a diagonal move
/// needs both orthogonal neighbours it passes between to be traversable (no corner cutting). Cells that are not
/// traversable are not part of the graph: they are never entered, and a search started on one finds nothing.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <numbers>
#include <optional>
#include <span>
#include <vector>

#include "hnav/core/grid.hpp"

namespace hnav {

namespace detail {
class RadixHeap;  // the monotone priority queue of the grid searches (grid_search.cpp)
}  // namespace detail

/// Cost of an orthogonal grid move, in cells.
inline constexpr double kOrthogonalStepCells = 1.0;
/// Cost of a diagonal grid move, in cells.
inline constexpr double kDiagonalStepCells = std::numbers::sqrt2;

/// A path on a grid: cells from start to goal, both included, each an 8-neighbour of the one before, and its
/// length in cells (multiply by the map resolution for metres).
struct GridPath {
  std::vector<Cell> cells;
  double length_cells = 0.0;
};

/// Octile distance between two cells (cells): the length of the shortest 8-connected path on an empty grid.
double octileDistance(Cell a, Cell b) noexcept;

/// Searches on one traversability mask, reusing its buffers between calls (no allocation per A* query after the
/// first). Move-only (a moved-from searcher may only be assigned to or destroyed); use one per thread. The free
/// functions below build a temporary one.
class GridSearcher {
 public:
  /// Copies `traversable` (1 = traversable). Throws InputError for grids over 2^31 cells.
  explicit GridSearcher(const GridMask& traversable);
  ~GridSearcher();
  GridSearcher(GridSearcher&&) noexcept;
  GridSearcher& operator=(GridSearcher&&) noexcept;

  int width() const noexcept { return width_; }
  int height() const noexcept { return height_; }
  /// True when c is inside the grid and traversable.
  bool traversable(Cell c) const noexcept;
  /// Changes one cell of the copied mask (for maps that grow while searching, e.g. newly seen walls). Throws
  /// std::logic_error for a cell outside the grid. Invalidates the stored field.
  void setTraversable(Cell c, bool open);

  /// Distance (cells) from every cell to the nearest traversable source, +inf where unreachable or blocked.
  /// When `nearest_source` is given it is overwritten with, per cell, the index into `sources` of that nearest
  /// source (-1 where unreachable). Sources on blocked cells are ignored. Throws std::logic_error for a
  /// source outside the grid.
  Grid2D<double> dijkstra(std::span<const Cell> sources, Grid2D<int>* nearest_source = nullptr);

  /// The same distance field, kept inside the searcher instead of copied out (for a robot that needs it once per
  /// decision on a large map). Exact Dijkstra with a three-bucket ring queue (bucket width 1 cell, the cheapest
  /// move), so every push and pop is O(1). Read it with fieldDistance() and fieldPath().
  void computeField(std::span<const Cell> sources);
  /// Distance (cells) of c in the last computeField() (+inf where unreachable, outside the grid or before any).
  double fieldDistance(Cell c) const noexcept;
  /// A shortest path from the nearest source of the last computeField() to `goal` (source first), by descent
  /// along the field; nullopt when goal is unreachable, outside the grid or the field is stale.
  std::optional<GridPath> fieldPath(Cell goal) const;

  /// Shortest path from start to goal by A* with the octile heuristic (exact: the heuristic is consistent).
  /// nullopt when either end is blocked or no path exists. Throws std::logic_error for cells outside the grid.
  std::optional<GridPath> aStar(Cell start, Cell goal);

  /// Cells expanded (taken off the open list) by the last dijkstra() or aStar() call, for benchmarks.
  std::size_t lastExpansions() const noexcept { return last_expansions_; }

 private:
  std::uint32_t paddedIndex(Cell c) const noexcept;
  Cell cellOfPadded(std::uint32_t p) const noexcept;
  void checkInside(Cell c, const char* what) const;
  void nextGeneration();

  int width_ = 0;
  int height_ = 0;
  std::int64_t stride_ = 2;             // padded row length: width + 2
  std::vector<std::uint8_t> open_;      // traversability with a one-cell blocked border
  /// A*'s per-cell state, one cache line access per neighbour. `mark` is 2·generation when g/parent were set
  /// in the current search, 2·generation + 1 once the cell is expanded; anything older is unseen.
  struct NodeState {
    double g;
    std::uint32_t parent;  // padded index of the previous cell
    std::uint32_t mark;
  };
  std::vector<NodeState> nodes_;
  std::uint32_t generation_ = 0;
  std::unique_ptr<detail::RadixHeap> queue_;
  std::size_t last_expansions_ = 0;
  std::vector<double> field_;           // padded distances of computeField(); empty when stale
  std::vector<std::int32_t> field_label_;  // nearest source per padded cell (only filled by dijkstra())
  void fillField(std::span<const Cell> sources, bool want_labels);
};

/// Multi-source distance field (cells) on an 8-connected grid; see GridSearcher::dijkstra.
Grid2D<double> gridDijkstra(const GridMask& traversable, std::span<const Cell> sources,
                            Grid2D<int>* nearest_source = nullptr);

/// Shortest path by A* with the octile heuristic; see GridSearcher::aStar.
std::optional<GridPath> gridAStar(const GridMask& traversable, Cell start, Cell goal);

/// Follows a distance field made by gridDijkstra on the same mask downhill from `from` to its nearest source:
/// a shortest path from `from` to that source (from first). nullopt when distance(from) is +inf. Throws
/// std::logic_error when the sizes differ, `from` is outside the grid, or the field does not decrease
/// along legal moves (it was not made by gridDijkstra on this mask).
std::optional<GridPath> descendDistanceField(const GridMask& traversable, const Grid2D<double>& distance,
                                             Cell from);

}  // namespace hnav
