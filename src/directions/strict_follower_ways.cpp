// The strict follower's stranger at a junction (strict_follower_ways.hpp): the natural continuation, the junctions
// it notices and where "follow the path" leads.

#include "directions/strict_follower_ways.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace hnav::directions::strict {

bool StrangerWays::isJunction(int node, int arrival) const {
  if (o_.crossings_not_junctions && acrossStreet(arrival)) {
    const int on = natural(node, arrival);
    if (on >= 0 && acrossStreet(on)) return false;  // half-way across a street on a crossing
  }
  int seen = 0;
  for (const int b : branches(node, arrival)) seen += notices(arrival, b) ? 1 : 0;
  return seen >= 2;
}

int StrangerWays::natural(int node, int arrival) const {
  std::vector<int> options;
  for (const int b : branches(node, arrival)) {
    if (notices(arrival, b)) options.push_back(b);
  }
  if (options.empty()) options = branches(node, arrival);
  const int name = streetOf(arrival);
  int named = -1, named_count = 0, best = -1;
  double best_bend = 1e9, next_bend = 1e9;
  for (const int b : options) {
    const double a = std::abs(bend(node, arrival, b));
    if (name >= 0 && streetOf(b) == name && a < o_.same_name_max_bend_deg * kPerDegree) named = b;
    if (name >= 0 && streetOf(b) == name) ++named_count;
    if (a < best_bend) {
      next_bend = best_bend, best_bend = a, best = b;
    } else if (a < next_bend) {
      next_bend = a;
    }
  }
  if (named_count == 1 && named >= 0) return named;
  if (best >= 0 && best_bend < o_.straight_max_bend_deg * kPerDegree &&
      next_bend >= best_bend + o_.straight_margin_deg * kPerDegree) {
    return best;
  }
  // Nearly as straight as each other: keep to the same kind of way, if only one is.
  int kind = -1, kinds = 0;
  for (const int b : options) {
    if (std::abs(bend(node, arrival, b)) >= o_.straight_max_bend_deg * kPerDegree) continue;
    if (kindOf(b) == kindOf(arrival)) ++kinds, kind = b;
  }
  return kinds == 1 ? kind : -1;
}

int StrangerWays::onPath(int node, int arrival) const {
  const int n = natural(node, arrival);
  if (n >= 0 || kindOf(arrival) != StreetCategory::kFootway) return n;
  int best = -1;
  double best_bend = 1e9, next_bend = 1e9;
  for (const int b : branches(node, arrival)) {
    if (!notices(arrival, b)) continue;
    const double a = std::abs(bend(node, arrival, b));
    if (a < best_bend) {
      next_bend = best_bend, best_bend = a, best = b;
    } else {
      next_bend = std::min(next_bend, a);
    }
  }
  const bool path = best >= 0 && kindOf(best) == StreetCategory::kFootway;
  return path && best_bend < o_.path_max_bend_deg * kPerDegree &&
                 next_bend >= best_bend + o_.path_margin_deg * kPerDegree
             ? best
             : -1;
}

}  // namespace hnav::directions::strict
