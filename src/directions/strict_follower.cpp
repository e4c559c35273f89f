// The strict follower (strict_follower.hpp): a stranger walking a description with the RecipientOptions rules,
// written on its own — it uses the map's geometry and nothing of the MDP's analysis.

#include "hnav/directions/strict_follower.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_set>

#include "directions/strict_follower_ways.hpp"
#include "hnav/core/error.hpp"

namespace hnav::directions::strict {
namespace {

// Where the walker stands: at `node`, having arrived on `edge` (the start: node −1 on the start edge).
struct Stand {
  int node = -1;
  int edge = -1;
};

class Stranger : StrangerWays {
 public:
  Stranger(const WalkingMap& map, const Route& route, const RecipientOptions& o)
      : StrangerWays(map, o), route_(route), goal_edge_(route.points.back().edge_in),
        route_edges_(route.edges.begin(), route.edges.end()) {
    const EdgeSnap g = snapOntoEdge(map, goal_edge_, route.goal);
    goal_along_ = g.edge == goal_edge_ ? g.along_m : 0.0;
  }

  StrictFollowResult run(std::span<const Instruction> description) {
    if (description.empty()) return fail(-1, "the description is empty");
    for (std::size_t k = 0; k < description.size(); ++k) {
      k_ = static_cast<int>(k);
      in_ = &description[k];
      last_ = k + 1 == description.size();
      if (!execute()) break;
      if (arrived_) break;
    }
    if (!result_.reason.empty()) return result_;
    if (!arrived_) return fail(static_cast<int>(description.size()) - 1, "the description ends before the goal");
    result_.reached = true;
    result_.stopped_at = route_.goal;
    return result_;
  }

 private:
  StrictFollowResult fail(int k, std::string why) {
    result_.reached = false;
    result_.failed_instruction = k;
    result_.reason = std::move(why);
    result_.stopped_at = here_.node >= 0 ? map_.nodes()[here_.node] : route_.start;
    return result_;
  }
  bool stop(std::string why) {
    fail(k_, std::move(why));
    return false;
  }

  // Walks from node along edge to the next node where the way forks or ends; false when it enters the goal edge.
  bool advance(int node, int edge, double first_m) {
    int v = node, e = edge;
    double metres = std::max(first_m, 0.0);
    for (std::size_t guard = 0; guard <= map_.edges().size(); ++guard) {
      if (!route_edges_.count(e) && result_.left_route_at < 0) result_.left_route_at = v;
      if (e == goal_edge_ && !(guard == 0 && first_m >= 0.0 && !goal_ahead_at_start_)) {
        // The rest of the way is the part of the goal edge up to the goal.
        const StreetEdge& ge = map_.edges()[e];
        const double into = ge.from == v ? goal_along_ : ge.length_m - goal_along_;
        walked_ += guard == 0 && first_m >= 0.0 ? metres - (ge.length_m - into) : metres + into;
        return false;
      }
      const StreetEdge& se = map_.edges()[e];
      const int w = se.from == v ? se.to : se.from;
      metres += guard == 0 && first_m >= 0.0 ? 0.0 : se.length_m;
      if (map_.degree(w) != 2) {
        here_ = {w, e};
        walked_ += metres;
        return true;
      }
      const auto& inc = map_.incident(w);
      e = inc[0] == e ? inc[1] : inc[0];
      v = w;
    }
    here_ = {v, e};
    return true;
  }

  bool execute();
  bool atAnchor(int& side_seen, int& junctions, int& turns);
  int chooseTurn(const Instruction& in);
  int secondTurn(int first_edge);
  bool finishAtGoal();
  bool targetInSight(const Eigen::Vector2d& from, int landmark) const {
    return StrangerStart(map_, route_, o_).targetInSight(from, landmark);
  }
  bool cues(int node, int arrival, int landmark) const {
    const Eigen::Vector2d d = map_.landmarks()[landmark].position - map_.nodes()[node];
    const double h = arriving(node, arrival);
    return d.norm() <= o_.landmark_cue_m && d.dot(Eigen::Vector2d(std::cos(h), std::sin(h))) <= o_.landmark_beyond_m;
  }

  const Route& route_;
  int goal_edge_;
  double goal_along_ = 0.0;  // where the goal lies on its edge, metres from the edge's `from` node
  std::unordered_set<int> route_edges_;
  StrictFollowResult result_;
  const Instruction* in_ = nullptr;
  int k_ = 0;
  bool last_ = false, arrived_ = false;
  bool goal_ahead_at_start_ = true;  // on a shared start/goal edge: the goal lies in the direction set off in
  Stand here_;
  int leave_edge_ = -1;  // the edge chosen at here_.node by the previous instruction
  double walked_ = 0.0;  // metres walked in the current instruction
  int fits_ = 0;         // branches that fitted the last turn told
};

// Decides whether the current stand ends the instruction; counts junctions and side streets on the way.
bool Stranger::atAnchor(int& side_seen, int& junctions, int& turns) {
  const Instruction& in = *in_;
  const int v = here_.node, a = here_.edge;
  const bool junction = isJunction(v, a);
  junctions += junction ? 1 : 0;
  switch (in.anchor) {
    case Anchor::kNext: return junction && junctions == 1;
    case Anchor::kCounter: return junction && junctions == in.counter;
    case Anchor::kTimes: return junction && ++turns >= 1;
    case Anchor::kSideCounter: {
      const int straight = natural(v, a);
      int here = 0;
      for (const int b : branches(v, a)) {
        const double t = bend(v, a, b);
        if (b != straight && notices(a, b) && std::abs(t) >= 25.0 * kPerDegree && (t > 0) == isLeft(in.turn)) ++here;
      }
      side_seen += here;
      return here == 1 && side_seen == in.counter;
    }
    case Anchor::kLandmark: return cues(v, a, in.anchor_landmark);
    case Anchor::kMetric: {
      // Is the next junction along the way it would take nearer to the distance told?
      const int straight = in.follow_path ? onPath(v, a) : natural(v, a);
      if (straight < 0) return true;
      const StreetWalk ahead = walkToIntersection(map_, v, straight);
      if (map_.degree(ahead.node) == 1) return true;  // the way on ends: this is the place
      return std::abs(walked_ - in.metric_m) <= std::abs(walked_ + ahead.length_m - in.metric_m);
    }
    case Anchor::kCrossStreet:
    case Anchor::kCrossCategory:
      for (const int b : branches(v, a)) {
        if (in.anchor == Anchor::kCrossStreet ? streetOf(b) == in.anchor_street : kindOf(b) == in.anchor_category) {
          return true;
        }
      }
      return false;
    case Anchor::kDestination:
      if (in.anchor_landmark >= 0) return cues(v, a, in.anchor_landmark);
      for (const int b : branches(v, a)) {
        if (streetOf(b) == in.anchor_street) return true;
      }
      return false;
    default: return false;
  }
}

// The branch the instruction's turn picks at the stand, −1 when none or several fit.
int Stranger::chooseTurn(const Instruction& in) {
  const int v = here_.node, a = here_.edge;
  const bool filtered = in.name_out || in.category_out;
  if (in.turn_frame == TurnFrame::kEgocentric && in.turn == TurnDirection::kStraight && !filtered && in.ordinal == 0) {
    const int n = natural(v, a);
    fits_ = n >= 0 ? 1 : 0;
    return n;
  }
  if (in.ordinal != 0 && in.turn_frame == TurnFrame::kEgocentric) {
    const int way = countedWay(v, a, in.ordinal, in.ways_side_by_side);
    const bool named_ok = way >= 0 && (!in.name_out || streetOf(way) == in.out_street) &&
                          (!in.category_out || kindOf(way) == in.out_category);
    fits_ = way < 0 ? 2 : named_ok ? 1 : 0;
    return named_ok ? way : -1;
  }
  if (in.side_pick != 0 && in.turn_frame == TurnFrame::kEgocentric) {
    const int pick = turningPicked(v, a, isLeft(in.turn), in.side_pick > 0);
    const bool named_ok = pick >= 0 && (!in.name_out || streetOf(pick) == in.out_street) &&
                          (!in.category_out || kindOf(pick) == in.out_category);
    fits_ = pick < 0 ? 2 : named_ok ? 1 : 0;
    return named_ok ? pick : -1;
  }
  // A branch fits the turn told when its angle is in that turn's class, or within kSlack of it: a stranger
  // cannot tell 24° from 26°. Where several fit loosely, the one that fits exactly is taken.
  constexpr double kSlack = 10.0;
  int chosen = -1, fits = 0, exact = -1, exact_fits = 0;
  for (const int b : branches(v, a)) {
    if (in.name_out && streetOf(b) != in.out_street) continue;
    if (in.category_out && kindOf(b) != in.out_category) continue;
    if (!filtered && !notices(a, b)) continue;
    const double t = bend(v, a, b), deg = std::abs(t) / kPerDegree;
    bool loose = false, tight = false;
    if (in.turn_frame == TurnFrame::kCardinal) {
      const double bearing = 90.0 - leaving(v, b) / kPerDegree;
      const double d = std::fmod(std::abs(bearing - 45.0 * in.cardinal), 360.0);
      tight = loose = std::min(d, 360.0 - d) < 22.5;
    } else if (in.turn_frame == TurnFrame::kCounter) {
      tight = loose = deg >= 25.0 && (t > 0) == isLeft(in.turn);
    } else {
      // The told class as an angle range on its side: straight [0, 25), slight [25, 60), turn [60, 135), sharp.
      const int told = static_cast<int>(in.turn);
      const int kind = told == 0 ? 0 : (told - 1) % 3 + 1;  // 0 straight, 1 slight, 2 turn, 3 sharp
      static constexpr double kLow[] = {0.0, 25.0, 60.0, 135.0}, kHigh[] = {25.0, 60.0, 135.0, 181.0};
      const bool side_ok = kind == 0 || (t > 0) == isLeft(in.turn);
      tight = side_ok && deg >= kLow[kind] && deg < kHigh[kind];
      loose = side_ok && deg >= kLow[kind] - kSlack && deg < kHigh[kind] + kSlack;
    }
    if (loose) ++fits, chosen = b;
    if (tight) ++exact_fits, exact = b;
  }
  if (fits > 1 && exact_fits == 1) fits = 1, chosen = exact;
  const bool keep = in.turn == TurnDirection::kSlightLeft || in.turn == TurnDirection::kSlightRight;
  if (fits != 1 && keep && in.turn_frame == TurnFrame::kEgocentric) {
    const int fork = forkBranch(v, a, isLeft(in.turn));
    const bool named_ok = fork >= 0 && (!in.name_out || streetOf(fork) == in.out_street) &&
                          (!in.category_out || kindOf(fork) == in.out_category);
    if (named_ok) fits = 1, chosen = fork;
  }
  fits_ = fits;
  return fits == 1 ? chosen : -1;
}

// A double turn, its first turn taken onto `first_edge`: walks on (along the natural way through junctions it does
// not notice) to the very next junction it notices and returns the branch the second turn picks there; −1 (after
// stop()) when that junction is more than double_turn_max_m on or the turn picks none.
int Stranger::secondTurn(int first_edge) {
  const double start_m = walked_;
  int from = here_.node, edge = first_edge;
  const char* why = nullptr;
  for (std::size_t guard = 0; guard <= map_.edges().size() && why == nullptr; ++guard) {
    if (!advance(from, edge, -1.0)) {
      why = "walked onto the goal's street before the second turn";
    } else if (walked_ - start_m > o_.double_turn_max_m + 0.5) {
      why = "no junction close after the first turn";
    } else if (map_.degree(here_.node) == 1) {
      why = "reached a dead end before the second turn";
    } else if (isJunction(here_.node, here_.edge)) {
      break;
    } else if ((edge = natural(here_.node, here_.edge)) < 0) {
      why = "no natural way on before the second turn";
    }
    from = here_.node;
  }
  if (why != nullptr) {
    stop(why);
    return -1;
  }
  Instruction second = *in_;
  second.turn = in_->then_turn;
  const int next = chooseTurn(second);
  if (next < 0) stop(fits_ == 0 ? "no street in the direction of the second turn" : "several streets for the second turn");
  return next;
}

// The last instruction: it must describe the goal the walker reached (a landmark near it, a distance close to it).
bool Stranger::finishAtGoal() {
  const Instruction& in = *in_;
  const int l = in.anchor_landmark;
  if ((in.anchor == Anchor::kLandmark || in.anchor == Anchor::kDestination) && l >= 0 &&
      (map_.landmarks()[l].position - route_.goal).norm() > o_.goal_landmark_m) {
    return stop("the landmark named is not at the goal");
  }
  if (in.anchor == Anchor::kMetric && std::abs(walked_ - in.metric_m) > 0.5 * in.metric_m + 25.0) {
    return stop("the distance to the goal is wrong");
  }
  arrived_ = true;
  return true;
}

bool Stranger::execute() {
  const Instruction& in = *in_;
  walked_ = 0.0;
  int from = -1, edge = -1;
  double first_m = -1.0;
  if (k_ == 0) {
    const StrangerStartWay way = StrangerStart(map_, route_, o_).direction(in);
    if (!way.failure.empty()) return stop(way.failure);
    from = way.edge_end, first_m = way.first_m, goal_ahead_at_start_ = way.goal_ahead;
    edge = route_.points[0].edge_out;
  } else {
    from = here_.node, edge = leave_edge_;
    if (in.heading_landmark >= 0 && !targetInSight(map_.nodes()[from], in.heading_landmark)) {
      return stop("the landmark to head towards is out of sight");
    }
  }
  if (in.name_along && in.along_street >= 0 && streetOf(edge) != in.along_street) {
    return stop("told to follow a street it is not on");
  }
  if (in.isDoubleTurn() && !(o_.double_turn_max_m > 0.0)) return stop("told a double turn, which it does not do");
  if (in.follow_path && (!o_.follow_path || kindOf(edge) != StreetCategory::kFootway)) {
    return stop(o_.follow_path ? "told to follow the path, not on one" : "told to follow the path, which it does not do");
  }
  const bool counted = in.anchor == Anchor::kCounter || in.anchor == Anchor::kSideCounter;
  if ((counted && in.counter > o_.max_count) || std::abs(in.ordinal) > o_.max_count) {
    return stop("counts further than a stranger keeps track of");
  }
  int side_seen = 0, junctions = 0, turns = 0;
  for (std::size_t guard = 0; guard < 4 * map_.edges().size() + 8; ++guard) {
    if (!advance(from, edge, first_m)) {
      if (last_) return finishAtGoal();
      return stop("walked past the goal without knowing it");
    }
    first_m = -1.0;
    if (map_.degree(here_.node) == 1) return stop("reached a dead end");
    const bool end = !last_ && atAnchor(side_seen, junctions, turns);
    if (end && counted && in.counter >= 2 && walked_ > o_.max_count_m + 0.5) {
      return stop("counts over a longer stretch than a stranger keeps count");
    }
    if (end && in.anchor == Anchor::kDestination && walked_ > o_.visible_target_m + o_.line_of_sight_m &&
        natural(here_.node, here_.edge) >= 0) {
      return stop("the destination was out of sight from where it was given");
    }
    int next = -1;
    if (end) {
      Instruction first = in;  // a double turn names the street at its second junction only
      first.name_out = first.category_out = false;
      next = chooseTurn(in.isDoubleTurn() ? first : in);
      if (next < 0) {
        return stop(fits_ == 0 ? "no street in the direction told" : "several streets in the direction told");
      }
      if (in.isDoubleTurn() && (next = secondTurn(next)) < 0) return false;
      if (in.name_out && in.out_street >= 0 && streetOf(here_.edge) == in.out_street) {
        ++result_.turn_onto_current;
      }
      if (in.anchor != Anchor::kTimes || turns >= in.counter) {
        leave_edge_ = next;
        return true;
      }
    } else {
      next = in.follow_path ? onPath(here_.node, here_.edge) : natural(here_.node, here_.edge);
      if (next < 0) {
        return stop(in.follow_path ? "the path does not lead on plainly at a junction"
                                   : "no natural way on at a junction and no instruction");
      }
    }
    from = here_.node, edge = next;
  }
  return stop("walked in circles");
}

}  // namespace
}  // namespace hnav::directions::strict

namespace hnav::directions {

nlohmann::json StrictFollowResult::toJson() const {
  return {{"reached", reached},
          {"failed_instruction", failed_instruction},
          {"reason", reason},
          {"left_route_at_node", left_route_at},
          {"stopped_at", {stopped_at.x(), stopped_at.y()}},
          {"turn_onto_current", turn_onto_current}};
}

StrictFollowResult followStrictly(const WalkingMap& map, const Route& route, std::span<const Instruction> description,
                                  const RecipientOptions& options) {
  options.requireValid("recipient options");
  if (route.points.size() < 2 || route.points.back().edge_in < 0 || route.points.front().edge_out < 0) {
    throw InputError("route", "a route needs a start and a goal on the map");
  }
  return strict::Stranger(map, route, options).run(description);
}

}  // namespace hnav::directions
