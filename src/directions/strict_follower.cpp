// The strict follower (strict_follower.hpp): a stranger walking a description with the RecipientOptions rules,
// written on its own — it uses the map's geometry and nothing of the MDP's analysis.

#include "hnav/directions/strict_follower.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_set>

#include "directions/strict_follower_sight.hpp"
#include "hnav/core/error.hpp"

namespace hnav::directions {
namespace {

using namespace strict;

// Where the walker stands: at `node`, having arrived on `edge` (the start: node −1 on the start edge).
struct Stand {
  int node = -1;
  int edge = -1;
};

class Stranger : StrangerSight {
 public:
  Stranger(const WalkingMap& map, const Route& route, const RecipientOptions& o)
      : StrangerSight(map, o), route_(route), goal_edge_(route.points.back().edge_in),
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

  bool isJunction(int node, int arrival) const {
    if (o_.crossings_not_junctions && acrossStreet(arrival)) {
      const int on = natural(node, arrival);
      if (on >= 0 && acrossStreet(on)) return false;  // half-way across a street on a crossing
    }
    int seen = 0;
    for (const int b : branches(node, arrival)) seen += notices(arrival, b) ? 1 : 0;
    return seen >= 2;
  }
  // The branch taken without an instruction: same name, else straightest, else the straight one of the same kind;
  // −1 when none is clear.
  int natural(int node, int arrival) const {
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

  // Told "follow the path": the natural way on where there is one; else, on a footway, the noticed branch bending
  // least when it is a footway too, bends less than path_max_bend_deg and every other one path_margin_deg more.
  int onPath(int node, int arrival) const {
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
  bool startDirection(int& edge_end, double& first_m);
  bool atAnchor(int& side_seen, int& junctions, int& turns);
  int chooseTurn(const Instruction& in);
  int secondTurn(int first_edge);
  bool finishAtGoal();
  // Walking from `node`, arrived on `edge` with `walked` metres behind, on along the same street as far as a target
  // is in sight: whether a way named like `street` meets it.
  bool meetsStreetInSight(int node, int edge, double walked, int street) const {
    const int own = streetOf(edge);
    const std::string& want = map_.streets()[street].name;
    for (int guard = 0; guard < 64 && walked <= o_.visible_target_m; ++guard) {
      for (const int b : branches(node, edge)) {
        if (streetOf(b) >= 0 && map_.streets()[streetOf(b)].name == want) return true;
      }
      const int next = natural(node, edge);
      if (own < 0 || next < 0 || streetOf(next) < 0 || map_.streets()[streetOf(next)].name != map_.streets()[own].name) {
        return false;
      }
      const StreetEdge& ne = map_.edges()[next];
      node = ne.from == node ? ne.to : ne.from;
      edge = next;
      walked += ne.length_m;
    }
    return false;
  }
  bool targetInSight(const Eigen::Vector2d& from, int landmark) const {
    return (map_.landmarks()[landmark].position - from).norm() <= o_.visible_target_m + o_.line_of_sight_m;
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

// The first instruction's direction on the start edge: by a cardinal, a landmark in sight, or — starting "on"
// a street — the landmark the instruction walks to, if in sight.
bool Stranger::startDirection(int& edge_end, double& first_m) {
  const int e = route_.points[0].edge_out;
  const StreetEdge& se = map_.edges()[e];
  const EdgeSnap snap = snapOntoEdge(map_, e, route_.start);
  std::vector<Eigen::Vector2d> line = se.polyline;
  if (line.size() < 2) line = {map_.nodes()[se.from], map_.nodes()[se.to]};
  const double s = snap.edge == e ? snap.along_m : 0.0;
  const double towards_to = headingOf(pointAlong(line, s + 15.0) - pointAlong(line, s));
  double target = 0.0;
  const Instruction& in = *in_;
  if (in.start_frame == StartFrame::kCardinal) {
    target = (90.0 - 45.0 * in.start_cardinal) * kPerDegree;
  } else if (in.start_frame == StartFrame::kStreet && in.start_cue_street >= 0) {
    if (in.start_street >= 0 && streetOf(e) != in.start_street) return stop("the start is not on the street named");
    // "Along S towards X": the way along the street that meets X in sight, the other way not.
    const bool to_ahead = meetsStreetInSight(se.to, e, se.length_m - s, in.start_cue_street);
    const bool from_ahead = meetsStreetInSight(se.from, e, s, in.start_cue_street);
    if (to_ahead == from_ahead) return stop("the street the start heads for is in sight both ways or neither");
    target = towards_to + (to_ahead ? 0.0 : kHalfTurn);
  } else {
    int l = in.start_frame == StartFrame::kLandmark ? in.start_landmark : -1;
    if (in.start_frame == StartFrame::kStreet) {
      if (streetOf(e) != in.start_street) return stop("the start is not on the street named");
      l = in.anchor_landmark;
    }
    if (l < 0) return stop("the start gives no direction");
    if (!targetInSight(route_.start, l)) return stop("the start landmark is out of sight");
    target = headingOf(map_.landmarks()[l].position - route_.start);
    if (in.start_frame == StartFrame::kLandmark && in.start_side != StartSide::kAhead) {
      // Beside: close, the heading a quarter turn from it; behind: the heading away from it.
      if (in.start_side != StartSide::kBehind &&
          (map_.landmarks()[l].position - route_.start).norm() > o_.landmark_cue_m + 0.5) {
        return stop("the landmark said beside the start is not close by");
      }
      target += in.start_side == StartSide::kLeft ? -kHalfTurn / 2 : in.start_side == StartSide::kRight ? kHalfTurn / 2 : kHalfTurn;
    }
  }
  const bool to_end = std::abs(wrap(target - towards_to)) < std::abs(wrap(target - towards_to - kHalfTurn));
  if (std::abs(std::abs(wrap(target - towards_to)) - kHalfTurn / 2) < 10.0 * kPerDegree) {
    return stop("the start direction is across the street");
  }
  edge_end = to_end ? se.from : se.to;  // advance() walks away from this end: towards the other one
  first_m = to_end ? se.length_m - s : s;
  if (e == goal_edge_) {
    const EdgeSnap g = snapOntoEdge(map_, e, route_.goal);
    goal_ahead_at_start_ = g.edge == e && (to_end ? g.along_m >= s : g.along_m <= s);
  }
  return true;
}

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
    if (!startDirection(from, first_m)) return false;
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
  return Stranger(map, route, options).run(description);
}

}  // namespace hnav::directions
