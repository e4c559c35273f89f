#include <algorithm>
#include <limits>

#include "hnav/tsp/min_cut.hpp"

namespace hnav::tsp {
namespace {

/// Dinic's maximum flow on an undirected graph (each edge is a pair of opposite arcs of equal capacity).
class MaxFlow {
 public:
  MaxFlow(int n, const std::vector<WeightedEdge>& edges) : n_(n), head_(n, -1), level_(n), it_(n) {
    for (const auto& e : edges) {
      if (e.u == e.v || e.weight <= 0.0) continue;
      addArc(e.u, e.v, e.weight);
      addArc(e.v, e.u, e.weight);
    }
    cap0_ = cap_;
  }

  /// Value of a minimum s–t cut; side[v] = 1 for the nodes on s's side.
  double run(int s, int t, std::vector<char>& side) {
    cap_ = cap0_;
    double flow = 0.0;
    while (bfs(s, t)) {
      std::fill(it_.begin(), it_.end(), 0);
      for (int v = 0; v < n_; ++v) it_[v] = head_[v];
      for (;;) {
        const double f = dfs(s, t, std::numeric_limits<double>::infinity());
        if (f <= kEps) break;
        flow += f;
      }
    }
    side.assign(n_, 0);
    for (int v = 0; v < n_; ++v) side[v] = level_[v] >= 0 ? 1 : 0;
    return flow;
  }

 private:
  static constexpr double kEps = 1e-12;
  void addArc(int a, int b, double c) {
    to_.push_back(b);
    cap_.push_back(c);
    next_.push_back(head_[a]);
    head_[a] = static_cast<int>(to_.size()) - 1;
  }
  bool bfs(int s, int t) {
    std::fill(level_.begin(), level_.end(), -1);
    queue_.clear();
    level_[s] = 0;
    queue_.push_back(s);
    for (std::size_t head = 0; head < queue_.size(); ++head) {
      const int v = queue_[head];
      for (int a = head_[v]; a >= 0; a = next_[a]) {
        if (cap_[a] > kEps && level_[to_[a]] < 0) {
          level_[to_[a]] = level_[v] + 1;
          queue_.push_back(to_[a]);
        }
      }
    }
    return level_[t] >= 0;
  }
  double dfs(int v, int t, double pushed) {
    if (v == t) return pushed;
    for (int& a = it_[v]; a >= 0; a = next_[a]) {
      const int w = to_[a];
      if (cap_[a] <= kEps || level_[w] != level_[v] + 1) continue;
      const double f = dfs(w, t, std::min(pushed, cap_[a]));
      if (f > kEps) {
        cap_[a] -= f;
        cap_[a ^ 1] += f;
        return f;
      }
    }
    return 0.0;
  }

  int n_;
  std::vector<int> head_, to_, next_;
  std::vector<double> cap_, cap0_;
  std::vector<int> level_, it_;
  std::vector<int> queue_;  ///< bfs's queue, kept to reuse its storage
};

}  // namespace

CutTree gomoryHuTree(int n, const std::vector<WeightedEdge>& edges) {
  checkWeightedGraph("gomoryHuTree", n, edges, 1);
  CutTree tree;
  tree.parent.assign(n, 0);
  tree.value.assign(n, 0.0);
  MaxFlow flow(n, edges);
  std::vector<char> side;
  for (int s = 1; s < n; ++s) {
    const int t = tree.parent[s];
    const double value = flow.run(s, t, side);
    tree.value[s] = value;
    for (int i = 0; i < n; ++i) {
      if (i != s && side[i] != 0 && tree.parent[i] == t) tree.parent[i] = s;
    }
    if (side[tree.parent[t]] != 0) {
      tree.parent[s] = tree.parent[t];
      tree.parent[t] = s;
      tree.value[s] = tree.value[t];
      tree.value[t] = value;
    }
  }
  return tree;
}

}  // namespace hnav::tsp
