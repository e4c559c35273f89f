// Blossoms from a Gomory–Hu tree of min(x, 1 − x) (Letchford, Reinelt and Theis) and the local tightening of
// combs (handle and teeth grown or shrunk one node at a time while the comb's left-hand side drops).

#include <algorithm>
#include <cmath>
#include <set>

#include "hnav/tsp/min_cut.hpp"
#include "tsp/cuts.hpp"

namespace hnav::tsp::detail {

void separateBlossomsGomoryHu(int n, const std::vector<std::pair<int, int>>& edges, const double* x,
                              std::vector<CutRow>& out) {
  // For a handle H the best odd tooth set F ⊆ δ(H) of the blossom x(δ(H) \ F) + Σ_F (1 − x_e) ≥ 1 takes the edges
  // with x_e > 1/2, its parity fixed by flipping the edge of least |1 − 2 x_e|; that value is at least the cut
  // value of H in the weights min(x_e, 1 − x_e), and a most violated blossom's handle is a fundamental cut of
  // their Gomory–Hu tree. The row form x(δ(H)) + Σ_F x(δ({u_e, v_e})) ≥ 3 |F| + 1 equals the blossom under the
  // degree equations and is valid for every tour whether or not the teeth are disjoint.
  if (n < 6) return;
  std::vector<int> support;
  std::vector<WeightedEdge> graph;
  const int ncols = static_cast<int>(edges.size());
  for (int j = 0; j < ncols; ++j) {
    if (x[j] <= kZeroTol) continue;
    support.push_back(j);
    graph.push_back({edges[j].first, edges[j].second, std::max(0.0, std::min(x[j], 1.0 - x[j]))});
  }
  const CutTree tree = gomoryHuTree(n, graph);
  const std::vector<std::vector<int>> children = cutTreeChildren(tree);
  std::set<std::vector<int>> seen;
  std::vector<char> side(n);
  for (int v = 1; v < n; ++v) {
    if (tree.value[v] >= 1.0 - kViolation) continue;
    markSubtree(children, v, side);
    std::vector<int> teeth;
    double value = 0.0;
    int flip = -1;
    double flip_cost = 2.0;
    for (int j : support) {
      const auto [a, b] = edges[j];
      if (side[a] == side[b]) continue;
      value += std::min(x[j], 1.0 - x[j]);
      if (x[j] > 0.5) teeth.push_back(j);
      if (std::abs(1.0 - 2.0 * x[j]) < flip_cost) {
        flip_cost = std::abs(1.0 - 2.0 * x[j]);
        flip = j;
      }
    }
    if (teeth.size() % 2 == 0) {
      if (flip < 0) continue;
      value += flip_cost;
      const auto it = std::find(teeth.begin(), teeth.end(), flip);
      if (it != teeth.end()) {
        teeth.erase(it);
      } else {
        teeth.push_back(flip);
      }
    }
    // One tooth gives a row implied by the subtour cuts.
    if (teeth.size() < 3 || value >= 1.0 - kViolation) continue;
    std::vector<int> handle;
    for (int a = 0; a < n; ++a)
      if (side[a] != 0) handle.push_back(a);
    CutRow row;
    row.rhs = 3.0 * static_cast<double>(teeth.size()) + 1.0;
    row.sets.push_back(makeCutSet(n, handle));
    if (!seen.insert(row.sets[0].nodes).second) continue;
    std::sort(teeth.begin(), teeth.end());
    for (int j : teeth) row.sets.push_back(makeCutSet(n, {edges[j].first, edges[j].second}));
    out.push_back(std::move(row));
  }
}

namespace {

/// A comb being tightened: membership of the handle (set 0) and teeth (1..k), their x(δ(S)), the support graph.
class CombSearch {
 public:
  CombSearch(int n, const std::vector<std::pair<int, int>>& edges, const double* x) : n_(n), adj_(n), deg_(n, 0.0) {
    const int ncols = static_cast<int>(edges.size());
    for (int j = 0; j < ncols; ++j) {
      if (x[j] <= kZeroTol) continue;
      adj_[edges[j].first].emplace_back(edges[j].second, x[j]);
      adj_[edges[j].second].emplace_back(edges[j].first, x[j]);
      deg_[edges[j].first] += x[j];
      deg_[edges[j].second] += x[j];
    }
  }

  /// Loads a comb row: false unless it is a comb (k ≥ 3 odd disjoint teeth, each meeting H and V \ H).
  bool load(const CutRow& row) {
    const int k = static_cast<int>(row.sets.size()) - 1;
    if (k < 3 || k % 2 == 0) return false;
    member_.assign(static_cast<std::size_t>(k) + 1, std::vector<char>(n_, 0));
    size_.assign(static_cast<std::size_t>(k) + 1, 0);
    tooth_of_.assign(n_, -1);
    for (int s = 0; s <= k; ++s) {
      for (int v : row.sets[s].nodes) member_[s][v] = 1;
      size_[s] = static_cast<int>(row.sets[s].nodes.size());
      if (s == 0) continue;
      for (int v : row.sets[s].nodes) {
        if (tooth_of_[v] >= 0) return false;
        tooth_of_[v] = s;
      }
      if (!toothSplit(s)) return false;
    }
    cut_.assign(static_cast<std::size_t>(k) + 1, 0.0);
    for (int s = 0; s <= k; ++s) cut_[s] = cutValue(s);
    return true;
  }

  /// Greedy single-node moves (into or out of a set) that lower Σ x(δ(S)) and keep a comb, at most max_moves.
  void tighten(int max_moves) {
    const int sets = static_cast<int>(member_.size());
    for (int moves = 0; moves < max_moves;) {
      double best = -1e-9;
      int best_set = -1;
      int best_node = -1;
      for (int s = 0; s < sets; ++s) {
        for (int v = 0; v < n_; ++v) {
          if (!onBoundary(s, v)) continue;
          const double change = toggleChange(s, v);
          if (change < best && toggleKeepsComb(s, v)) {
            best = change;
            best_set = s;
            best_node = v;
          }
        }
      }
      if (best_set < 0) return;
      toggle(best_set, best_node, best);
      ++moves;
    }
  }

  /// Σ x(δ(S)) − rhs (negative: violated).
  double slack() const {
    double lhs = 0.0;
    for (double c : cut_) lhs += c;
    return lhs - (3.0 * static_cast<double>(member_.size() - 1) + 1.0);
  }

  CutRow row() const {
    CutRow r;
    r.rhs = 3.0 * static_cast<double>(member_.size() - 1) + 1.0;
    for (const auto& m : member_) {
      std::vector<int> nodes;
      for (int v = 0; v < n_; ++v)
        if (m[v] != 0) nodes.push_back(v);
      r.sets.push_back(makeCutSet(n_, std::move(nodes)));
    }
    return r;
  }

 private:
  double cutValue(int s) const {
    double c = 0.0;
    for (int v = 0; v < n_; ++v)
      if (member_[s][v] != 0)
        for (auto [u, w] : adj_[v]) c += member_[s][u] == 0 ? w : 0.0;
    return c;
  }
  /// x(v, S \ {v}).
  double into(int s, int v) const {
    double w = 0.0;
    for (auto [u, xe] : adj_[v]) w += member_[s][u] != 0 ? xe : 0.0;
    return w;
  }
  bool onBoundary(int s, int v) const {
    for (auto [u, xe] : adj_[v])
      if (member_[s][u] != member_[s][v]) return true;
    return false;
  }
  /// Change of x(δ(S)) when v enters or leaves S.
  double toggleChange(int s, int v) const {
    const double w = into(s, v);
    return member_[s][v] != 0 ? 2.0 * w - deg_[v] : deg_[v] - 2.0 * w;
  }
  /// Tooth s has nodes inside and outside the handle.
  bool toothSplit(int s) const {
    bool inside = false;
    bool outside = false;
    for (int v = 0; v < n_ && !(inside && outside); ++v) {
      if (member_[s][v] == 0) continue;
      (member_[0][v] != 0 ? inside : outside) = true;
    }
    return inside && outside;
  }
  bool toggleKeepsComb(int s, int v) {
    if (s > 0 && member_[s][v] == 0 && tooth_of_[v] >= 0) return false;  // teeth stay disjoint
    const int affected = s > 0 ? s : tooth_of_[v];
    const int new_size = size_[s] + (member_[s][v] != 0 ? -1 : 1);
    if (new_size < 1 || (s == 0 && new_size > n_ - 1)) return false;
    if (affected < 0) return true;
    member_[s][v] ^= 1;
    const bool ok = toothSplit(affected);
    member_[s][v] ^= 1;
    return ok;
  }
  void toggle(int s, int v, double change) {
    const bool leaving = member_[s][v] != 0;
    member_[s][v] = leaving ? 0 : 1;
    size_[s] += leaving ? -1 : 1;
    if (s > 0) tooth_of_[v] = leaving ? -1 : s;
    cut_[s] += change;
  }

  int n_;
  std::vector<std::vector<std::pair<int, double>>> adj_;
  std::vector<double> deg_;
  std::vector<std::vector<char>> member_;
  std::vector<int> size_;
  std::vector<int> tooth_of_;
  std::vector<double> cut_;
};

}  // namespace

void tightenCombs(int n, const std::vector<std::pair<int, int>>& edges, const double* x,
                  const std::vector<const CutRow*>& candidates, std::vector<CutRow>& out) {
  CombSearch search(n, edges, x);
  std::set<std::vector<std::vector<int>>> seen;
  for (const CutRow* candidate : candidates) {
    if (!search.load(*candidate)) continue;
    search.tighten(2 * n);
    if (search.slack() >= -kViolation) continue;
    CutRow row = search.row();
    std::vector<std::vector<int>> key;
    for (const CutSet& s : row.sets) key.push_back(s.nodes);
    std::sort(key.begin() + 1, key.end());
    if (seen.insert(std::move(key)).second) out.push_back(std::move(row));
  }
}

}  // namespace hnav::tsp::detail
