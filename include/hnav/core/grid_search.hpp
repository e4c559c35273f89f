#pragma once
/// @file
/// Shortest paths on 8-connected grids: multi-source Dijkstra distance fields, A* with the octile heuristic and
/// descent along a distance field. Moves cost 1 (orthogonal) and √2 (diagonal) in cell units; a diagonal move
/// needs both orthogonal neighbours it passes between to be traversable (no corner cutting). Cells that are not
/// traversable are not part of the graph: they are never entered, and a search started on one finds nothing.

#include <cstddef>
#include <cstdint>
#include <numbers>
#include <optional>
#include <span>
#include <vector>

#include "hnav/core/grid.hpp"

namespace hnav {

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
/// first). Use one per thread; the free functions below build a temporary one.
class GridSearcher {
 public:
  /// Copies `traversable` (1 = traversable). Throws std::invalid_argument for grids over 2^31 cells.
  explicit GridSearcher(const GridMask& traversable);

  int width() const noexcept { return width_; }
  int height() const noexcept { return height_; }
  /// True when c is inside the grid and traversable.
  bool traversable(Cell c) const noexcept;

  /// Distance (cells) from every cell to the nearest traversable source, +inf where unreachable or blocked.
  /// When `nearest_source` is given it is overwritten with, per cell, the index into `sources` of that nearest
  /// source (-1 where unreachable). Sources on blocked cells are ignored. Throws std::invalid_argument for a
  /// source outside the grid.
  Grid2D<double> dijkstra(std::span<const Cell> sources, Grid2D<int>* nearest_source = nullptr);

  /// Shortest path from start to goal by A* with the octile heuristic (exact: the heuristic is consistent).
  /// nullopt when either end is blocked or no path exists. Throws std::invalid_argument for cells outside the grid.
  std::optional<GridPath> aStar(Cell start, Cell goal);

  /// Cells expanded (taken off the open list) by the last dijkstra() or aStar() call, for benchmarks.
  std::size_t lastExpansions() const noexcept { return last_expansions_; }

 private:
  struct HeapEntry {
    double key;        // distance (Dijkstra) or f = g + h (A*)
    float tie;         // A*: h, smaller first among equal keys; Dijkstra: 0
    std::uint32_t at;  // padded index
  };
  std::uint32_t paddedIndex(Cell c) const noexcept;
  Cell cellOfPadded(std::uint32_t p) const noexcept;
  void checkInside(Cell c, const char* what) const;
  void nextGeneration();

  int width_ = 0;
  int height_ = 0;
  std::int64_t stride_ = 2;             // padded row length: width + 2
  std::vector<std::uint8_t> open_;      // traversability with a one-cell blocked border
  std::vector<double> g_;               // A*: cost so far, valid where stamp_ == generation_
  std::vector<std::uint32_t> parent_;   // A*: padded index of the previous cell
  std::vector<std::uint32_t> stamp_;    // A*: generation in which g_/parent_ were set
  std::vector<std::uint32_t> closed_;   // A*: generation in which the cell was expanded
  std::uint32_t generation_ = 0;
  std::vector<HeapEntry> heap_;
  std::size_t last_expansions_ = 0;
};

/// Multi-source distance field (cells) on an 8-connected grid; see GridSearcher::dijkstra.
Grid2D<double> gridDijkstra(const GridMask& traversable, std::span<const Cell> sources,
                            Grid2D<int>* nearest_source = nullptr);

/// Shortest path by A* with the octile heuristic; see GridSearcher::aStar.
std::optional<GridPath> gridAStar(const GridMask& traversable, Cell start, Cell goal);

/// Follows a distance field made by gridDijkstra on the same mask downhill from `from` to its nearest source:
/// a shortest path from `from` to that source (from first). nullopt when distance(from) is +inf. Throws
/// std::invalid_argument when the sizes differ, `from` is outside the grid, or the field does not decrease
/// along legal moves (it was not made by gridDijkstra on this mask).
std::optional<GridPath> descendDistanceField(const GridMask& traversable, const Grid2D<double>& distance,
                                             Cell from);

}  // namespace hnav
