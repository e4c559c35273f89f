#include "hnav/core/grid_search.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "hnav/core/error.hpp"

namespace hnav {
namespace {

constexpr double kInfCost = std::numeric_limits<double>::infinity();

std::string cellText(Cell c) { return "(" + std::to_string(c.x) + ", " + std::to_string(c.y) + ")"; }

/// Calls visit(q, cost, dx, dy) for every legal move out of padded index p to q = p + dx + dy · stride:
/// orthogonal neighbours that are open, and diagonal ones whose two orthogonal neighbours in between are open
/// too. The blocked border of the padded array keeps every q in range for any open p.
template <typename Visit>
inline void forEachMove(const std::uint8_t* open, std::int64_t p, std::int64_t stride, Visit&& visit) {
  const bool east = open[p + 1] != 0;
  const bool west = open[p - 1] != 0;
  const bool north = open[p + stride] != 0;
  const bool south = open[p - stride] != 0;
  if (east) visit(p + 1, kOrthogonalStepCells, 1, 0);
  if (west) visit(p - 1, kOrthogonalStepCells, -1, 0);
  if (north) visit(p + stride, kOrthogonalStepCells, 0, 1);
  if (south) visit(p - stride, kOrthogonalStepCells, 0, -1);
  if (east && north && open[p + stride + 1] != 0) visit(p + stride + 1, kDiagonalStepCells, 1, 1);
  if (west && north && open[p + stride - 1] != 0) visit(p + stride - 1, kDiagonalStepCells, -1, 1);
  if (east && south && open[p - stride + 1] != 0) visit(p - stride + 1, kDiagonalStepCells, 1, -1);
  if (west && south && open[p - stride - 1] != 0) visit(p - stride - 1, kDiagonalStepCells, -1, -1);
}

double octile(std::int64_t dx, std::int64_t dy) noexcept {
  const auto ax = static_cast<double>(std::abs(dx));
  const auto ay = static_cast<double>(std::abs(dy));
  return std::max(ax, ay) + (kDiagonalStepCells - 1.0) * std::min(ax, ay);
}

}  // namespace

namespace detail {

/// A monotone priority queue (radix heap) for Dijkstra and A* with a consistent heuristic: keys are non-negative
/// doubles compared through their IEEE bit patterns (which order like the values). A key below the last one
/// popped (only rounding can make one) is raised to it. Entries with equal keys come out last in, first out,
/// which makes A* go deep among equal f. Push O(1), pop amortised O(64).
class RadixHeap {
 public:
  void clear() {
    for (auto& bucket : buckets_) bucket.clear();
    last_ = 0;
    size_ = 0;
  }
  bool empty() const noexcept { return size_ == 0; }
  void push(double key, std::uint32_t at) {
    const auto bits = std::max(std::bit_cast<std::uint64_t>(key), last_);
    buckets_[bucketOf(bits)].push_back({bits, at});
    ++size_;
  }
  /// Removes an entry with the smallest key; returns (key, at).
  std::pair<double, std::uint32_t> pop() {
    if (buckets_[0].empty()) {
      std::size_t i = 1;
      while (buckets_[i].empty()) ++i;
      std::uint64_t smallest = buckets_[i].front().bits;
      for (const Entry& e : buckets_[i]) smallest = std::min(smallest, e.bits);
      last_ = smallest;
      for (const Entry& e : buckets_[i]) buckets_[bucketOf(e.bits)].push_back(e);
      buckets_[i].clear();
    }
    const Entry e = buckets_[0].back();
    buckets_[0].pop_back();
    --size_;
    return {std::bit_cast<double>(e.bits), e.at};
  }

 private:
  struct Entry {
    std::uint64_t bits;
    std::uint32_t at;
  };
  std::size_t bucketOf(std::uint64_t bits) const noexcept {
    return bits == last_ ? 0 : static_cast<std::size_t>(64 - std::countl_zero(bits ^ last_));
  }
  std::array<std::vector<Entry>, 65> buckets_;
  std::uint64_t last_ = 0;
  std::size_t size_ = 0;
};

}  // namespace detail

double octileDistance(Cell a, Cell b) noexcept {
  return octile(static_cast<std::int64_t>(a.x) - b.x, static_cast<std::int64_t>(a.y) - b.y);
}

// ------------------------------------------------------------------------------------------- GridSearcher

GridSearcher::GridSearcher(const GridMask& traversable)
    : width_(traversable.width()), height_(traversable.height()), stride_(std::int64_t{traversable.width()} + 2) {
  const std::int64_t padded = stride_ * (std::int64_t{height_} + 2);
  if (padded > (std::int64_t{1} << 31)) {
    throw InputError("grid", "GridSearcher: grid of " + std::to_string(width_) + " x " +
                                std::to_string(height_) + " cells is too large");
  }
  queue_ = std::make_unique<detail::RadixHeap>();
  open_.assign(static_cast<std::size_t>(padded), 0);
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      open_[paddedIndex(Cell{x, y})] = traversable(x, y) != 0 ? 1 : 0;
    }
  }
}

GridSearcher::~GridSearcher() = default;
GridSearcher::GridSearcher(GridSearcher&&) noexcept = default;
GridSearcher& GridSearcher::operator=(GridSearcher&&) noexcept = default;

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
    throw std::logic_error(std::string(what) + ": cell " + cellText(c) + " is outside the " +
                                std::to_string(width_) + " x " + std::to_string(height_) + " grid");
  }
}

void GridSearcher::nextGeneration() {
  if (nodes_.size() != open_.size()) {
    nodes_.assign(open_.size(), NodeState{kInfCost, 0, 0});
    generation_ = 0;
  }
  if (++generation_ >= (std::uint32_t{1} << 31)) {  // 2·generation would wrap: forget every old mark
    for (NodeState& n : nodes_) n.mark = 0;
    generation_ = 1;
  }
}

void GridSearcher::setTraversable(Cell c, bool open) {
  checkInside(c, "GridSearcher::setTraversable");
  open_[paddedIndex(c)] = open ? 1 : 0;
  field_.clear();
}

// Dijkstra with a ring of three buckets of width 1 cell. Every move costs at least one bucket width, so all
// tentative distances in the current bucket are final (no entry of the bucket can improve another), and a
// relaxation from bucket k lands in bucket k + 1 or k + 2 (costs 1 and √2). Stale entries (a cell improved after
// it was queued) are skipped by comparing the queued key with the cell's distance.
void GridSearcher::fillField(std::span<const Cell> sources, bool want_labels) {
  for (const Cell& c : sources) checkInside(c, "gridDijkstra");
  field_.assign(open_.size(), kInfCost);
  field_label_.assign(want_labels ? open_.size() : 0, -1);
  struct Entry {
    double key;
    std::uint32_t at;
  };
  std::array<std::vector<Entry>, 3> ring;
  for (auto& bucket : ring) bucket.reserve(1024);
  double* dist = field_.data();
  std::int32_t* label = field_label_.data();
  std::size_t queued = 0;
  for (std::size_t i = 0; i < sources.size(); ++i) {
    const std::uint32_t p = paddedIndex(sources[i]);
    if (open_[p] == 0 || dist[p] == 0.0) continue;  // blocked, or a duplicate of an earlier source
    dist[p] = 0.0;
    if (want_labels) label[p] = static_cast<std::int32_t>(i);
    ring[0].push_back({0.0, p});
    ++queued;
  }
  const std::uint8_t* open = open_.data();
  std::size_t expansions = 0;
  for (std::uint64_t k = 0; queued > 0; ++k) {
    std::vector<Entry>& bucket = ring[k % 3];
    while (!bucket.empty()) {
      const Entry e = bucket.back();
      bucket.pop_back();
      --queued;
      if (e.key > dist[e.at]) continue;  // stale
      ++expansions;
      const std::int32_t from_label = want_labels ? label[e.at] : -1;
      forEachMove(open, e.at, stride_, [&](std::int64_t q, double cost, int, int) {
        const double candidate = e.key + cost;
        if (candidate < dist[q]) {
          dist[q] = candidate;
          if (want_labels) label[q] = from_label;
          ring[static_cast<std::uint64_t>(candidate) % 3].push_back({candidate, static_cast<std::uint32_t>(q)});
          ++queued;
        }
      });
    }
  }
  last_expansions_ = expansions;
}

void GridSearcher::computeField(std::span<const Cell> sources) { fillField(sources, false); }

double GridSearcher::fieldDistance(Cell c) const noexcept {
  if (field_.empty() || c.x < 0 || c.y < 0 || c.x >= width_ || c.y >= height_) return kInfCost;
  return field_[paddedIndex(c)];
}

std::optional<GridPath> GridSearcher::fieldPath(Cell goal) const {
  if (!(fieldDistance(goal) < kInfCost)) return std::nullopt;
  const double* dist = field_.data();
  const std::uint8_t* open = open_.data();
  GridPath path;
  std::uint32_t p = paddedIndex(goal);
  path.length_cells = dist[p];
  path.cells.push_back(goal);
  while (dist[p] > 0.0) {
    std::uint32_t best = p;
    double best_value = kInfCost;
    forEachMove(open, p, stride_, [&](std::int64_t q, double cost, int, int) {
      const double value = dist[q] + cost;
      if (dist[q] < dist[p] && value < best_value) best_value = value, best = static_cast<std::uint32_t>(q);
    });
    if (best == p) return std::nullopt;  // cannot happen for a field of this mask
    p = best;
    path.cells.push_back(cellOfPadded(p));
  }
  std::reverse(path.cells.begin(), path.cells.end());
  return path;
}

Grid2D<double> GridSearcher::dijkstra(std::span<const Cell> sources, Grid2D<int>* nearest_source) {
  const bool want_labels = nearest_source != nullptr;
  fillField(sources, want_labels);
  Grid2D<double> out(width_, height_);
  if (want_labels) *nearest_source = Grid2D<int>(width_, height_, -1);
  for (int y = 0; y < height_; ++y) {
    const auto row = static_cast<std::ptrdiff_t>(paddedIndex(Cell{0, y}));
    const auto out_row = static_cast<std::ptrdiff_t>(out.index(0, y));
    std::copy_n(field_.begin() + row, width_, out.data().begin() + out_row);
    if (want_labels) std::copy_n(field_label_.begin() + row, width_, nearest_source->data().begin() + out_row);
  }
  field_label_.clear();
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
  const std::uint32_t seen = 2 * generation_;
  const std::uint32_t closed = seen + 1;
  const std::int64_t gx = pg % stride_;
  const std::int64_t gy = pg / stride_;

  detail::RadixHeap& heap = *queue_;
  heap.clear();
  const std::uint8_t* open = open_.data();
  NodeState* nodes = nodes_.data();
  nodes[ps] = NodeState{0.0, ps, seen};
  const double h0 = octile(ps % stride_ - gx, ps / stride_ - gy);
  heap.push(h0, ps);
  std::size_t expansions = 0;
  bool found = false;
  while (!heap.empty()) {
    const std::uint32_t p = heap.pop().second;
    if (nodes[p].mark == closed) continue;  // stale: already expanded with its best cost
    nodes[p].mark = closed;
    ++expansions;
    if (p == pg) {
      found = true;
      break;
    }
    const double gp = nodes[p].g;
    const std::int64_t to_goal_x = p % stride_ - gx;  // offset of p from the goal, once per expansion
    const std::int64_t to_goal_y = p / stride_ - gy;
    forEachMove(open, p, stride_, [&](std::int64_t q, double cost, int dx, int dy) {
      NodeState& n = nodes[q];
      if (n.mark == closed) return;
      const double candidate = gp + cost;
      if (n.mark != seen || candidate < n.g) {
        n = NodeState{candidate, p, seen};
        const double h = octile(to_goal_x + dx, to_goal_y + dy);
        heap.push(candidate + h, static_cast<std::uint32_t>(q));
      }
    });
  }
  last_expansions_ = expansions;
  if (!found) return std::nullopt;

  GridPath path;
  path.length_cells = nodes[pg].g;
  for (std::uint32_t p = pg;; p = nodes[p].parent) {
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
    throw std::logic_error("descendDistanceField: distance field and mask differ in size");
  }
  if (!traversable.inBounds(from)) {
    throw std::logic_error("descendDistanceField: cell " + cellText(from) + " is outside the grid");
  }
  if (!(distance[from] < kInfCost)) return std::nullopt;
  auto open = [&](int x, int y) { return traversable.inBounds(x, y) && traversable(x, y) != 0; };
  if (!open(from.x, from.y)) {
    throw std::logic_error("descendDistanceField: finite distance on blocked cell " + cellText(from));
  }
  GridPath path;
  path.cells.push_back(from);
  Cell c = from;
  while (distance[c] > 0.0) {
    Cell best = c;
    double best_value = kInfCost;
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
      throw std::logic_error("descendDistanceField: the field does not decrease from " + cellText(c) +
                                  "; it was not made by gridDijkstra on this mask");
    }
    path.length_cells += best_step;
    path.cells.push_back(best);
    c = best;
  }
  return path;
}

}  // namespace hnav
