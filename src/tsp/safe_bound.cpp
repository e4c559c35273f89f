// What the optimality proof of the branch-and-cut search rests on, kept apart from the search itself:
//  - dualBound: a lower bound on every tour of a node, recomputed from the LP duals over every edge of the complete
//    graph and made rigorous by an explicit a-priori bound on its floating-point rounding error;
//  - fixByReducedCost: edges fixed to 0 or 1 for good, with the same error margin on each reduced cost;
//  - fixAtNode: columns fixed the same way for a node's subtree, from that node's duals (node_fixing);
//  - acceptTour: the check of every integral LP solution before it becomes the incumbent;
//  - infeasibilityProved: the check of CLP's certificate before an infeasible node is closed (and the edges outside
//    the LP that keep it from proving the node, which the search then adds: Farkas pricing).
//
// The bound (Lagrangian duality): for any duals y_v of the degree rows and y_r of the cut rows (y_r ≥ 0 on rows
// that only have a lower bound), every tour x of the node costs at least
//   B(y) = Σ_v 2 y_v + Σ_r rhs_r y_r + Σ_e min(r_e · lo_e, r_e · up_e),   r_e = c_e − y_u − y_v − Σ_r a_re y_r,
// over all allowed edges e = (u, v) with the node's column bounds lo_e, up_e ∈ {0, 1} (0 and 1 outside the LP;
// edges eliminated by reduced-cost fixing are 0 in every tour that can beat the incumbent and are left out). This
// holds for any y, so the LP's accuracy does not matter; only the arithmetic of B must be bounded. That is done by
// standard error analysis of round-to-nearest arithmetic (unit roundoff u = 2^-53 for double, u_L for long double,
// γ_k = k u / (1 − k u)), rather than by switching the rounding mode: it needs no compiler support for directed
// rounding (GCC's -frounding-math is documented as incomplete) and adds only a few flops per edge to the O(n²) loop.
// With m the largest number of cut sets holding one node:
//  - r_e is a double expression in which every term (c_e, y_u, y_v, the y_r of the sums π_u, π_v, w_e) passes
//    through at most m + 5 roundings, so |r_e − fl(r_e)| ≤ γ_{m+5} (|c_e| + M_u + M_v) with M_v = |y_v| + 2 P_v and
//    P_v = Σ |y_r| over the sets holding v (w_e's terms are bounded by min(P_u, P_v));
//  - the term min(r_e lo_e, r_e up_e) is 1-Lipschitz in r_e (bounds in [0, 1]), so it errs by at most that
//    bound E_e, and not at all when lo_e = up_e = 0, or when lo_e = 0 < up_e and fl(r_e) > E_e (both the computed
//    and the exact r_e are positive, the term is 0): only the few edges near or in the LP support add E_e;
//  - B is summed in long double over its N non-zero terms: that sum errs by at most γ_L,N+1 Σ |terms| more.
// The computed B minus that margin (and the final conversion to double) is a rigorous lower bound on the exact B;
// measured on the TSPLIB instances the margin is below 1e-13 of the bound. For integer costs it is then rounded up
// to an integer without any tolerance (BranchAndCut::effective).
//
// Infeasible nodes: with zero costs and row multipliers y from CLP's infeasibility ray, B(y) > 0 proves that no x
// within the node's bounds satisfies its rows (a Farkas certificate, checked with the same error margin), so a
// node CLP declares infeasible is closed only when its ray passes that check; otherwise the search reports an LP
// failure and claims no optimality.

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "tsp/branch_and_cut_search.hpp"

namespace hnav::tsp::detail {
namespace {

constexpr double kUnitRoundoff = std::numeric_limits<double>::epsilon() / 2.0;
constexpr double kUnitRoundoffLong = static_cast<double>(std::numeric_limits<long double>::epsilon() / 2.0L);

/// γ_k = k u / (1 − k u) for unit roundoff u: the relative error bound of k successive roundings.
double roundingGamma(double k, double u) { return k * u / (1.0 - k * u); }

/// A double at or below v, where x is a computed value with |x − v| ≤ error + u |x| (one final rounding).
/// The margin is inflated by (1 + 8u) so that the rounding of this subtraction cannot undo it.
double safelyBelow(double x, double error) {
  const double margin = (error + 2.0 * kUnitRoundoff * std::abs(x)) * (1.0 + 8.0 * kUnitRoundoff);
  return x - margin;
}

}  // namespace

double BranchAndCut::dualBound(std::vector<std::pair<double, std::size_t>>* negatives, std::vector<double>* rc,
                               std::vector<std::pair<double, double>>* col_rc) {
  return lagrangianBound(lp_.dualRowSolution(), 1.0, negatives, rc, col_rc);
}

bool BranchAndCut::infeasibilityProved(std::vector<std::pair<int, int>>* ray_edges) {
  // A Farkas certificate: row multipliers y with B(y) > 0 for zero costs prove that no x within the node's bounds
  // satisfies the rows (B(t y) = t B(y) grows without bound). CLP's ray is checked in both signs, rigorously.
  double* ray = lp_.infeasibilityRay();
  if (ray == nullptr) return false;
  const int rows = lp_.getNumRows();
  std::vector<double> y(ray, ray + rows);
  delete[] ray;
  // ray_edges: CLP proves only the LP's columns infeasible; the edges outside the LP whose terms (ray reduced cost
  // r < 0, at their bound 1) keep B(y) from being positive are what the node needs (Farkas pricing). They are
  // taken from the sign whose B(y) with those terms left out is positive (the sign that certifies the LP).
  double best_lp_part = 0.0;
  for (int sign = 0; sign < 2; ++sign) {
    if (sign == 1) {
      for (double& v : y) v = -v;
    }
    std::vector<std::pair<double, std::size_t>> negatives;
    const double b = lagrangianBound(y.data(), 0.0, ray_edges != nullptr ? &negatives : nullptr, nullptr);
    if (b > 0.0) return true;
    double outside = 0.0;
    for (const auto& [r, e] : negatives) outside += r;
    if (ray_edges == nullptr || negatives.empty() || b - outside <= best_lp_part) continue;
    best_lp_part = b - outside;
    std::sort(negatives.begin(), negatives.end());
    const std::size_t take = std::min<std::size_t>(negatives.size(), static_cast<std::size_t>(std::max(50, n_)));
    ray_edges->clear();
    for (std::size_t i = 0; i < take; ++i)
      ray_edges->emplace_back(static_cast<int>(negatives[i].second / n_), static_cast<int>(negatives[i].second % n_));
  }
  return false;
}

double BranchAndCut::lagrangianBound(const double* y, double cost_weight,
                                     std::vector<std::pair<double, std::size_t>>* negatives, std::vector<double>* rc,
                                     std::vector<std::pair<double, double>>* col_rc) {
  if (col_rc != nullptr) col_rc->assign(col_edge_.size(), {0.0, 0.0});
  const double* lo = lp_.columnLower();
  const double* up = lp_.columnUpper();
  std::vector<double> pi(n_, 0.0);
  std::vector<double> pi_abs(n_, 0.0);  // P_v
  std::vector<int> holding(n_, 0);      // cut sets holding v
  long double bound = 0.0L;
  double head_abs = 0.0;  // Σ |head terms|
  for (int v = 0; v < n_; ++v) {
    bound += 2.0L * y[v];
    head_abs += 2.0 * std::abs(y[v]);
  }
  long terms = n_;
  std::vector<std::pair<const CutSet*, double>> active;
  const double* row_lo = lp_.rowLower();
  const double* row_up = lp_.rowUpper();
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    // y ≥ 0 prices the row's lower bound; y < 0 is only valid against a finite upper bound (x(δ(S)) = 2 branches).
    const double up_r = row_up[n_ + r];
    const double yr = up_r < 1e20 ? y[n_ + r] : std::max(0.0, y[n_ + r]);
    if (yr == 0.0) continue;
    const double rhs = yr > 0.0 ? row_lo[n_ + r] : up_r;
    bound += static_cast<long double>(rhs) * yr;
    head_abs += std::abs(rhs * yr) * (1.0 + kUnitRoundoff);
    ++terms;
    for (const auto& s : rows_[r].sets) {
      active.emplace_back(&s, yr);
      for (std::size_t a = 0; a < s.nodes.size(); ++a) {
        const int u = s.nodes[a];
        pi[u] += yr;
        pi_abs[u] += std::abs(yr);
        ++holding[u];
        for (std::size_t b = a + 1; b < s.nodes.size(); ++b) w_[idx(u, s.nodes[b])] += yr;
      }
    }
  }
  // Per-node magnitudes M_v and the relative error factor of every reduced cost (see the file comment).
  std::vector<double>& magnitude = magnitude_scratch_;
  magnitude.assign(n_, 0.0);
  int most_holding = 0;
  double most_magnitude = 0.0;
  for (int v = 0; v < n_; ++v) {
    magnitude[v] = std::abs(y[v]) + 2.0 * pi_abs[v];
    most_holding = std::max(most_holding, holding[v]);
    most_magnitude = std::max(most_magnitude, magnitude[v]);
  }
  const double edge_gamma = roundingGamma(most_holding + 5.0, kUnitRoundoff);
  if (rc != nullptr) {
    rc->assign(static_cast<std::size_t>(n_) * n_, 0.0);
    root_magnitude_ = magnitude;
    root_gamma_ = edge_gamma;
  }
  double edge_error = 0.0;  // Σ of the per-edge error bounds of the terms that may differ from the exact ones
  double edge_abs = 0.0;    // Σ |edge terms|
  // A cheap test first: r above this (with u's magnitude and the largest one) is above every edge's E_e.
  const double filter_gamma = edge_gamma * (1.0 + 1e-6);
  for (int u = 0; u < n_; ++u) {
    const double reach = filter_gamma * (magnitude[u] + most_magnitude);
    for (int v = u + 1; v < n_; ++v) {
      if (!g_.allowed(u, v) || eliminated_[idx(u, v)] != 0) continue;
      const double c = cost(u, v) * cost_weight;  // exact: the weight is 1 or 0; c ≥ 0
      const double r = c - y[u] - y[v] - pi[u] - pi[v] + 2.0 * w_[idx(u, v)];
      const int col = col_of_[idx(u, v)];
      const double l = col >= 0 ? lo[col] : 0.0;
      const double h = col >= 0 ? up[col] : 1.0;
      const double term = r < 0.0 ? r * h : r * l;  // exact: l, h ∈ {0, 1}
      bound += term;
      // min(r l, r h) is exact for l = h = 0, and for l = 0 < h when r and the exact r are both positive.
      if (h != 0.0 && (l != 0.0 || r <= filter_gamma * c + reach)) {
        const double error = edge_gamma * (c + magnitude[u] + magnitude[v]);
        if (l != 0.0 || r <= error) {
          edge_error += error;
          edge_abs += std::abs(term);
          ++terms;
        }
      }
      if (col < 0 && r < -1e-9 && negatives != nullptr) negatives->emplace_back(r, idx(u, v));
      if (rc != nullptr) (*rc)[idx(u, v)] = r;
      if (col_rc != nullptr && col >= 0) (*col_rc)[col] = {r, edge_gamma * (c + magnitude[u] + magnitude[v])};
    }
  }
  for (const auto& [s, yr] : active) {
    for (std::size_t a = 0; a < s->nodes.size(); ++a)
      for (std::size_t b = a + 1; b < s->nodes.size(); ++b) w_[idx(s->nodes[a], s->nodes[b])] = 0.0;
  }
  // The long double sum of `terms` non-zero terms, then the margin; (1 + 1e-6) covers the rounding of the
  // margin's own arithmetic.
  const double sum_gamma = roundingGamma(static_cast<double>(terms) + 1.0, kUnitRoundoffLong);
  const double error = (edge_error + sum_gamma * (head_abs + edge_abs + edge_error)) * (1.0 + 1e-6);
  return safelyBelow(static_cast<double>(bound), error);
}

void BranchAndCut::fixByReducedCost() {
  if (!have_root_) return;
  for (int u = 0; u < n_; ++u) {
    for (int v = u + 1; v < n_; ++v) {
      if (!g_.allowed(u, v) || eliminated_[idx(u, v)] != 0 || g_.isForced(u, v)) continue;
      const double r = root_rc_[idx(u, v)];
      const int col = col_of_[idx(u, v)];
      // |r − exact reduced cost| ≤ error; the root bound is rigorous already. Forcing the edge in (r > 0) or out
      // (r < 0, edge at its upper bound 1) raises the root bound by at least |exact r|.
      const double error = root_gamma_ * (std::abs(cost(u, v)) + root_magnitude_[u] + root_magnitude_[v]);
      if (r > 0.0 && prunable(safelyBelow(root_bound_ + r, error))) {
        eliminated_[idx(u, v)] = 1;
        ++eliminated_count_;
        if (col >= 0) gub_[col] = 0.0;
      } else if (r < 0.0 && col >= 0 && prunable(safelyBelow(root_bound_ - r, error))) {
        glb_[col] = 1.0;
      }
    }
  }
}

int BranchAndCut::fixAtNode(SearchNode& node) {
  std::vector<std::pair<double, double>> col_rc;
  const double bound = dualBound(nullptr, nullptr, &col_rc);
  // bound is the rigorous B(y) of the duals col_rc came from, with every free column's term min(r lo, r up) at the
  // node's bounds 0 and 1: forcing such a column to 1 (r > 0) or to 0 (r < 0) changes only its term, raising B(y)
  // by |exact r| ≥ |r| − error for every tour of the node with that column so. Every tour of the subtree satisfies
  // the node's rows and bounds, so the fixing holds in the whole subtree, and a better incumbent later only makes
  // it more so.
  const double* lo = lp_.columnLower();
  const double* up = lp_.columnUpper();
  int fixed = 0;
  for (std::size_t j = 0; j < col_rc.size(); ++j) {
    if (lo[j] != 0.0 || up[j] != 1.0) continue;
    const auto [r, error] = col_rc[j];
    if (r == 0.0) continue;
    if (!prunable(safelyBelow(bound + std::abs(r), error))) continue;
    const char value = r > 0.0 ? 0 : 1;
    if (value == 1 && !params_.node_fix_ones) continue;
    node.fixes.emplace_back(static_cast<int>(j), value);
    ++fixed;
    node_fixed_ones_ += value;
  }
  node_fixed_ += fixed;
  return fixed;
}

bool BranchAndCut::acceptTour(const double* x) {
  // The edges at 1 must form one Hamiltonian cycle of allowed edges that uses every forced edge.
  std::vector<std::array<int, 2>> adj(n_, {-1, -1});
  for (std::size_t j = 0; j < col_edge_.size(); ++j) {
    if (x[j] <= 0.5) continue;
    const auto [u, v] = col_edge_[j];
    if (!g_.allowed(u, v)) return false;
    for (const auto& [a, b] : {std::pair{u, v}, std::pair{v, u}}) {
      if (adj[a][0] < 0) {
        adj[a][0] = b;
      } else if (adj[a][1] < 0) {
        adj[a][1] = b;
      } else {
        return false;  // degree above 2
      }
    }
  }
  for (const auto& mates : adj)
    if (mates[1] < 0) return false;  // degree below 2
  std::vector<char> seen(n_, 0);
  std::vector<int> tour{0};
  seen[0] = 1;
  for (int prev = -1, cur = 0; static_cast<int>(tour.size()) < n_;) {
    const int next = adj[cur][0] != prev ? adj[cur][0] : adj[cur][1];
    if (seen[next] != 0) return false;  // a subtour closed early
    seen[next] = 1;
    tour.push_back(next);
    prev = cur;
    cur = next;
  }
  const int last = tour.back();
  if (adj[last][0] != 0 && adj[last][1] != 0) return false;
  for (const auto& [a, b] : g_.forced)
    if (adj[a][0] != b && adj[a][1] != b) return false;
  const double tour_cost = g_.tourCost(tour) * scale_;  // recomputed from the costs, not taken from the LP
  if (!std::isfinite(tour_cost)) return false;
  if (tour_cost < ub_) {
    ub_ = tour_cost;
    best_tour_ = tour;
    fixByReducedCost();
  }
  return true;
}

}  // namespace hnav::tsp::detail
