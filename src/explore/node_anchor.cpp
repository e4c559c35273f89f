#include "hnav/explore/node_anchor.hpp"

#include <cmath>
#include <stdexcept>

#include "hnav/core/grid_search.hpp"

namespace hnav::explore {
namespace {

// Largest path (cells) along which the line still counts as drawn.
double lineLimitCells(const GraphEdge& e, const AnchorRule& rule) {
  return (rule.detour_factor * e.length_m + rule.slack_m) / rule.cell_m;
}

}  // namespace

std::vector<Cell> anchorNodes(const GridMask& open, std::span<const Cell> drawn, std::span<const Cell> current,
                              std::span<const GraphEdge> drawn_edges, const AnchorRule& rule) {
  const int n = static_cast<int>(current.size());
  if (drawn.size() != current.size()) throw std::logic_error("anchorNodes: drawn and current sizes differ");
  std::vector<Cell> out(current.begin(), current.end());
  if (!(rule.radius_m > 0.0) || !(rule.cell_m > 0.0) || n == 0) return out;
  std::vector<std::vector<int>> incident(static_cast<std::size_t>(n));
  for (std::size_t e = 0; e < drawn_edges.size(); ++e) {
    const GraphEdge& edge = drawn_edges[e];
    if (edge.a < 0 || edge.b < 0 || edge.a >= n || edge.b >= n) throw std::logic_error("anchorNodes: edge node");
    if (edge.a == edge.b) continue;
    incident[static_cast<std::size_t>(edge.a)].push_back(static_cast<int>(e));
    incident[static_cast<std::size_t>(edge.b)].push_back(static_cast<int>(e));
  }
  GridSearcher searcher(open);
  // Which lines hold between the current cells.
  std::vector<bool> holds(drawn_edges.size(), false);
  for (std::size_t e = 0; e < drawn_edges.size(); ++e) {
    const GraphEdge& edge = drawn_edges[e];
    if (edge.a == edge.b || !open.inBounds(current[edge.a]) || !open.inBounds(current[edge.b])) continue;
    const auto path = searcher.aStar(current[edge.a], current[edge.b]);
    holds[e] = path && path->length_cells <= lineLimitCells(edge, rule);
  }
  const int reach = static_cast<int>(std::ceil(rule.radius_m / rule.cell_m));
  for (int v = 0; v < n; ++v) {
    const std::vector<int>& lines = incident[static_cast<std::size_t>(v)];
    int failing = 0;
    for (const int e : lines) failing += holds[static_cast<std::size_t>(e)] ? 0 : 1;
    if (failing == 0 || 2 * failing < static_cast<int>(lines.size())) continue;
    // Open cells within the radius of the drawn cell, and how many lines hold from each.
    const Cell centre = drawn[v];
    std::vector<Cell> candidates;
    for (int dy = -reach; dy <= reach; ++dy) {
      for (int dx = -reach; dx <= reach; ++dx) {
        const Cell c{centre.x + dx, centre.y + dy};
        if (dx * dx + dy * dy <= reach * reach && open.inBounds(c) && open[c]) candidates.push_back(c);
      }
    }
    std::vector<int> held(candidates.size(), 0);
    for (const int e : lines) {
      const GraphEdge& edge = drawn_edges[static_cast<std::size_t>(e)];
      const Cell source[1] = {current[edge.a == v ? edge.b : edge.a]};
      if (!open.inBounds(source[0]) || !open[source[0]]) continue;
      searcher.computeField(source);
      const double limit = lineLimitCells(edge, rule);
      for (std::size_t k = 0; k < candidates.size(); ++k) held[k] += searcher.fieldDistance(candidates[k]) <= limit;
    }
    int best = -1;
    for (std::size_t k = 0; k < candidates.size(); ++k) {
      if (best >= 0 && held[k] < held[best]) continue;
      const auto dist2 = [&](Cell c) { return (c.x - centre.x) * (c.x - centre.x) + (c.y - centre.y) * (c.y - centre.y); };
      if (best < 0 || held[k] > held[best] || dist2(candidates[k]) < dist2(candidates[best])) best = static_cast<int>(k);
    }
    if (best >= 0 && held[best] > static_cast<int>(lines.size()) - failing) out[v] = candidates[best];
  }
  return out;
}

}  // namespace hnav::explore
