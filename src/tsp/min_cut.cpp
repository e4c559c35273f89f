#include "hnav/tsp/min_cut.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "hnav/core/error.hpp"

namespace hnav::tsp {

void checkWeightedGraph(const char* what, int n, const std::vector<WeightedEdge>& edges, int min_nodes) {
  if (n < min_nodes) {
    throw InputError(what, "needs at least " + std::to_string(min_nodes) + " nodes, got " + std::to_string(n));
  }
  for (std::size_t k = 0; k < edges.size(); ++k) {
    const WeightedEdge& e = edges[k];
    if (e.u < 0 || e.u >= n || e.v < 0 || e.v >= n) {
      throw InputError(what, "edge " + std::to_string(k) + " joins nodes outside 0.." + std::to_string(n - 1));
    }
    if (!(e.weight >= 0.0) || !std::isfinite(e.weight)) {
      throw InputError(what, "edge " + std::to_string(k) + " has a negative or non-finite weight");
    }
  }
}

Cut stoerWagner(int n, const std::vector<WeightedEdge>& edges, double threshold, std::vector<Cut>* phase_cuts) {
  checkWeightedGraph("stoerWagner", n, edges, 2);
  std::vector<double> w(static_cast<std::size_t>(n) * n, 0.0);
  for (const auto& e : edges) {
    if (e.u == e.v) continue;
    w[static_cast<std::size_t>(e.u) * n + e.v] += e.weight;
    w[static_cast<std::size_t>(e.v) * n + e.u] += e.weight;
  }
  std::vector<std::vector<int>> members(n);
  for (int i = 0; i < n; ++i) members[i] = {i};
  std::vector<int> alive(n);
  std::iota(alive.begin(), alive.end(), 0);
  Cut best;
  best.value = std::numeric_limits<double>::infinity();
  std::vector<double> key(n);
  std::vector<char> added(n);
  while (alive.size() > 1) {
    // Maximum adjacency ordering from alive[0].
    for (int v : alive) {
      key[v] = 0.0;
      added[v] = 0;
    }
    int prev = -1;
    int last = alive[0];
    for (std::size_t step = 0; step < alive.size(); ++step) {
      int pick = -1;
      for (int v : alive) {
        if (added[v] == 0 && (pick < 0 || key[v] > key[pick])) pick = v;
      }
      if (pick < 0) break;
      added[static_cast<std::size_t>(pick)] = 1;
      prev = last;
      last = pick;
      for (int v : alive) {
        if (added[v] == 0) key[v] += w[static_cast<std::size_t>(pick) * n + v];
      }
    }
    const double phase_value = key[last];
    if (phase_value < best.value) {
      best.value = phase_value;
      best.side = members[last];
    }
    if (phase_cuts != nullptr && phase_value < threshold) {
      Cut c;
      c.side = members[last];
      c.value = phase_value;
      std::sort(c.side.begin(), c.side.end());
      phase_cuts->push_back(std::move(c));
    }
    // Merge last into prev.
    members[prev].insert(members[prev].end(), members[last].begin(), members[last].end());
    for (int v : alive) {
      w[static_cast<std::size_t>(prev) * n + v] += w[static_cast<std::size_t>(last) * n + v];
      w[static_cast<std::size_t>(v) * n + prev] = w[static_cast<std::size_t>(prev) * n + v];
    }
    w[static_cast<std::size_t>(prev) * n + prev] = 0.0;
    alive.erase(std::find(alive.begin(), alive.end(), last));
  }
  std::sort(best.side.begin(), best.side.end());
  return best;
}

std::vector<std::vector<int>> connectedComponents(int n, const std::vector<WeightedEdge>& edges, double min_weight) {
  checkWeightedGraph("connectedComponents", n, edges, 0);
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) {
      parent[x] = parent[parent[x]];
      x = parent[x];
    }
    return x;
  };
  for (const auto& e : edges) {
    if (e.weight > min_weight) parent[find(e.u)] = find(e.v);
  }
  std::vector<int> index(n, -1);
  std::vector<std::vector<int>> out;
  for (int v = 0; v < n; ++v) {
    const int r = find(v);
    if (index[r] < 0) {
      index[r] = static_cast<int>(out.size());
      out.emplace_back();
    }
    out[index[r]].push_back(v);
  }
  return out;
}

}  // namespace hnav::tsp
