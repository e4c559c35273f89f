#pragma once
/// @file
/// String pulling of the robot's grid paths: an 8-connected A* path zigzags (its length is the octile distance,
/// up to 8 % longer than the straight line), while a robot's local planner drives straight wherever it can see
/// free space. smoothPath() keeps from each waypoint the farthest later path cell reachable by a straight line
/// of clear cells, and returns the cells along those lines with the Euclidean length of every step, so the
/// odometer counts what a robot would drive.

#include <cmath>
#include <cstdlib>
#include <limits>
#include <vector>

#include "hnav/core/grid.hpp"

namespace hnav::explore {

/// A path to drive: cells (start first) and the length of the step into each cell (step_cells[0] = 0), cells.
struct DrivePath {
  std::vector<Cell> cells;
  std::vector<double> step_cells;
  /// Sum of the steps, cells.
  double lengthCells() const {
    double sum = 0.0;
    for (const double s : step_cells) sum += s;
    return sum;
  }
};

/// The grid path as it is: steps of 1 or √2 cells.
inline DrivePath gridDrivePath(const std::vector<Cell>& path) {
  DrivePath out;
  out.cells = path;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const bool diagonal = i > 0 && path[i].x != path[i - 1].x && path[i].y != path[i - 1].y;
    out.step_cells.push_back(i == 0 ? 0.0 : (diagonal ? std::sqrt(2.0) : 1.0));
  }
  return out;
}

/// The cells of the straight line from a to b (b included, a not): one cell per step along the longer axis.
inline void appendLine(Cell a, Cell b, std::vector<Cell>* out) {
  const int dx = b.x - a.x, dy = b.y - a.y, n = std::max(std::abs(dx), std::abs(dy));
  for (int k = 1; k <= n; ++k) {
    out->push_back({a.x + static_cast<int>(std::lround(static_cast<double>(dx) * k / n)),
                    a.y + static_cast<int>(std::lround(static_cast<double>(dy) * k / n))});
  }
}

/// String pulling of `path` (8-connected, start first) over the cells for which clear(cell) holds; consecutive
/// path cells stay joined whether clear or not, so the result never leaves the path's corridor of clear cells
/// and never shortcuts through cells that are not clear. A straight line reaches at most `lookahead` path cells
/// ahead (a local planner's window; it bounds the work per call), and smoothing stops once `max_cells` of length
/// are covered (the rest of the path is not needed before the next decision).
template <class Clear>
DrivePath smoothPath(const std::vector<Cell>& path, Clear clear, std::size_t lookahead,
                     double max_cells = std::numeric_limits<double>::infinity()) {
  DrivePath out;
  if (path.empty()) return out;
  out.cells.push_back(path.front());
  out.step_cells.push_back(0.0);
  std::vector<Cell> line;
  auto visible = [&](Cell a, Cell b) {
    line.clear();
    appendLine(a, b, &line);
    for (const Cell& c : line) {
      if (!clear(c)) return false;
    }
    return true;
  };
  double covered = 0.0;
  std::size_t anchor = 0;
  while (anchor + 1 < path.size() && covered < max_cells) {
    std::size_t reach = anchor + 1;
    while (reach + 1 < path.size() && reach + 1 - anchor <= lookahead && visible(path[anchor], path[reach + 1])) ++reach;
    const Cell a = path[anchor], b = path[reach];
    line.clear();
    appendLine(a, b, &line);
    const double step = std::hypot(b.x - a.x, b.y - a.y) / static_cast<double>(line.size());
    for (const Cell& c : line) {
      out.cells.push_back(c);
      out.step_cells.push_back(step);
    }
    covered += step * static_cast<double>(line.size());
    anchor = reach;
  }
  return out;
}

}  // namespace hnav::explore
