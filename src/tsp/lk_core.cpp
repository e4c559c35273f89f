#include "tsp/lk_core.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <exception>
#include <random>
#include <thread>

namespace hnav::tsp::detail {

std::vector<std::vector<int>> nearestNeighbours(const CoreGraph& g, int k) {
  std::vector<std::vector<int>> out(g.n);
  std::vector<int> cand;
  for (int a = 0; a < g.n; ++a) {
    cand.clear();
    for (int b = 0; b < g.n; ++b)
      if (g.allowed(a, b)) cand.push_back(b);
    const int kk = std::min<int>(k, static_cast<int>(cand.size()));
    auto less = [&](int x, int y) { return g.c(a, x) < g.c(a, y) || (g.c(a, x) == g.c(a, y) && x < y); };
    std::partial_sort(cand.begin(), cand.begin() + kk, cand.end(), less);
    out[a].assign(cand.begin(), cand.begin() + kk);
  }
  return out;
}

namespace {

/// Array-based tour with O(n) flips and the search state of one LK run.
class LkEngine {
 public:
  LkEngine(const CoreGraph& g, std::vector<int> start, const LkParams& params)
      : g_(g), n_(g.n), tour_(std::move(start)), pos_(n_), params_(params), rng_(params.seed) {
    deadline_ = std::chrono::steady_clock::now() +
                std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                    std::chrono::duration<double>(params.time_limit_s));
    for (int i = 0; i < n_; ++i) pos_[tour_[i]] = i;
    neigh_ = params.candidates != nullptr ? *params.candidates : nearestNeighbours(g, params.neighbours);
    cost_ = g.tourCost(tour_);
    in_queue_.assign(n_, 0);
    // Asymmetric problems (2n-node form: every other edge forced) move cities as in/out pairs: longer segments.
    if (2 * static_cast<int>(g.forced.size()) >= n_) max_segment_ = 6;
  }

  LkOutcome run();

 private:
  int next(int a) const { return tour_[pos_[a] + 1 == n_ ? 0 : pos_[a] + 1]; }
  int prev(int a) const { return tour_[pos_[a] == 0 ? n_ - 1 : pos_[a] - 1]; }
  double c(int a, int b) const { return g_.c(a, b); }
  bool timeUp() const { return std::chrono::steady_clock::now() > deadline_; }
  double eps() const { return 1e-12 * std::max(1.0, std::abs(cost_)); }

  /// Reverses the tour positions i..j (forward, wrapping), or the complement when that is shorter.
  void reversePositions(int i, int j) {
    int len = (j - i + n_) % n_ + 1;
    if (2 * len > n_) {
      const int ni = (j + 1) % n_;
      const int nj = (i - 1 + n_) % n_;
      i = ni;
      j = nj;
      len = n_ - len;
    }
    for (int k = 0; k < len / 2; ++k) {
      const int a = tour_[i];
      const int b = tour_[j];
      tour_[i] = b;
      pos_[b] = i;
      tour_[j] = a;
      pos_[a] = j;
      i = i + 1 == n_ ? 0 : i + 1;
      j = j == 0 ? n_ - 1 : j - 1;
    }
  }
  /// Removes tour edges (a,b), (c,d) and adds (a,c), (b,d); b and d follow a and c in the same direction.
  void move2opt(int a, int b, int cc, int d) {
    if (b == next(a)) {
      reversePositions(pos_[b], pos_[cc]);
    } else {
      reversePositions(pos_[a], pos_[d]);
    }
  }
  void push(int a) {
    if (in_queue_[a] == 0) {
      in_queue_[a] = 1;
      queue_.push_back(a);
    }
  }

  bool lkFrom(int t1);
  void step(int level, int t1, int t2, double gain);
  bool orOptFrom(int s1);
  bool kick();
  void localSearch();

  struct Flip {
    int a, b, c, d;
  };

  const CoreGraph& g_;
  int n_;
  std::vector<int> tour_;
  std::vector<int> pos_;
  LkParams params_;
  std::mt19937_64 rng_;
  std::vector<std::vector<int>> neigh_;
  double cost_ = 0.0;
  int max_segment_ = 3;
  std::deque<int> queue_;
  std::vector<char> in_queue_;
  std::chrono::steady_clock::time_point deadline_;
  // LK chain state
  std::vector<Flip> flips_;
  double chain_start_cost_ = 0.0;
  double best_cost_ = 0.0;
  std::size_t best_depth_ = 0;
};

void LkEngine::step(int level, int t1, int t2, double gain) {
  struct Cand {
    int t3, t4;
    double score;
  };
  Cand cands[8];
  int count = 0;
  const int breadth = level == 0 ? 5 : level == 1 ? 3 : 1;
  const bool t2_is_next = t2 == next(t1);
  for (int t3 : neigh_[t2]) {
    const double g1 = gain - c(t2, t3);
    if (g1 <= eps()) break;  // neighbours are sorted by cost
    if (t3 == t1 || t3 == next(t2) || t3 == prev(t2)) continue;
    const int t4 = t2_is_next ? prev(t3) : next(t3);
    if (t4 == t2 || g_.isForced(t3, t4)) continue;
    const Cand cand{t3, t4, g1 + c(t3, t4)};
    // keep the `breadth` best by score
    int k = std::min(count, breadth);
    if (k == breadth && cands[k - 1].score >= cand.score) continue;
    if (k == breadth) --k;
    while (k > 0 && cands[k - 1].score < cand.score) {
      cands[k] = cands[k - 1];
      --k;
    }
    cands[k] = cand;
    count = std::min(count + 1, breadth);
  }
  for (int i = 0; i < count; ++i) {
    const int t3 = cands[i].t3;
    const int t4 = cands[i].t4;
    const double new_gain = cands[i].score;
    move2opt(t2, t1, t3, t4);
    flips_.push_back({t2, t1, t3, t4});
    const double tour_cost = chain_start_cost_ - new_gain + c(t1, t4);
    if (tour_cost < best_cost_ - eps()) {
      best_cost_ = tour_cost;
      best_depth_ = flips_.size();
    }
    if (level + 1 < params_.max_depth) step(level + 1, t1, t4, new_gain);
    if (best_depth_ > 0) return;
    // undo: the tour now has (t2,t3) and (t1,t4)
    move2opt(t2, t3, t1, t4);
    flips_.pop_back();
  }
}

bool LkEngine::lkFrom(int t1) {
  for (int side = 0; side < 2; ++side) {
    const int t2 = side == 0 ? next(t1) : prev(t1);
    if (g_.isForced(t1, t2)) continue;
    flips_.clear();
    chain_start_cost_ = cost_;
    best_cost_ = cost_;
    best_depth_ = 0;
    step(0, t1, t2, c(t1, t2));
    if (best_depth_ > 0) {
      while (flips_.size() > best_depth_) {
        const Flip f = flips_.back();
        move2opt(f.a, f.c, f.b, f.d);
        flips_.pop_back();
      }
      for (const Flip& f : flips_) {
        push(f.a);
        push(f.b);
        push(f.c);
        push(f.d);
      }
      cost_ = best_cost_;
      return true;
    }
  }
  return false;
}

bool LkEngine::orOptFrom(int s1) {
  if (n_ < 8) return false;
  for (int len = 1; len <= max_segment_; ++len) {
    int s2 = s1;
    for (int k = 1; k < len; ++k) s2 = next(s2);
    const int p = prev(s1);
    const int nx = next(s2);
    if (g_.isForced(p, s1) || g_.isForced(s2, nx) || !g_.allowed(p, nx)) continue;
    const double removal = c(p, s1) + c(s2, nx) - c(p, nx);
    if (removal <= eps()) continue;
    auto inSegment = [&](int v) {
      for (int k = 0, w = s1; k < len; ++k, w = next(w))
        if (w == v) return true;
      return false;
    };
    for (int end = 0; end < 2; ++end) {
      const int anchor = end == 0 ? s1 : s2;
      for (int x : neigh_[anchor]) {
        if (c(anchor, x) >= removal) break;
        if (inSegment(x)) continue;
        for (int dir = 0; dir < 2; ++dir) {
          const int u = dir == 0 ? x : prev(x);
          const int v = next(u);
          if (u == nx || v == p || inSegment(u) || inSegment(v) || g_.isForced(u, v)) continue;
          const double forward = c(u, s1) + c(s2, v) - c(u, v);
          const double reversed = c(u, s2) + c(s1, v) - c(u, v);
          const bool use_forward = forward <= reversed;
          const double added = std::min(forward, reversed);
          if (removal - added <= eps()) continue;
          // p S nx ... u v  ->  p nx ... u S v  (S reversed or not), as two or three flips.
          move2opt(p, s1, u, v);
          move2opt(p, u, nx, s2);
          if (use_forward && len > 1) move2opt(u, s2, s1, v);
          cost_ -= removal - added;
          for (int w : {p, nx, u, v, s1, s2}) push(w);
          return true;
        }
      }
    }
  }
  return false;
}

void LkEngine::localSearch() {
  while (!queue_.empty()) {
    const int a = queue_.front();
    queue_.pop_front();
    in_queue_[a] = 0;
    if (lkFrom(a) || orOptFrom(a)) push(a);
    if (timeUp()) break;
  }
  queue_.clear();
  std::fill(in_queue_.begin(), in_queue_.end(), 0);
}

bool LkEngine::kick() {
  // Segment double bridge: x B C y -> x C B y with short segments near a random position.
  const int max_len = std::max(1, std::min(50, (n_ - 2) / 3));
  std::uniform_int_distribution<int> pos_dist(0, n_ - 1);
  std::uniform_int_distribution<int> len_dist(1, max_len);
  for (int attempt = 0; attempt < 50; ++attempt) {
    const int i = pos_dist(rng_);
    const int l1 = len_dist(rng_);
    const int l2 = len_dist(rng_);
    auto at = [&](int k) { return tour_[(i + k) % n_]; };
    const int x = at(0), b0 = at(1), b1 = at(l1), c0 = at(l1 + 1), c1 = at(l1 + l2), y = at(l1 + l2 + 1);
    if (g_.isForced(x, b0) || g_.isForced(b1, c0) || g_.isForced(c1, y)) continue;
    if (!g_.allowed(x, c0) || !g_.allowed(c1, b0) || !g_.allowed(b1, y)) continue;
    const double delta = c(x, c0) + c(c1, b0) + c(b1, y) - c(x, b0) - c(b1, c0) - c(c1, y);
    std::vector<int> seg;
    seg.reserve(l1 + l2);
    for (int k = l1 + 1; k <= l1 + l2; ++k) seg.push_back(at(k));
    for (int k = 1; k <= l1; ++k) seg.push_back(at(k));
    for (int k = 0; k < l1 + l2; ++k) {
      const int p = (i + 1 + k) % n_;
      tour_[p] = seg[k];
      pos_[seg[k]] = p;
    }
    cost_ += delta;
    for (int w : {x, b0, b1, c0, c1, y}) push(w);
    return true;
  }
  return false;
}

LkOutcome LkEngine::run() {
  LkOutcome out;
  if (n_ < 5) {
    out.tour = tour_;
    out.cost = cost_;
    return out;
  }
  for (int a = 0; a < n_; ++a) push(tour_[a]);
  localSearch();
  const long max_kicks = params_.max_kicks >= 0 ? params_.max_kicks : 10L * n_;
  std::vector<int> saved_tour = tour_;
  double saved_cost = cost_;
  if (n_ >= 8) {
    for (long k = 0; k < max_kicks && !timeUp(); ++k) {
      if (!kick()) continue;  // no kick with free edges at this spot; try elsewhere
      ++out.kicks;
      localSearch();
      if (cost_ < saved_cost - eps()) {
        saved_tour = tour_;
        saved_cost = cost_;
        ++out.improvements;
      } else {
        tour_ = saved_tour;
        for (int p = 0; p < n_; ++p) pos_[tour_[p]] = p;
        cost_ = saved_cost;
      }
    }
  }
  out.tour = std::move(saved_tour);
  out.cost = g_.tourCost(out.tour);  // recomputed: no drift from incremental updates
  return out;
}

}  // namespace

LkOutcome improveTour(const CoreGraph& graph, std::vector<int> start, const LkParams& params) {
  LkEngine engine(graph, std::move(start), params);
  return engine.run();
}

LkOutcome improveTourParallel(const CoreGraph& graph, const std::vector<int>& start, const LkParams& params,
                              int threads) {
  if (threads <= 1) return improveTour(graph, start, params);
  std::vector<LkOutcome> results(threads);
  std::vector<std::exception_ptr> errors(threads);
  auto work = [&](int t) {
    try {
      LkParams p = params;
      p.seed = params.seed + 0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(t);
      results[t] = improveTour(graph, start, p);
    } catch (...) {
      errors[t] = std::current_exception();
    }
  };
  std::vector<std::thread> workers;
  for (int t = 1; t < threads; ++t) workers.emplace_back(work, t);
  work(0);
  for (auto& w : workers) w.join();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  int best = 0;
  long kicks = 0;
  long improvements = 0;
  for (int t = 0; t < threads; ++t) {
    if (results[t].cost < results[best].cost) best = t;
    kicks += results[t].kicks;
    improvements += results[t].improvements;
  }
  LkOutcome out = std::move(results[best]);
  out.kicks = kicks;
  out.improvements = improvements;
  return out;
}

}  // namespace hnav::tsp::detail
