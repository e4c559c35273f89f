#pragma once
// Internal: the open nodes of the branch-and-cut search and their selection order.

#include <algorithm>
#include <limits>
#include <utility>
#include <vector>

namespace hnav::tsp::detail {

/// A branch-and-bound node: its bound and the column fixings on the way from the root.
struct SearchNode {
  double bound = -std::numeric_limits<double>::infinity();
  int depth = 0;
  std::vector<std::pair<int, char>> fixes;  // (column, value)
  std::vector<std::pair<int, char>> set_fixes;  // (row id of a subtour row, 0: x(δ(S)) = 2, 1: x(δ(S)) ≥ 4)
  /// The exact separators are stopped here: by this node's own rounds or an ancestor's (exact_stop_inherit).
  bool exact_stopped = false;
};

/// Open nodes: best bound first, except that the search dives into one child of the node just branched on (its LP
/// re-solves from a nearly optimal basis) until that dive is pruned.
class OpenNodes {
 public:
  void push(SearchNode node) {
    nodes_.push_back(std::move(node));
    std::push_heap(nodes_.begin(), nodes_.end(), worse);
  }
  void dive(SearchNode node) { dive_.push_back(std::move(node)); }
  SearchNode pop() {
    if (!dive_.empty()) {
      SearchNode node = std::move(dive_.back());
      dive_.pop_back();
      return node;
    }
    std::pop_heap(nodes_.begin(), nodes_.end(), worse);
    SearchNode node = std::move(nodes_.back());
    nodes_.pop_back();
    return node;
  }
  bool empty() const { return nodes_.empty() && dive_.empty(); }
  double minBound() const {
    double b = std::numeric_limits<double>::infinity();
    for (const auto& n : nodes_) b = std::min(b, n.bound);
    for (const auto& n : dive_) b = std::min(b, n.bound);
    return b;
  }

 private:
  static bool worse(const SearchNode& a, const SearchNode& b) {
    if (a.bound != b.bound) return a.bound > b.bound;
    return a.depth < b.depth;
  }
  std::vector<SearchNode> nodes_;
  std::vector<SearchNode> dive_;
};

}  // namespace hnav::tsp::detail
