// The anchors of instructions (ch. 2.3.1): which ways of saying where an instruction ends pick that decision
// point alone.

#include "directions/instruction_anchors.hpp"

#include <algorithm>
#include <cmath>

namespace hnav::directions {

// The intersection (≥ 3 streets) of the whole map nearest to landmark l.
int AnchorFinder::nearestIntersection(int l) {
  auto it = nearest_.find(l);
  if (it != nearest_.end()) return it->second;
  const Eigen::Vector2d& p = map_.landmarks()[l].position;
  int best = -1;
  for (int u = 0; u < static_cast<int>(map_.nodes().size()); ++u) {
    if (map_.degree(u) >= 3 && (best < 0 || (map_.nodes()[u] - p).norm() < (map_.nodes()[best] - p).norm())) best = u;
  }
  nearest_[l] = best;
  return best;
}

// The nearest decision point in (i, j] to a position is j, by a margin.
bool AnchorFinder::nearestIsEnd(int i, int j, const Eigen::Vector2d& p) const {
  const double dj = (route_.points[j].position - p).norm();
  for (int k = i + 1; k < j; ++k) {
    if ((route_.points[k].position - p).norm() < dj + 10.0) return false;
  }
  return true;
}

std::vector<AnchorChoice> AnchorFinder::find(int i, int j, bool chunk_ok, bool far_destinations) {
  std::vector<AnchorChoice> out;
  const Abstraction level = j == i + 1 ? Abstraction::kTurnByTurn : Abstraction::kChunked;
  if (chunk_ok) {
    positionAnchors(i, j, level, out);
    landmarkAnchors(i, j, level, out);
    metricAnchor(i, j, level, out);
    if (!isGoal(j)) crossStreetAnchors(i, j, level, out);
    // A destination is walked to along the current street: in sight, or where that street ends.
    const bool in_sight = route_.points[j].along_m - route_.points[i].along_m <= options_.recipient.visible_target_m;
    if (in_sight || (!isGoal(j) && analysis_.points[j].street_ends)) destinationAnchors(i, j, far_destinations, out);
  }
  timesAnchor(i, j, out);
  return out;
}

// The goal, "the next intersection", "the k-th intersection", "the k-th street on the left/right": counting only
// the junctions (and side streets) a stranger perceives, up to the recipient's max_count, and a count of two or
// more only over at most max_count_m.
void AnchorFinder::positionAnchors(int i, int j, Abstraction level, std::vector<AnchorChoice>& out) const {
  const PointAnalysis& end = analysis_.points[j];
  const int max_count = std::min(options_.max_counter, options_.recipient.max_count);
  if (isGoal(j)) out.push_back({Anchor::kGoal, level});
  if (isGoal(j) || !end.perceived) return;
  int junctions = 1;
  for (int k = i + 1; k < j; ++k) junctions += analysis_.points[k].perceived ? 1 : 0;
  const RecipientOptions& r = options_.recipient;
  // A count of two or more only over a stretch short enough not to lose count.
  const bool countable = route_.points[j].along_m - route_.points[i].along_m <= r.max_count_m;
  if (junctions == 1) out.push_back({Anchor::kNext, level});
  if (junctions >= 2 && junctions <= max_count && countable) out.push_back({Anchor::kCounter, level, junctions});
  const bool route_noticed = !r.ignore_minor_branches || !isMinorCategory(route_.points[j].category_out) ||
                             isMinorCategory(route_.points[j].category_in);
  if (end.route_alone_on_side && !end.continues && route_noticed) {
    const bool left = isLeft(end.turn);
    int count = 1;
    for (int k = i + 1; k < j; ++k) count += left ? analysis_.points[k].left_branches : analysis_.points[k].right_branches;
    if (count <= max_count && (count == 1 || countable)) out.push_back({Anchor::kSideCounter, level, count});
  }
}

// "At <landmark>": landmarks that cue j (near it, on or before it) and no decision point before it.
void AnchorFinder::landmarkAnchors(int i, int j, Abstraction level, std::vector<AnchorChoice>& out) const {
  const PointAnalysis& end = analysis_.points[j];
  const auto& pts = route_.points;
  const RecipientOptions& r = options_.recipient;
  int used = 0;
  for (const int l : end.visible_landmarks) {
    if (used >= options_.max_anchor_landmarks) break;
    const Eigen::Vector2d& lp = map_.landmarks()[l].position;
    if (!landmarkCues(pts[j], lp, r) || !nearestIsEnd(i, j, lp)) continue;
    bool early = false;
    for (int k = i + 1; k < j && !early; ++k) early = landmarkCues(pts[k], lp, r);
    if (early) continue;
    // Someone going straight on would find it near the next intersection too: not the place to turn.
    if (!isGoal(j) && end.has_next_straight && (end.next_straight - lp).norm() <= r.landmark_cue_m) continue;
    AnchorChoice c{Anchor::kLandmark, level};
    c.landmark = l;
    out.push_back(c);
    ++used;
  }
}

// "After <distance>": the rounded distance, when it is closer to j than to its neighbours.
void AnchorFinder::metricAnchor(int i, int j, Abstraction level, std::vector<AnchorChoice>& out) const {
  const PointAnalysis& end = analysis_.points[j];
  const auto& pts = route_.points;
  const double dist = pts[j].along_m - pts[i].along_m;
  const double said = roundedDistance(dist);
  double gap = j > i + 1 ? pts[j].along_m - pts[j - 1].along_m : dist;
  if (!isGoal(j) && end.has_next_straight) gap = std::min(gap, end.next_straight_m);
  // A stranger judges distances roughly: the neighbouring junctions must be clearly nearer or farther.
  if (std::abs(said - dist) < 0.4 * gap && gap >= std::max(20.0, 0.25 * dist)) {
    AnchorChoice c{Anchor::kMetric, level};
    c.metric = said;
    out.push_back(c);
  }
}

// "At <cross street>" and "at the <category>": first met at j.
void AnchorFinder::crossStreetAnchors(int i, int j, Abstraction level, std::vector<AnchorChoice>& out) const {
  const PointAnalysis& end = analysis_.points[j];
  const auto& pts = route_.points;
  int streets = 0;
  for (const int s : end.cross_streets) {
    if (streets >= options_.max_cross_streets) break;
    bool seen = false;
    for (int k = i + 1; k < j && !seen; ++k) {
      const auto& cs = analysis_.points[k].cross_streets;
      seen = std::find(cs.begin(), cs.end(), s) != cs.end() || pts[k].street_in == s;
    }
    if (seen || s == pts[j].street_in) continue;
    AnchorChoice c{Anchor::kCrossStreet, level};
    c.street = s;
    out.push_back(c);
    ++streets;
  }
  if (end.cross_categories.empty()) return;
  const StreetCategory biggest = *std::max_element(end.cross_categories.begin(), end.cross_categories.end());
  bool seen = false;
  for (int k = i + 1; k < j && !seen; ++k) {
    const auto& cc = analysis_.points[k].cross_categories;
    seen = std::find(cc.begin(), cc.end(), biggest) != cc.end() || pts[k].category_out == biggest;
  }
  if (!seen) {
    AnchorChoice c{Anchor::kCrossCategory, level};
    c.category = biggest;
    out.push_back(c);
  }
}

// "Turn right twice": every decision point in (i, j] is a junction where the route turns the same unambiguous way
// (the same turn class: "turn left twice" does not cover a bear left).
void AnchorFinder::timesAnchor(int i, int j, std::vector<AnchorChoice>& out) const {
  const PointAnalysis& end = analysis_.points[j];
  if (isGoal(j) || j - i < 2 || j - i > options_.max_times) return;
  // The turn told at k: its class where that picks the route's branch, else "keep left / right" at a fork.
  auto told = [](const PointAnalysis& p) { return p.egocentric_ok ? p.turn : p.fork_turn; };
  bool same = true;
  for (int k = i + 1; k <= j && same; ++k) {
    const PointAnalysis& p = analysis_.points[k];
    same = told(p) != TurnDirection::kStraight && p.perceived && told(p) == told(end);
  }
  if (same) out.push_back({Anchor::kTimes, Abstraction::kChunked, j - i});
}

// "Walk to <salient landmark>" and "walk to <street>": destinations that mark j whatever the way there.
void AnchorFinder::destinationAnchors(int i, int j, bool far_destinations, std::vector<AnchorChoice>& out) {
  const PointAnalysis& end = analysis_.points[j];
  const auto& pts = route_.points;
  // Any way there, the landmark marks j.
  if (j - i >= 2 && (far_destinations || pts[j].along_m - pts[i].along_m <= options_.destination_max_m)) {
    for (const int l : end.visible_landmarks) {
      const Landmark& lm = map_.landmarks()[l];
      if (lm.saliency < options_.destination_min_saliency) continue;
      if ((lm.position - pts[j].position).norm() > options_.destination_radius_m) continue;
      const double cue = isGoal(j) ? options_.recipient.goal_landmark_m : options_.recipient.landmark_cue_m;
      if ((lm.position - pts[j].position).norm() > cue || (!isGoal(j) && !landmarkCues(pts[j], lm.position, options_.recipient))) continue;
      if (!nearestIsEnd(i, j, lm.position)) continue;
      if (!isGoal(j) && nearestIntersection(l) != pts[j].node) continue;  // found by other means: must be here
      AnchorChoice c{Anchor::kDestination, Abstraction::kDestination};
      c.landmark = l;
      out.push_back(c);
      break;
    }
  }
  // A named street the route first reaches at j, where its nearest point to i lies.
  const int street = pts[j].street_out;
  const double walked = pts[j].along_m - pts[i].along_m;
  if (!isGoal(j) && j - i >= 2 && street >= 0 && walked <= options_.street_destination_max_m) {
    bool seen = pts[i].street_out == street || pts[j].street_in == street;
    for (int k = i + 1; k < j && !seen; ++k) seen = pts[k].street_in == street || pts[k].street_out == street;
    const double sidewalk_m = options_.recipient.sidewalk_offset_m;
    if (!seen && nearestStreetNode(map_, street, pts[i].position, 10.0, sidewalk_m) == pts[j].node) {
      AnchorChoice c{Anchor::kDestination, Abstraction::kDestination};
      c.street = street;
      out.push_back(c);
    }
  }
}

}  // namespace hnav::directions
