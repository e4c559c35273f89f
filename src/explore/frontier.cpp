#include "hnav/explore/frontier.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "hnav/core/error.hpp"
#include "hnav/core/grid_search.hpp"

namespace hnav::explore {

GridMask frontierCells(const LogOddsMap& map) {
  GridMask out(map.width(), map.height(), 0);
  const auto [lo, hi] = map.touchedBounds();  // frontier cells are known, so inside the touched box
  for (int y = std::max(lo.y, 0); y <= hi.y; ++y) {
    for (int x = std::max(lo.x, 0); x <= hi.x; ++x) {
      if (!map.isFree({x, y})) continue;
      const Cell n[4] = {{x + 1, y}, {x - 1, y}, {x, y + 1}, {x, y - 1}};
      for (const Cell& c : n) {
        if (c.x >= 0 && c.y >= 0 && c.x < map.width() && c.y < map.height() && map.isUnknown(c)) {
          out(x, y) = 1;
          break;
        }
      }
    }
  }
  return out;
}

std::vector<Frontier> detectFrontiers(const LogOddsMap& map, const FrontierAssigner* assigner, int min_cells) {
  const GridMask cells = frontierCells(map);
  const bool split = assigner != nullptr;
  if (split && (assigner->fineWidth() != map.width() || assigner->fineHeight() != map.height())) {
    throw std::logic_error("detectFrontiers: the assigner was built for another map size");
  }
  GridMask seen(map.width(), map.height(), 0);
  const auto& md = map.geometry().metadata();
  std::vector<Frontier> out;
  std::vector<Cell> stack;
  const auto [lo, hi] = map.touchedBounds();
  for (std::size_t i = lo.y <= hi.y ? cells.index(0, lo.y) : cells.size(); i < cells.size(); ++i) {
    if (!cells[i] || seen[i]) continue;
    const Cell seed = cells.cellOf(i);
    if (seed.y > hi.y) break;
    const int label = split ? assigner->nodeOf(seed) : -1;
    Frontier f;
    f.node = label;
    seen[seed] = 1;
    stack.assign(1, seed);
    while (!stack.empty()) {
      const Cell c = stack.back();
      stack.pop_back();
      f.cells.push_back(c);
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const Cell nb{c.x + dx, c.y + dy};
          if (!cells.inBounds(nb) || !cells[nb] || seen[nb]) continue;
          if (split && assigner->nodeOf(nb) != label) continue;
          seen[nb] = 1;
          stack.push_back(nb);
        }
      }
    }
    if (static_cast<int>(f.cells.size()) < min_cells) continue;
    std::sort(f.cells.begin(), f.cells.end(),
              [](const Cell& a, const Cell& b) { return a.y != b.y ? a.y < b.y : a.x < b.x; });
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    for (const Cell& c : f.cells) sum += Eigen::Vector2d(c.x + 0.5, c.y + 0.5);
    f.centroid = Eigen::Vector2d(md.origin.x, md.origin.y) + sum / static_cast<double>(f.cells.size()) * md.resolution;
    f.goal = f.cells.front();
    out.push_back(std::move(f));
  }
  return out;
}

bool FrontierCostWeights::isValid(std::string* why) const {
  return checkRange(alpha1, 0.0, 1e9, "alpha1", why) && checkRange(alpha2, 0.0, 1e9, "alpha2", why) &&
         checkRange(alpha3, 0.0, 1e9, "alpha3", why) && checkRange(alpha4, 0.0, 1e9, "alpha4", why);
}

double frontierCost(const FrontierCostWeights& w, double distance_m, double orientation_rad, double gain_m,
                    double tour_distance_m) {
  return w.alpha1 * distance_m + w.alpha2 * orientation_rad - w.alpha3 * gain_m + w.alpha4 * tour_distance_m;
}

double orientationDifference(const Eigen::Vector2d& robot, double heading, const Eigen::Vector2d& target) {
  const Eigen::Vector2d d = target - robot;
  if (d.squaredNorm() < 1e-18) return 0.0;
  double diff = std::atan2(d.y(), d.x()) - heading;
  diff = std::remainder(diff, 2.0 * std::numbers::pi);
  return std::abs(diff);
}

FrontierAssigner::FrontierAssigner(int fine_width, int fine_height, double fine_resolution,
                                   const Eigen::Vector2d& origin, double coarse_resolution,
                                   std::vector<Eigen::Vector2d> nodes)
    : fine_w_(fine_width), fine_h_(fine_height), coarse_resolution_(coarse_resolution), origin_(origin),
      nodes_(std::move(nodes)) {
  if (fine_width <= 0 || fine_height <= 0 || !(fine_resolution > 0) || !(coarse_resolution > 0)) {
    throw InputError("frontier assigner", "FrontierAssigner: sizes and resolutions must be positive");
  }
  factor_ = std::max(1, static_cast<int>(std::lround(coarse_resolution / fine_resolution)));
  coarse_resolution_ = factor_ * fine_resolution;
  coarse_w_ = (fine_w_ + factor_ - 1) / factor_;
  coarse_h_ = (fine_h_ + factor_ - 1) / factor_;
  for (const Eigen::Vector2d& p : nodes_) {
    const Eigen::Vector2d c = (p - origin_) / coarse_resolution_;
    node_cells_.push_back({std::clamp(static_cast<int>(std::floor(c.x())), 0, coarse_w_ - 1),
                           std::clamp(static_cast<int>(std::floor(c.y())), 0, coarse_h_ - 1)});
  }
  labels_ = Grid2D<int>(coarse_w_, coarse_h_, -1);
  distance_ = Grid2D<double>(coarse_w_, coarse_h_, std::numeric_limits<double>::infinity());
}

GridMask FrontierAssigner::coarseTraversable(const LogOddsMap& map) const {
  if (map.width() != fine_w_ || map.height() != fine_h_) throw std::logic_error("FrontierAssigner: map size");
  GridMask open(coarse_w_, coarse_h_, 1);
  const auto [lo, hi] = map.touchedBounds();  // outside the touched box nothing is known occupied
  for (int y = std::max(lo.y, 0); y <= hi.y; ++y) {
    for (int x = std::max(lo.x, 0); x <= hi.x; ++x) {
      if (map.isOccupied({x, y})) open(x / factor_, y / factor_) = 0;
    }
  }
  return open;
}

void FrontierAssigner::update(const LogOddsMap& map) { update(coarseTraversable(map)); }

void FrontierAssigner::update(const GridMask& coarse_traversable) {
  if (coarse_traversable.width() != coarse_w_ || coarse_traversable.height() != coarse_h_) {
    throw std::logic_error("FrontierAssigner: coarse mask size");
  }
  // Open regions of the coarse grid and their sizes (4-connected). A node must start in a large one: a node
  // drawn on a wall, or inside a piece of furniture whose unseen interior is still unknown (and so open), would
  // otherwise claim nothing.
  Grid2D<int> component(coarse_w_, coarse_h_, -1);
  std::vector<std::size_t> component_size;
  std::vector<Cell> stack;
  for (std::size_t i = 0; i < component.size(); ++i) {
    if (!coarse_traversable[i] || component[i] >= 0) continue;
    const int id = static_cast<int>(component_size.size());
    component_size.push_back(0);
    component[i] = id;
    stack.assign(1, component.cellOf(i));
    while (!stack.empty()) {
      const Cell c = stack.back();
      stack.pop_back();
      ++component_size[id];
      for (const Cell& n : {Cell{c.x + 1, c.y}, Cell{c.x - 1, c.y}, Cell{c.x, c.y + 1}, Cell{c.x, c.y - 1}}) {
        if (component.inBounds(n) && coarse_traversable[n] && component[n] < 0) {
          component[n] = id;
          stack.push_back(n);
        }
      }
    }
  }
  std::size_t largest = 0;
  for (const std::size_t size : component_size) largest = std::max(largest, size);
  const std::size_t enough = std::min<std::size_t>(largest, kMinNodeRegionCells);
  auto acceptable = [&](Cell c) { return component[c] >= 0 && component_size[component[c]] >= enough; };
  // Move each node breadth-first onto the nearest acceptable cell.
  std::vector<Cell> sources;
  for (const Eigen::Vector2d& p : nodes_) {
    const Eigen::Vector2d c = (p - origin_) / coarse_resolution_;
    Cell start{std::clamp(static_cast<int>(std::floor(c.x())), 0, coarse_w_ - 1),
               std::clamp(static_cast<int>(std::floor(c.y())), 0, coarse_h_ - 1)};
    if (!acceptable(start) && largest > 0) {
      GridMask seen(coarse_w_, coarse_h_, 0);
      std::deque<Cell> queue{start};
      seen[start] = 1;
      bool found = false;
      while (!queue.empty() && !found) {
        const Cell q = queue.front();
        queue.pop_front();
        for (const Cell& nb : {Cell{q.x + 1, q.y}, Cell{q.x - 1, q.y}, Cell{q.x, q.y + 1}, Cell{q.x, q.y - 1}}) {
          if (!seen.inBounds(nb) || seen[nb]) continue;
          if (acceptable(nb)) {
            start = nb;
            found = true;
            break;
          }
          seen[nb] = 1;
          queue.push_back(nb);
        }
      }
    }
    sources.push_back(start);
  }
  node_cells_ = sources;
  distance_ = gridDijkstra(coarse_traversable, sources, &labels_);
  // Blocked coarse cells (they hold a wall cell, but also free cells beside it) take the label of their best
  // open neighbour, so frontier cells along walls are assigned too.
  const Grid2D<int> open_labels = labels_;
  const Grid2D<double> open_distance = distance_;
  for (int y = 0; y < coarse_h_; ++y) {
    for (int x = 0; x < coarse_w_; ++x) {
      if (coarse_traversable(x, y)) continue;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const Cell nb{x + dx, y + dy};
          if (!open_labels.inBounds(nb) || open_labels[nb] < 0 || !coarse_traversable[nb]) continue;
          const double d = open_distance[nb] + ((dx != 0 && dy != 0) ? kDiagonalStepCells : kOrthogonalStepCells);
          if (d < distance_(x, y)) {
            distance_(x, y) = d;
            labels_(x, y) = open_labels[nb];
          }
        }
      }
    }
  }
  for (double& d : distance_.data()) d *= coarse_resolution_;
}

void FrontierAssigner::moveNode(int node, const Eigen::Vector2d& position) {
  if (node < 0 || node >= static_cast<int>(nodes_.size())) throw std::logic_error("FrontierAssigner: node index");
  nodes_[static_cast<std::size_t>(node)] = position;
}

Eigen::Vector2d FrontierAssigner::coarseCentre(Cell coarse) const {
  return origin_ + coarse_resolution_ * Eigen::Vector2d(coarse.x + 0.5, coarse.y + 0.5);
}

Cell FrontierAssigner::coarseOf(Cell fine) const {
  return {std::clamp(fine.x / factor_, 0, coarse_w_ - 1), std::clamp(fine.y / factor_, 0, coarse_h_ - 1)};
}

int FrontierAssigner::nodeOf(Cell fine) const { return labels_[coarseOf(fine)]; }

double FrontierAssigner::distanceOf(Cell fine) const { return distance_[coarseOf(fine)]; }

}  // namespace hnav::explore
