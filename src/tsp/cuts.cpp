#include "tsp/cuts.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <tuple>

#include "hnav/tsp/min_cut.hpp"

namespace hnav::tsp::detail {
namespace {

/// Contracts the given edges (union–find): per node its super-node, and each super-node's members in node order.
std::pair<std::vector<int>, std::vector<std::vector<int>>> shrinkEdges(int n,
                                                                      const std::vector<std::pair<int, int>>& edges) {
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  for (const auto& [u, v] : edges) parent[find(u)] = find(v);
  std::vector<int> super(n, -1);
  std::vector<std::vector<int>> members;
  for (int v = 0; v < n; ++v) {
    const int r = find(v);
    if (super[r] < 0) {
      super[r] = static_cast<int>(members.size());
      members.emplace_back();
    }
    super[v] = super[r];
    members[super[v]].push_back(v);
  }
  return {std::move(super), std::move(members)};
}

}  // namespace

CutSet makeCutSet(int n, std::vector<int> nodes) {
  std::sort(nodes.begin(), nodes.end());
  if (2 * static_cast<int>(nodes.size()) > n) {  // keep the smaller side: δ(S) = δ(V \ S)
    std::vector<char> in(n, 0);
    for (int v : nodes) in[v] = 1;
    nodes.clear();
    for (int v = 0; v < n; ++v)
      if (in[v] == 0) nodes.push_back(v);
  }
  CutSet s;
  s.in.assign(n, 0);
  for (int v : nodes) s.in[v] = 1;
  s.nodes = std::move(nodes);
  return s;
}

std::vector<std::vector<int>> cutTreeChildren(const CutTree& tree) {
  std::vector<std::vector<int>> children(tree.parent.size());
  for (std::size_t v = 1; v < tree.parent.size(); ++v) children[tree.parent[v]].push_back(static_cast<int>(v));
  return children;
}

void markSubtree(const std::vector<std::vector<int>>& children, int v, std::vector<char>& side) {
  side.assign(children.size(), 0);
  std::vector<int> stack{v};
  while (!stack.empty()) {
    const int a = stack.back();
    stack.pop_back();
    side[a] = 1;
    for (int c : children[a]) stack.push_back(c);
  }
}

std::vector<CutRow> separateSubtourCuts(int n, const std::vector<std::pair<int, int>>& edges, const double* x) {
  std::vector<CutRow> out;
  const int ncols = static_cast<int>(edges.size());
  std::vector<WeightedEdge> support;
  for (int j = 0; j < ncols; ++j)
    if (x[j] > kZeroTol) support.push_back({edges[j].first, edges[j].second, x[j]});
  const auto comps = connectedComponents(n, support, kZeroTol);
  if (comps.size() > 1) {
    for (const auto& c : comps) {
      CutRow row;
      row.sets.push_back(makeCutSet(n, c));
      out.push_back(std::move(row));
    }
    return out;
  }
  // Shrink 1-edges (safe for subtour separation: some minimum violated cut never splits them).
  std::vector<std::pair<int, int>> one_edges;
  for (const auto& e : support)
    if (e.weight >= 1.0 - kZeroTol) one_edges.emplace_back(e.u, e.v);
  const auto [super, members] = shrinkEdges(n, one_edges);
  const int m = static_cast<int>(members.size());
  if (m >= 3) {
    std::vector<WeightedEdge> shrunk;
    for (const auto& e : support) {
      const int a = super[e.u];
      const int b = super[e.v];
      if (a != b) shrunk.push_back({a, b, e.weight});
    }
    std::vector<Cut> phase;
    stoerWagner(m, shrunk, 2.0 - kViolation, &phase);
    std::set<std::vector<int>> seen;
    for (const auto& c : phase) {
      std::vector<int> nodes;
      for (int s : c.side) nodes.insert(nodes.end(), members[s].begin(), members[s].end());
      CutSet set = makeCutSet(n, std::move(nodes));
      if (set.nodes.size() < 2 || !seen.insert(set.nodes).second) continue;
      CutRow row;
      row.sets.push_back(std::move(set));
      out.push_back(std::move(row));
    }
  }
  return out;
}

void separateBlossomsExact(int n, const std::vector<std::pair<int, int>>& edges, const double* x,
                           std::vector<CutRow>& out) {
  // Padberg–Rao: split every support edge e = uv by a node w_e (u–w_e weighs x_e, w_e–v weighs 1 - x_e), label
  // w_e and v odd (mod 2); a minimum odd cut below 1 in this graph is a most violated blossom, and a Gomory–Hu tree
  // holds one among its fundamental cuts. For a 1-edge, w_e hangs from u alone by weight 1, so no cut below 1
  // separates them: w_e is merged into u (u takes its parity), which leaves the cuts below 1 as they were and
  // spares the tree one node and one maximum flow per 1-edge.
  std::vector<int> support;
  const int ncols = static_cast<int>(edges.size());
  for (int j = 0; j < ncols; ++j)
    if (x[j] > kZeroTol) support.push_back(j);
  const int m = static_cast<int>(support.size());
  std::vector<int> split(m, -1);  // node of w_e, or -1 when merged into u
  int big = n;
  for (int k = 0; k < m; ++k)
    if (x[support[k]] < 1.0 - kZeroTol) split[k] = big++;
  std::vector<WeightedEdge> gadget;
  gadget.reserve(2 * static_cast<std::size_t>(m));
  std::vector<char> odd(big, 0);
  for (int k = 0; k < m; ++k) {
    const auto [u, v] = edges[support[k]];
    const double xe = std::min(1.0, x[support[k]]);
    odd[v] ^= 1;
    if (split[k] < 0) {
      odd[u] ^= 1;
      continue;
    }
    gadget.push_back({u, split[k], xe});
    gadget.push_back({split[k], v, 1.0 - xe});
    odd[split[k]] ^= 1;
  }
  const CutTree tree = gomoryHuTree(big, gadget);
  const std::vector<std::vector<int>> children = cutTreeChildren(tree);
  std::vector<int> order{0};
  for (std::size_t i = 0; i < order.size(); ++i)
    for (int c : children[order[i]]) order.push_back(c);
  std::vector<int> parity(big, 0);
  for (int i = big - 1; i >= 0; --i) {
    const int v = order[i];
    parity[v] ^= odd[v];
    if (v != 0) parity[tree.parent[v]] ^= parity[v];
  }
  std::set<std::vector<int>> seen;
  std::vector<char> side(big);
  for (int v = 1; v < big; ++v) {
    if (parity[v] == 0 || tree.value[v] >= 1.0 - kViolation) continue;
    markSubtree(children, v, side);
    std::vector<int> handle;
    for (int a = 0; a < n; ++a)
      if (side[a] != 0) handle.push_back(a);
    if (handle.size() < 2 || static_cast<int>(handle.size()) > n - 2 || !seen.insert(handle).second) continue;
    std::vector<int> teeth;
    double handle_cut = 0.0;
    for (int k = 0; k < m; ++k) {
      const auto [a, b] = edges[support[k]];
      if (side[a] == side[b]) continue;
      handle_cut += x[support[k]];
      if (side[split[k] >= 0 ? split[k] : a] == side[a]) teeth.push_back(support[k]);
    }
    const int nt = static_cast<int>(teeth.size());
    if (nt % 2 == 0) continue;
    double lhs = handle_cut;
    for (int j : teeth) lhs += 4.0 - 2.0 * x[j];
    const double rhs = 3.0 * nt + 1.0;
    if (lhs > rhs - kViolation) continue;
    CutRow row;
    row.rhs = rhs;
    row.sets.push_back(makeCutSet(n, handle));
    for (int j : teeth) row.sets.push_back(makeCutSet(n, {edges[j].first, edges[j].second}));
    out.push_back(std::move(row));
  }
}

void separateCombsShrunk(int n, const std::vector<std::pair<int, int>>& edges, const double* x,
                         std::vector<CutRow>& out) {
  // Shrink paths of 1-edges (each such path has x(δ(P)) = 2, like a node), find blossoms there, and expand them:
  // teeth become paths (combs), valid whenever the teeth stay pairwise disjoint.
  const int ncols = static_cast<int>(edges.size());
  std::vector<std::pair<int, int>> one_edges;
  for (int j = 0; j < ncols; ++j)
    if (x[j] >= 1.0 - kZeroTol) one_edges.push_back(edges[j]);
  const auto [super, members] = shrinkEdges(n, one_edges);
  const int m = static_cast<int>(members.size());
  if (m < 6) return;
  std::map<std::pair<int, int>, double> merged;
  for (int j = 0; j < ncols; ++j) {
    if (x[j] <= kZeroTol) continue;
    const int a = super[edges[j].first];
    const int b = super[edges[j].second];
    if (a != b) merged[{std::min(a, b), std::max(a, b)}] += x[j];
  }
  std::vector<std::pair<int, int>> shrunk_edges;
  std::vector<double> shrunk_x;
  for (const auto& [e, value] : merged) {
    shrunk_edges.push_back(e);
    shrunk_x.push_back(std::min(1.0, value));
  }
  std::vector<CutRow> shrunk_rows;
  separateBlossomsExact(m, shrunk_edges, shrunk_x.data(), shrunk_rows);
  separateBlossomsHeuristic(m, shrunk_edges, shrunk_x.data(), shrunk_rows);
  for (const CutRow& r : shrunk_rows) {
    std::vector<char> used(m, 0);
    bool disjoint = true;
    for (std::size_t t = 1; t < r.sets.size() && disjoint; ++t) {
      for (int a : r.sets[t].nodes) {
        if (used[a] != 0) disjoint = false;
        used[a] = 1;
      }
    }
    if (!disjoint) continue;
    CutRow row;
    row.rhs = r.rhs;
    for (const CutSet& set : r.sets) {
      std::vector<int> nodes;
      for (int a : set.nodes) nodes.insert(nodes.end(), members[a].begin(), members[a].end());
      row.sets.push_back(makeCutSet(n, std::move(nodes)));
    }
    double lhs = 0.0;
    for (int j = 0; j < ncols; ++j)
      if (x[j] > kZeroTol) lhs += x[j] * coefficient(row, edges[j].first, edges[j].second);
    if (lhs < row.rhs - kViolation) out.push_back(std::move(row));
  }
}

void separateBlossomsHeuristic(int n, const std::vector<std::pair<int, int>>& edges, const double* x,
                               std::vector<CutRow>& out) {
  // Handles are components of the edges with eps < x < 1 - eps (several eps); teeth are disjoint crossing edges,
  // heaviest first. For degree-2 solutions the blossom x(δ(H)) + Σ x(δ(T_i)) ≥ 3k + 1 is violated by
  // 1 + Σ (2 x_i - 1) - (x(δ(H)) - Σ x_i)... computed below as 1 + 2 Σ x_i - k - x(δ(H)).
  const int ncols = static_cast<int>(edges.size());
  std::set<std::vector<int>> seen;
  std::vector<int> parent(n);
  auto find = [&](int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  for (const double eps : {kIntTol, 0.1, 0.25}) {
    std::iota(parent.begin(), parent.end(), 0);
    std::vector<char> touched(n, 0);
    for (int j = 0; j < ncols; ++j) {
      if (x[j] > eps && x[j] < 1.0 - eps) {
        auto [u, v] = edges[j];
        touched[u] = touched[v] = 1;
        parent[find(u)] = find(v);
      }
    }
    std::vector<std::vector<int>> comps(n);
    for (int v = 0; v < n; ++v)
      if (touched[v] != 0) comps[find(v)].push_back(v);
    for (const auto& handle : comps) {
      if (handle.size() < 3 || static_cast<int>(handle.size()) > n - 3 || !seen.insert(handle).second) continue;
      std::vector<char> in(n, 0);
      for (int v : handle) in[v] = 1;
      std::vector<std::pair<double, int>> crossing;
      double handle_cut = 0.0;
      for (int j = 0; j < ncols; ++j) {
        auto [u, v] = edges[j];
        if (in[u] == in[v] || x[j] <= kZeroTol) continue;
        handle_cut += x[j];
        crossing.emplace_back(-x[j], j);
      }
      std::sort(crossing.begin(), crossing.end());
      std::vector<char> used(n, 0);
      std::vector<int> teeth;
      std::vector<int> spare;  // next disjoint lighter edge, to fix an even count
      for (auto [negx, j] : crossing) {
        auto [u, v] = edges[j];
        if (used[u] != 0 || used[v] != 0) continue;
        if (-negx > 0.5) {
          teeth.push_back(j);
          used[u] = used[v] = 1;
        } else if (spare.empty()) {
          spare.push_back(j);
        }
      }
      auto violation = [&](const std::vector<int>& t) {
        double sum = 0.0;
        for (int j : t) sum += x[j];
        return 1.0 + 2.0 * sum - static_cast<double>(t.size()) - handle_cut;
      };
      std::vector<int> best;
      double best_violation = kViolation;
      if (teeth.size() % 2 == 1 && teeth.size() >= 3 && violation(teeth) > best_violation) {
        best = teeth;
        best_violation = violation(teeth);
      } else if (teeth.size() % 2 == 0) {
        if (teeth.size() >= 4) {
          std::vector<int> fewer(teeth.begin(), teeth.end() - 1);
          if (violation(fewer) > best_violation) {
            best = fewer;
            best_violation = violation(fewer);
          }
        }
        if (!spare.empty() && teeth.size() >= 2) {
          std::vector<int> more = teeth;
          more.push_back(spare[0]);
          if (violation(more) > best_violation) best = more;
        }
      }
      if (best.empty()) continue;
      CutRow row;
      row.rhs = 3.0 * static_cast<double>(best.size()) + 1.0;
      row.sets.push_back(makeCutSet(n, handle));
      for (int j : best) row.sets.push_back(makeCutSet(n, {edges[j].first, edges[j].second}));
      out.push_back(std::move(row));
    }
  }
}

void limitCombRows(const std::vector<std::pair<int, int>>& edges, const double* x, double min_violation,
                   std::size_t limit, std::vector<CutRow>& rows) {
  std::vector<int> support;
  const int ncols = static_cast<int>(edges.size());
  for (int j = 0; j < ncols; ++j)
    if (x[j] > kZeroTol) support.push_back(j);
  std::vector<CutRow> kept;
  std::vector<std::pair<double, std::size_t>> combs;  // (−violation, index): most violated first
  for (std::size_t r = 0; r < rows.size(); ++r) {
    if (rows[r].sets.size() == 1) {
      kept.push_back(std::move(rows[r]));
      continue;
    }
    double lhs = 0.0;
    for (int j : support) lhs += x[j] * coefficient(rows[r], edges[j].first, edges[j].second);
    const double violation = rows[r].rhs - lhs;
    if (violation >= min_violation) combs.emplace_back(-violation, r);
  }
  std::stable_sort(combs.begin(), combs.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  if (limit > 0 && combs.size() > limit) combs.resize(limit);
  for (const auto& [negative, r] : combs) kept.push_back(std::move(rows[r]));
  rows = std::move(kept);
}

std::vector<std::size_t> slackCombRowsToDrop(const std::vector<CutRow>& rows, const double* activity,
                                             const double* dual, long limit, long incoming) {
  long combs = 0;
  std::vector<std::tuple<int, double, std::size_t>> slack_rows;  // (−age, −slack, index): first to leave first
  for (std::size_t r = 0; r < rows.size(); ++r) {
    if (rows[r].sets.size() < 2 || rows[r].branch) continue;
    ++combs;
    const double slack = activity[r] - rows[r].rhs;
    if (std::abs(dual[r]) < 1e-12 && slack > 1e-6) slack_rows.emplace_back(-rows[r].age, -slack, r);
  }
  const long excess = combs + incoming - limit;
  std::vector<std::size_t> drop;
  if (excess <= 0) return drop;
  std::sort(slack_rows.begin(), slack_rows.end());
  if (static_cast<long>(slack_rows.size()) > excess) slack_rows.resize(static_cast<std::size_t>(excess));
  for (const auto& entry : slack_rows) drop.push_back(std::get<2>(entry));
  std::sort(drop.begin(), drop.end());
  return drop;
}

}  // namespace hnav::tsp::detail
