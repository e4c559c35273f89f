#include "hnav/explore/node_anchor.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>

#include "hnav/core/grid_search.hpp"

namespace hnav::explore {
namespace {

// Largest path (cells) along which the line still counts as drawn.
double lineLimitCells(const GraphEdge& e, const AnchorRule& rule) {
  return (rule.detour_factor * e.length_m + rule.slack_m) / rule.cell_m;
}

struct Anchor {
  Cell cell;
  int held = 0;  // lines of the node that hold from this cell
};

// The open cell within the radius of `centre` from which the most of node v's `lines` hold (to the other ends'
// cells in `at`), nearest `centre` among equals; none when no cell is open.
std::optional<Anchor> bestAnchor(const GridMask& open, GridSearcher& searcher, Cell centre, int v,
                                 const std::vector<int>& lines, std::span<const GraphEdge> edges,
                                 const std::vector<Cell>& at, const AnchorRule& rule) {
  // A radius beyond the grid reaches no further cell: the search stays within the grid, distances in 64 bits.
  const double span = static_cast<double>(std::max(open.width(), open.height()));
  const auto reach = static_cast<std::int64_t>(std::ceil(std::min(rule.radius_m / rule.cell_m, span)));
  std::vector<Cell> candidates;
  const std::int64_t y0 = std::max<std::int64_t>(0, centre.y - reach);
  const std::int64_t y1 = std::min<std::int64_t>(open.height() - 1, centre.y + reach);
  const std::int64_t x0 = std::max<std::int64_t>(0, centre.x - reach);
  const std::int64_t x1 = std::min<std::int64_t>(open.width() - 1, centre.x + reach);
  for (std::int64_t y = y0; y <= y1; ++y) {
    for (std::int64_t x = x0; x <= x1; ++x) {
      const std::int64_t dx = x - centre.x;
      const std::int64_t dy = y - centre.y;
      const Cell c{static_cast<int>(x), static_cast<int>(y)};
      if (dx * dx + dy * dy <= reach * reach && open[c]) candidates.push_back(c);
    }
  }
  std::vector<int> held(candidates.size(), 0);
  for (const int e : lines) {
    const GraphEdge& edge = edges[static_cast<std::size_t>(e)];
    const Cell source[1] = {at[static_cast<std::size_t>(edge.a == v ? edge.b : edge.a)]};
    if (!open.inBounds(source[0]) || !open[source[0]]) continue;
    searcher.computeField(source);
    const double limit = lineLimitCells(edge, rule);
    for (std::size_t k = 0; k < candidates.size(); ++k) held[k] += searcher.fieldDistance(candidates[k]) <= limit;
  }
  const auto dist2 = [&](Cell c) {
    const std::int64_t dx = c.x - centre.x;
    const std::int64_t dy = c.y - centre.y;
    return dx * dx + dy * dy;
  };
  std::optional<Anchor> best;
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    if (!best || held[k] > best->held || (held[k] == best->held && dist2(candidates[k]) < dist2(best->cell))) {
      best = Anchor{candidates[k], held[k]};
    }
  }
  return best;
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
  // Whether each line holds between the nodes' cells as anchored so far.
  const auto lineHolds = [&](const GraphEdge& edge) {
    if (!open.inBounds(out[edge.a]) || !open.inBounds(out[edge.b])) return false;
    const auto path = searcher.aStar(out[edge.a], out[edge.b]);
    return path && path->length_cells <= lineLimitCells(edge, rule);
  };
  std::vector<bool> holds(drawn_edges.size(), false);
  for (std::size_t e = 0; e < drawn_edges.size(); ++e) {
    if (drawn_edges[e].a != drawn_edges[e].b) holds[e] = lineHolds(drawn_edges[e]);
  }
  const auto failingLines = [&](int v) {
    int failing = 0;
    for (const int e : incident[static_cast<std::size_t>(v)]) failing += holds[static_cast<std::size_t>(e)] ? 0 : 1;
    return failing;
  };
  // The most contradicted nodes first (share of failing lines, then more lines: more evidence), so that a
  // misplaced corridor node moves before a room node whose one line it breaks could follow it.
  std::vector<int> order;
  for (int v = 0; v < n; ++v) {
    if (failingLines(v) > 0) order.push_back(v);
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    const long da = static_cast<long>(incident[a].size()), db = static_cast<long>(incident[b].size());
    const long lhs = failingLines(a) * db, rhs = failingLines(b) * da;
    return lhs != rhs ? lhs > rhs : da > db;
  });
  for (const int v : order) {
    const std::vector<int>& lines = incident[static_cast<std::size_t>(v)];
    const int failing = failingLines(v);  // after the moves made so far
    if (failing == 0 || 2 * failing < static_cast<int>(lines.size())) continue;
    const std::optional<Anchor> best = bestAnchor(open, searcher, drawn[v], v, lines, drawn_edges, out, rule);
    if (!best || best->held <= static_cast<int>(lines.size()) - failing) continue;
    out[v] = best->cell;
    for (const int e : lines) holds[static_cast<std::size_t>(e)] = lineHolds(drawn_edges[static_cast<std::size_t>(e)]);
  }
  return out;
}

namespace {

// Where the straight line from `from` towards `to` (cells) first crosses a blocked cell within `reach` cells of
// `from`, the first unblocked cell past it towards `to`; none when it crosses no wall that close or never leaves it.
std::optional<Cell> wallSideLanding(const GridMask& blocked, Cell from, Cell to, double reach) {
  const double dx = to.x - from.x, dy = to.y - from.y;
  const double length = std::hypot(dx, dy);
  if (length < 1.0) return std::nullopt;
  const int steps = static_cast<int>(std::ceil(2.0 * length));  // half-cell steps
  bool crossed = false;
  for (int k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) / steps;
    const Cell c{static_cast<int>(std::lround(from.x + t * dx)), static_cast<int>(std::lround(from.y + t * dy))};
    if (!blocked.inBounds(c)) return std::nullopt;
    if (blocked[c]) {
      if (t * length > reach) return std::nullopt;  // the first wall on the way is too far from the node
      crossed = true;
    } else if (crossed) {
      return c;
    }
  }
  return std::nullopt;
}

}  // namespace

std::vector<Cell> wallSideCells(const GridMask& blocked, std::span<const Cell> current,
                                std::span<const GraphEdge> drawn_edges, double radius_m, double cell_m) {
  const int n = static_cast<int>(current.size());
  std::vector<Cell> out(current.begin(), current.end());
  if (!(radius_m > 0.0) || !(cell_m > 0.0)) return out;
  std::vector<std::vector<int>> others(static_cast<std::size_t>(n));
  for (const GraphEdge& e : drawn_edges) {
    if (e.a < 0 || e.b < 0 || e.a >= n || e.b >= n) throw std::logic_error("wallSideCells: edge node");
    if (e.a == e.b) continue;
    others[static_cast<std::size_t>(e.a)].push_back(e.b);
    others[static_cast<std::size_t>(e.b)].push_back(e.a);
  }
  const double reach = radius_m / cell_m;
  for (int v = 0; v < n; ++v) {
    const std::vector<int>& ends = others[static_cast<std::size_t>(v)];
    if (ends.size() < 2 || !blocked.inBounds(current[v])) continue;
    std::vector<Cell> landings;
    for (const int u : ends) {
      if (const auto at = wallSideLanding(blocked, current[v], current[u], reach)) landings.push_back(*at);
    }
    if (2 * landings.size() <= ends.size()) continue;
    // The mean of the landings: for lines arriving from both sides along a straight wall, right across it.
    double x = 0.0, y = 0.0;
    for (const Cell& c : landings) x += c.x, y += c.y;
    out[v] = {static_cast<int>(std::lround(x / static_cast<double>(landings.size()))),
              static_cast<int>(std::lround(y / static_cast<double>(landings.size())))};
  }
  return out;
}

}  // namespace hnav::explore
