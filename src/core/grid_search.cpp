#include "hnav/core/grid_search.hpp"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>

namespace hnav {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string cellText(Cell c) { return "(" + std::to_string(c.x) + ", " + std::to_string(c.y) + ")"; }

/// Calls visit(q, cost) for every legal move out of padded index p: orthogonal neighbours that are open, and
/// diagonal ones whose two orthogonal neighbours in between are open too. The blocked border of the padded
/// array keeps every q in range for any open p.
template <typename Visit>
inline void forEachMove(const std::uint8_t* open, std::int64_t p, std::int64_t stride, Visit&& visit) {
  const bool east = open[p + 1] != 0;
  const bool west = open[p - 1] != 0;
  const bool north = open[p + stride] != 0;
  const bool south = open[p - stride] != 0;
  if (east) visit(p + 1, kOrthogonalStepCells);
  if (west) visit(p - 1, kOrthogonalStepCells);
  if (north) visit(p + stride, kOrthogonalStepCells);
  if (south) visit(p - stride, kOrthogonalStepCells);
  if (east && north && open[p + stride + 1] != 0) visit(p + stride + 1, kDiagonalStepCells);
  if (west && north && open[p + stride - 1] != 0) visit(p + stride - 1, kDiagonalStepCells);
  if (east && south && open[p - stride + 1] != 0) visit(p - stride + 1, kDiagonalStepCells);
  if (west && south && open[p - stride - 1] != 0) visit(p - stride - 1, kDiagonalStepCells);
}

double octile(std::int64_t dx, std::int64_t dy) noexcept {
  const auto ax = static_cast<double>(std::abs(dx));
  const auto ay = static_cast<double>(std::abs(dy));
  return std::max(ax, ay) + (kDiagonalStepCells - 1.0) * std::min(ax, ay);
}

}  // namespace

double octileDistance(Cell a, Cell b) noexcept {
  return octile(static_cast<std::int64_t>(a.x) - b.x, static_cast<std::int64_t>(a.y) - b.y);
}

// ------------------------------------------------------------------------------------------- GridSearcher

GridSearcher::GridSearcher(const GridMask& traversable)
    : width_(traversable.width()), height_(traversable.height()), stride_(std::int64_t{traversable.width()} + 2) {
  const std::int64_t padded = stride_ * (std::int64_t{height_} + 2);
  if (padded > (std::int64_t{1} << 31)) {
    throw std::invalid_argument("GridSearcher: grid of " + std::to_string(width_) + " x " +
                                std::to_string(height_) + " cells is too large");
  }
  open_.assign(static_cast<std::size_t>(padded), 0);
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      open_[paddedIndex(Cell{x, y})] = traversable(x, y) != 0 ? 1 : 0;
    }
  }
}

std::uint32_t GridSearcher::paddedIndex(Cell c) const noexcept {
  return static_cast<std::uint32_t>((std::int64_t{c.y} + 1) * stride_ + c.x + 1);
}

Cell GridSearcher::cellOfPadded(std::uint32_t p) const noexcept {
  return Cell{static_cast<int>(p % stride_) - 1, static_cast<int>(p / stride_) - 1};
}

bool GridSearcher::traversable(Cell c) const noexcept {
  return c.x >= 0 && c.y >= 0 && c.x < width_ && c.y < height_ && open_[paddedIndex(c)] != 0;
}

void GridSearcher::checkInside(Cell c, const char* what) const {
  if (c.x < 0 || c.y < 0 || c.x >= width_ || c.y >= height_) {
    throw std::invalid_argument(std::string(what) + ": cell " + cellText(c) + " is outside the " +
                                std::to_string(width_) + " x " + std::to_string(height_) + " grid");
  }
}

void GridSearcher::nextGeneration() {
  if (stamp_.size() != open_.size()) {
    g_.assign(open_.size(), kInf);
    parent_.assign(open_.size(), 0);
    stamp_.assign(open_.size(), 0);
    closed_.assign(open_.size(), 0);
    generation_ = 0;
  }
  if (++generation_ == 0) {  // wrapped: forget every old stamp
    std::fill(stamp_.begin(), stamp_.end(), 0);
    std::fill(closed_.begin(), closed_.end(), 0);
    generation_ = 1;
  }
}

namespace {
struct HeapGreater {
  template <typename Entry>
  bool operator()(const Entry& a, const Entry& b) const noexcept {
    return a.key > b.key || (a.key == b.key && a.tie > b.tie);
  }
};
}  // namespace

Grid2D<double> GridSearcher::dijkstra(std::span<const Cell> sources, Grid2D<int>* nearest_source) {
  for (const Cell& c : sources) checkInside(c, "gridDijkstra");
  const bool want_labels = nearest_source != nullptr;
  std::vector<double> dist(open_.size(), kInf);
  std::vector<std::int32_t> label(want_labels ? open_.size() : 0, -1);
  heap_.clear();
  const HeapGreater greater;
  for (std::size_t i = 0; i < sources.size(); ++i) {
    const std::uint32_t p = paddedIndex(sources[i]);
    if (open_[p] == 0 || dist[p] == 0.0) continue;  // blocked, or a duplicate of an earlier source
    dist[p] = 0.0;
    if (want_labels) label[p] = static_cast<std::int32_t>(i);
    heap_.push_back({0.0, 0.0F, p});
  }
  std::make_heap(heap_.begin(), heap_.end(), greater);
  const std::uint8_t* open = open_.data();
  std::size_t expansions = 0;
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), greater);
    const HeapEntry top = heap_.back();
    heap_.pop_back();
    if (top.key > dist[top.at]) continue;  // stale
    ++expansions;
    const std::int32_t from_label = want_labels ? label[top.at] : -1;
    forEachMove(open, top.at, stride_, [&](std::int64_t q, double cost) {
      const double candidate = top.key + cost;
      if (candidate < dist[static_cast<std::size_t>(q)]) {
        dist[static_cast<std::size_t>(q)] = candidate;
        if (want_labels) label[static_cast<std::size_t>(q)] = from_label;
        heap_.push_back({candidate, 0.0F, static_cast<std::uint32_t>(q)});
        std::push_heap(heap_.begin(), heap_.end(), greater);
      }
    });
  }
  last_expansions_ = expansions;

  Grid2D<double> out(width_, height_);
  if (want_labels) *nearest_source = Grid2D<int>(width_, height_, -1);
  for (int y = 0; y < height_; ++y) {
    const auto row = static_cast<std::ptrdiff_t>(paddedIndex(Cell{0, y}));
    const auto out_row = static_cast<std::ptrdiff_t>(out.index(0, y));
    std::copy_n(dist.begin() + row, width_, out.data().begin() + out_row);
    if (want_labels) std::copy_n(label.begin() + row, width_, nearest_source->data().begin() + out_row);
  }
  return out;
}

std::optional<GridPath> GridSearcher::aStar(Cell start, Cell goal) {
  checkInside(start, "gridAStar");
  checkInside(goal, "gridAStar");
  last_expansions_ = 0;
  const std::uint32_t ps = paddedIndex(start);
  const std::uint32_t pg = paddedIndex(goal);
  if (open_[ps] == 0 || open_[pg] == 0) return std::nullopt;
  nextGeneration();
  const std::uint32_t gen = generation_;
  const std::int64_t gx = pg % stride_;
  const std::int64_t gy = pg / stride_;
  auto heuristic = [&](std::int64_t p) { return octile(p % stride_ - gx, p / stride_ - gy); };

  heap_.clear();
  const HeapGreater greater;
  const std::uint8_t* open = open_.data();
  double* g = g_.data();
  std::uint32_t* stamp = stamp_.data();
  std::uint32_t* closed = closed_.data();
  std::uint32_t* parent = parent_.data();
  g[ps] = 0.0;
  stamp[ps] = gen;
  parent[ps] = ps;
  const double h0 = heuristic(ps);
  heap_.push_back({h0, static_cast<float>(h0), ps});
  std::size_t expansions = 0;
  bool found = false;
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), greater);
    const std::uint32_t p = heap_.back().at;
    heap_.pop_back();
    if (closed[p] == gen) continue;  // stale: already expanded with its best cost
    closed[p] = gen;
    ++expansions;
    if (p == pg) {
      found = true;
      break;
    }
    const double gp = g[p];
    forEachMove(open, p, stride_, [&](std::int64_t q, double cost) {
      if (closed[q] == gen) return;
      const double candidate = gp + cost;
      if (stamp[q] != gen || candidate < g[q]) {
        stamp[q] = gen;
        g[q] = candidate;
        parent[q] = p;
        const double h = heuristic(q);
        heap_.push_back({candidate + h, static_cast<float>(h), static_cast<std::uint32_t>(q)});
        std::push_heap(heap_.begin(), heap_.end(), greater);
      }
    });
  }
  last_expansions_ = expansions;
  if (!found) return std::nullopt;

  GridPath path;
  path.length_cells = g[pg];
  for (std::uint32_t p = pg;; p = parent[p]) {
    path.cells.push_back(cellOfPadded(p));
    if (p == ps) break;
  }
  std::reverse(path.cells.begin(), path.cells.end());
  return path;
}

// ------------------------------------------------------------------------------------------ free functions

Grid2D<double> gridDijkstra(const GridMask& traversable, std::span<const Cell> sources, Grid2D<int>* nearest_source) {
  GridSearcher searcher(traversable);
  return searcher.dijkstra(sources, nearest_source);
}

std::optional<GridPath> gridAStar(const GridMask& traversable, Cell start, Cell goal) {
  GridSearcher searcher(traversable);
  return searcher.aStar(start, goal);
}

std::optional<GridPath> descendDistanceField(const GridMask& traversable, const Grid2D<double>& distance,
                                             Cell from) {
  if (distance.width() != traversable.width() || distance.height() != traversable.height()) {
    throw std::invalid_argument("descendDistanceField: distance field and mask differ in size");
  }
  if (!traversable.inBounds(from)) {
    throw std::invalid_argument("descendDistanceField: cell " + cellText(from) + " is outside the grid");
  }
  if (!(distance[from] < kInf)) return std::nullopt;
  auto open = [&](int x, int y) { return traversable.inBounds(x, y) && traversable(x, y) != 0; };
  if (!open(from.x, from.y)) {
    throw std::invalid_argument("descendDistanceField: finite distance on blocked cell " + cellText(from));
  }
  GridPath path;
  path.cells.push_back(from);
  Cell c = from;
  while (distance[c] > 0.0) {
    Cell best = c;
    double best_value = kInf;
    double best_step = 0.0;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if ((dx == 0 && dy == 0) || !open(c.x + dx, c.y + dy)) continue;
        const bool diagonal = dx != 0 && dy != 0;
        if (diagonal && (!open(c.x + dx, c.y) || !open(c.x, c.y + dy))) continue;
        const double step = diagonal ? kDiagonalStepCells : kOrthogonalStepCells;
        const double value = distance(c.x + dx, c.y + dy) + step;
        if (value < best_value) {
          best_value = value;
          best = Cell{c.x + dx, c.y + dy};
          best_step = step;
        }
      }
    }
    if (best == c || !(distance[best] < distance[c])) {
      throw std::invalid_argument("descendDistanceField: the field does not decrease from " + cellText(c) +
                                  "; it was not made by gridDijkstra on this mask");
    }
    path.length_cells += best_step;
    path.cells.push_back(best);
    c = best;
  }
  return path;
}

}  // namespace hnav
