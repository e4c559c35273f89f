// Enumerating every valid, unambiguous instruction of a route with all its slot combinations (ch. 2.3.1), and
// its features (Table 2.1) and contexts (Table 2.2).

#include "hnav/directions/instruction_mdp.hpp"

#include <algorithm>
#include <cmath>

#include "directions/instruction_anchors.hpp"
#include "directions/route_analysis.hpp"
#include "hnav/core/error.hpp"
#include "hnav/core/progress.hpp"

namespace hnav::directions {

bool InstructionMdpOptions::isValid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why != nullptr) *why = m;
    return false;
  };
  if (max_anchor_landmarks < 0 || max_passing_landmarks < 0 || max_heading_landmarks < 0 || max_cross_streets < 0) {
    return fail("landmark and street limits must be >= 0");
  }
  if (max_counter < 1 || max_times < 2) return fail("max_counter must be >= 1 and max_times >= 2");
  if (max_anchor_landmarks > 1000 || max_passing_landmarks > 1000 || max_heading_landmarks > 1000 ||
      max_cross_streets > 1000 || max_counter > 1000 || max_times > 1000) {
    return fail("landmark, street and counter limits must be at most 1000");
  }
  if (!(head_towards_cone_deg > 0.0) || !(head_towards_max_m > 0.0) || !(destination_radius_m > 0.0) ||
      !(destination_max_m > 0.0) || !(street_destination_max_m >= 0.0)) {
    return fail("angles and distances must be positive");
  }
  for (const double x : {head_towards_cone_deg, head_towards_max_m, destination_radius_m, destination_max_m,
                         street_destination_max_m}) {
    if (!std::isfinite(x)) return fail("angles and distances must be finite");
  }
  return recipient.isValid(why);
}

nlohmann::json InstructionMdpSummary::toJson() const {
  return {{"states", states}, {"actions", actions}, {"fallback_actions", fallback_actions}, {"seconds", seconds}};
}

std::span<const std::pair<std::uint16_t, float>> InstructionMdp::baseFeatures(int a) const {
  return {features_.data() + feature_begin_[a], features_.data() + feature_begin_[a + 1]};
}

std::vector<double> InstructionMdp::denseBaseFeatures(int a) const {
  std::vector<double> f(feature::kCount, 0.0);
  for (const auto& [k, v] : baseFeatures(a)) f[k] += v;
  return f;
}

/// Fills an InstructionMdp (friend of it).
class MdpBuilder {
 public:
  MdpBuilder(const WalkingMap& map, const Route& route, const InstructionMdpOptions& options, InstructionMdp& mdp)
      : map_(map), route_(route), options_(options), mdp_(mdp), analysis_(analyseRoute(map, route, options)),
        anchors_(map, route, options, analysis_), lateral_m_(map.landmarks().size(), 0.0) {
    for (const RouteLandmark& r : analysis_.along) lateral_m_[r.landmark] = r.lateral_m;
  }

  void run() {
    const int n = static_cast<int>(route_.points.size());
    mdp_.state_begin_.push_back(0);
    mdp_.feature_begin_.push_back(0);
    for (int i = 0; i + 1 < n; ++i) {
      for (int j = i + 1; j < n; ++j) addPair(i, j);
      for (int j = i + 1; j + 2 < n; ++j) addDoubleTurns(i, j);
      // Nothing else leaves here: a far salient landmark as intermediate goal before an ambiguous fallback.
      if (static_cast<int>(mdp_.actions_.size()) == mdp_.state_begin_.back()) {
        far_destinations_ = true;
        for (int j = i + 1; j < n; ++j) addPair(i, j);
        far_destinations_ = false;
      }
      if (static_cast<int>(mdp_.actions_.size()) == mdp_.state_begin_.back()) addFallback(i);
      mdp_.state_begin_.push_back(static_cast<int>(mdp_.actions_.size()));
    }
    mdp_.state_begin_.push_back(static_cast<int>(mdp_.actions_.size()));
  }

 private:
  bool isGoal(int j) const { return j + 1 == static_cast<int>(route_.points.size()); }

  void addPair(int i, int j) {
    bool chunk_ok = true;
    for (int k = i + 1; k < j && chunk_ok; ++k) chunk_ok = analysis_.points[k].continues;
    for (const AnchorChoice& a : anchors_.find(i, j, chunk_ok, far_destinations_)) addVariants(i, j, a);
    if (chunk_ok || !followsPath(i, j)) return;
    // "Follow the path": the anchors of a chunk, but not those that read the way on at the junctions passed
    // ("turn right twice" has none between, side streets are counted against the straight default) and no "at
    // the footpath" while on one.
    follow_path_ = true;
    for (const AnchorChoice& a : anchors_.find(i, j, true, far_destinations_)) {
      if (a.anchor == Anchor::kTimes || a.anchor == Anchor::kSideCounter) continue;
      // A distance is judged against the next junction on the way one would take: past j that is the path's.
      if (a.anchor == Anchor::kMetric && analysis_.points[j].path_only) continue;
      if (a.anchor == Anchor::kCrossCategory && a.category == StreetCategory::kFootway) continue;
      addVariants(i, j, a);
    }
    follow_path_ = false;
  }

  // Whether "follow the path" takes the route from i to j: footways all the way, and at every decision point
  // between them the path leads on along the route (RouteAnalysis path_continues).
  bool followsPath(int i, int j) const {
    if (!options_.recipient.follow_path || j < i + 2 || route_.points[i].category_out != StreetCategory::kFootway) {
      return false;
    }
    for (int k = i + 1; k < j; ++k) {
      if (!analysis_.points[k].path_continues || route_.points[k].category_out != StreetCategory::kFootway) return false;
    }
    return true;
  }

  // Whether the route turns at j and then again at j + 1, the very next junction a stranger notices, close enough
  // to tell both turns in one sentence; the first turn picked by its direction alone, the second by its direction
  // or, where that is not enough, by its direction and the name of the street it turns into.
  bool jogAt(int j) const {
    const double max_m = options_.recipient.double_turn_max_m;
    const PointAnalysis& first = analysis_.points[j];
    const PointAnalysis& second = analysis_.points[j + 1];
    return max_m > 0.0 && route_.points[j + 1].along_m - route_.points[j].along_m <= max_m && first.egocentric_ok &&
           (second.egocentric_ok || second.egocentric_with_name) && second.perceived &&
           first.turn != TurnDirection::kStraight && second.turn != TurnDirection::kStraight;
  }

  // "Turn right and then immediately left" from i: an instruction to j + 1 whose anchor finds j (the anchors of
  // a plain instruction to j that end in a turn phrase), the street named, if at all, the one at j + 1.
  void addDoubleTurns(int i, int j) {
    if (!jogAt(j)) return;
    bool chunk_ok = true;
    for (int k = i + 1; k < j && chunk_ok; ++k) chunk_ok = analysis_.points[k].continues;
    const DecisionPoint& second = route_.points[j + 1];
    for (const AnchorChoice& a : anchors_.find(i, j, chunk_ok, false)) {
      if (a.anchor == Anchor::kSideCounter || a.anchor == Anchor::kTimes || a.anchor == Anchor::kDestination ||
          a.anchor == Anchor::kGoal) {
        continue;
      }
      const Frame frame{TurnFrame::kEgocentric, -1, false, false};
      for (const Start& s : startFrames(i, a)) {
        // A second turn its direction alone does not pick is told with the street's name ("… right into X").
        const int first_name = analysis_.points[j + 1].egocentric_ok ? 0 : 1;
        for (int name = first_name; name <= (second.street_out >= 0 ? 1 : 0); ++name) {
          Instruction in = variant(i, j, a, frame, false, false, Extra{}, s, false);
          in.to = j + 1;
          in.then_turn = analysis_.points[j + 1].turn;
          in.name_out = name == 1;
          in.out_street = second.street_out;
          in.out_category = second.category_out;
          emit(in);
        }
      }
    }
  }

  // One way of giving the turn at j.
  struct Frame {
    TurnFrame frame;
    int cardinal;
    bool needs_name, needs_category;  // the direction picks the route's street only with its name / category
    TurnDirection fork = TurnDirection::kStraight;  // "keep left / right" at a fork instead of the turn class
    int side_pick = 0;  // "the sharpest / gentlest turning to the <side>"
    int ordinal = 0;    // "the k-th way from the left (+k) / right (−k)"
  };
  // A landmark on the way: passed (with its side) or headed towards.
  struct Extra {
    int passing = -1, side = 0, heading = -1;
  };
  // One way of starting the first instruction.
  struct Start {
    StartFrame frame;
    int landmark, street;
  };

  // The ways of giving the turn at j for an instruction from i: a cardinal direction only in the first one (later
  // a stranger turns by the anchor, not by a compass), a way count never beside a count of junctions or turns
  // (one count per sentence).
  std::vector<Frame> turnFrames(int i, int j, const AnchorChoice& a) const {
    const PointAnalysis& end = analysis_.points[j];
    const bool counted = a.anchor == Anchor::kCounter || a.anchor == Anchor::kSideCounter || a.anchor == Anchor::kTimes;
    std::vector<Frame> frames;
    if (isGoal(j)) {
      frames.push_back({TurnFrame::kNone, -1, false, false});
    } else if (a.anchor == Anchor::kSideCounter) {
      frames.push_back({TurnFrame::kCounter, -1, false, false});
    } else {
      if (end.egocentric_ok) {
        frames.push_back({TurnFrame::kEgocentric, -1, false, false});
      } else {
        if (end.egocentric_with_name) frames.push_back({TurnFrame::kEgocentric, -1, true, false});
        if (end.egocentric_with_category) frames.push_back({TurnFrame::kEgocentric, -1, false, true});
        if (end.fork_turn != TurnDirection::kStraight) {
          frames.push_back({TurnFrame::kEgocentric, -1, false, false, end.fork_turn});
        }
        if (end.side_pick != 0) {
          frames.push_back({TurnFrame::kEgocentric, -1, false, false, TurnDirection::kStraight, end.side_pick});
        }
        if (end.ordinal != 0 && !counted) {
          frames.push_back({TurnFrame::kEgocentric, -1, false, false, TurnDirection::kStraight, 0, end.ordinal});
        }
      }
      if (end.cardinal >= 0 && a.anchor != Anchor::kTimes && i == 0) {
        frames.push_back({TurnFrame::kCardinal, end.cardinal, false, false});
      }
    }
    return frames;
  }

  // Street naming at the end: none, the name, the category ("Walk to <street>" has named it already).
  std::vector<std::pair<bool, bool>> streetNamings(int j, const AnchorChoice& a) const {
    const PointAnalysis& end = analysis_.points[j];
    const DecisionPoint& pj = route_.points[j];
    std::vector<std::pair<bool, bool>> naming = {{false, false}};
    // "Turn right twice onto …" would name the street at every turn: the times chunk names none.
    if (!isGoal(j) && !(a.anchor == Anchor::kDestination && a.street >= 0) && a.anchor != Anchor::kTimes) {
      // Naming the street only when it changes or the route turns ("onto Main Street" while on it says nothing).
      const bool news = pj.street_out != pj.street_in || end.turn != TurnDirection::kStraight;
      if (pj.street_out >= 0 && news) naming.push_back({true, false});
      if (pj.category_out != pj.category_in || end.turn != TurnDirection::kStraight) naming.push_back({false, true});
    }
    return naming;
  }

  // Landmarks on the way: none, passed ones, or one to head towards (after the start).
  std::vector<Extra> wayLandmarks(int i, int j, const AnchorChoice& a) const {
    std::vector<Extra> extras = {Extra{}};
    if (a.abstraction == Abstraction::kDestination) return extras;
    int passing = 0;
    const double lo = route_.points[i].along_m + 15.0, hi = route_.points[j].along_m - 15.0;
    for (const RouteLandmark& r : analysis_.along) {
      if (passing >= options_.max_passing_landmarks) break;
      if (r.along_m <= lo || r.along_m >= hi || r.landmark == a.landmark) continue;
      extras.push_back({r.landmark, r.side, -1});
      ++passing;
    }
    if (i > 0) {
      for (const int l : analysis_.points[i].heading_landmarks) {
        if (l != a.landmark) extras.push_back({-1, 0, l});
      }
    }
    return extras;
  }

  // Start frames; empty when the first instruction has no way to give the start direction.
  std::vector<Start> startFrames(int i, const AnchorChoice& a) const {
    std::vector<Start> starts;
    if (i != 0) {
      starts.push_back({StartFrame::kNone, -1, -1});
      return starts;
    }
    // By a landmark in sight or the street; a cardinal direction only where no landmark is in sight.
    const PointAnalysis& s = analysis_.points[0];
    for (const int l : s.heading_landmarks) starts.push_back({StartFrame::kLandmark, l, -1});
    if (s.cardinal >= 0 && s.heading_landmarks.empty()) starts.push_back({StartFrame::kCardinal, -1, -1});
    // The street alone gives no direction: only with the landmark walked to in sight, ahead along it.
    bool directed = a.landmark >= 0 && (a.anchor == Anchor::kLandmark || a.anchor == Anchor::kDestination);
    if (directed) {
      const Eigen::Vector2d v = map_.landmarks()[a.landmark].position - route_.start;
      const double h = route_.points[0].heading_out;
      directed = v.norm() <= options_.recipient.visible_target_m &&
                 v.dot(Eigen::Vector2d(std::cos(h), std::sin(h))) >= 0.7 * v.norm();
    }
    if (route_.points[0].street_out >= 0 && directed) {
      starts.push_back({StartFrame::kStreet, -1, route_.points[0].street_out});
    }
    return starts;
  }

  // The instruction from i to j with the given slots.
  Instruction variant(int i, int j, const AnchorChoice& a, const Frame& f, bool name, bool category, const Extra& e,
                      const Start& s, bool along) const {
    const DecisionPoint& pj = route_.points[j];
    Instruction in;
    in.from = i, in.to = j;
    in.abstraction = a.abstraction;
    in.anchor = a.anchor;
    in.counter = a.counter;
    in.metric_m = a.metric;
    in.anchor_landmark = a.landmark;
    in.anchor_street = a.street;
    in.anchor_category = a.category;
    in.turn_frame = f.frame;
    in.turn = isGoal(j) ? TurnDirection::kStraight
              : f.fork != TurnDirection::kStraight ? f.fork
                                                    : analysis_.points[j].turn;
    in.cardinal = f.frame == TurnFrame::kCardinal ? f.cardinal : -1;
    in.start_frame = s.frame;
    in.start_landmark = s.landmark;
    in.start_street = s.street;
    if (s.frame == StartFrame::kCardinal) in.start_cardinal = analysis_.points[0].cardinal;
    in.side_pick = f.side_pick;
    in.ordinal = f.ordinal;
    in.name_out = name;
    in.category_out = category;
    in.name_along = along;
    in.follow_path = follow_path_;
    in.out_street = isGoal(j) ? -1 : pj.street_out;
    in.out_category = pj.category_out;
    in.along_street = route_.points[i].street_out;
    in.passing_landmark = e.passing;
    in.passing_side = e.side;
    in.heading_landmark = e.heading;
    return in;
  }

  // Every combination of turn frame, street naming, landmarks and start frame for one anchor.
  void addVariants(int i, int j, const AnchorChoice& a) {
    const std::vector<Frame> frames = turnFrames(i, j, a);
    const std::vector<std::pair<bool, bool>> naming = streetNamings(j, a);
    const std::vector<Extra> extras = wayLandmarks(i, j, a);
    const std::vector<Start> starts = startFrames(i, a);
    if (starts.empty()) return;
    // "Follow <street>"; not beside "follow the path".
    const bool can_follow = i > 0 && route_.points[i].street_out >= 0 && a.abstraction != Abstraction::kDestination &&
                            !follow_path_;
    for (const Frame& f : frames) {
      for (const auto& [name, category] : naming) {
        if ((f.needs_name && !name) || (f.needs_category && !category)) continue;
        // "At the footpath, keep right onto the footpath." says the category twice: not one of the ways to say it.
        if (category && a.anchor == Anchor::kCrossCategory && a.category == route_.points[j].category_out) continue;
        // Nor "follow the path … onto the footpath".
        if (category && follow_path_ && route_.points[j].category_out == StreetCategory::kFootway) continue;
        for (const Extra& e : extras) {
          for (const Start& s : starts) {
            // One landmark is named once per instruction ("Head towards X. … at X." says it twice).
            if (s.landmark >= 0 && (s.landmark == e.passing || s.landmark == a.landmark)) continue;
            for (int along = 0; along <= (can_follow ? 1 : 0); ++along) {
              emit(variant(i, j, a, f, name, category, e, s, along == 1));
            }
          }
        }
      }
    }
  }

  // Keeps the goal reachable where every instruction would be ambiguous: "take the second of the ways side by side
  // from the left" where the ways keep one order, else "turn <direction> onto <street>".
  void addFallback(int i) {
    Instruction in;
    in.from = i;
    in.to = i + 1;
    const bool goal = isGoal(i + 1);
    in.anchor = goal ? Anchor::kGoal : Anchor::kNext;
    in.turn_frame = goal ? TurnFrame::kNone : TurnFrame::kEgocentric;
    in.turn = goal ? TurnDirection::kStraight : analysis_.points[i + 1].turn;
    in.name_out = !goal && route_.points[i + 1].street_out >= 0;
    if (!goal && analysis_.points[i + 1].ordinal_close != 0) {
      // Ways side by side, still in one order: count them, saying they are side by side.
      in.ordinal = analysis_.points[i + 1].ordinal_close;
      in.ways_side_by_side = true;
      in.name_out = false;
    }
    in.out_street = goal ? -1 : route_.points[i + 1].street_out;
    in.out_category = route_.points[i + 1].category_out;
    if (i == 0) {
      in.start_frame = StartFrame::kCardinal;
      in.start_cardinal = static_cast<int>(std::lround(compassBearing(route_.points[0].heading_out) / 45.0)) % 8;
    }
    emit(in);
    ++mdp_.summary_.fallback_actions;
  }

  static int bucket(double saliency) { return saliency < 0.35 ? 0 : saliency < 0.6 ? 1 : 2; }

  void emit(const Instruction& in) {
    using namespace feature;
    const auto& pts = route_.points;
    const DecisionPoint& pi = pts[in.from];
    const DecisionPoint& pj = pts[in.to];
    const DecisionPoint& pa = pts[in.anchorPoint()];
    const auto& lms = map_.landmarks();
    auto& f = mdp_.features_;
    auto put = [&](int k, double v) {
      if (v != 0.0) f.emplace_back(static_cast<std::uint16_t>(k), static_cast<float>(v));
    };
    const std::size_t begin = f.size();
    put(kInstructions, 1.0);
    put(std::min(kSlots1 + in.slots() - 1, static_cast<int>(kSlots5Plus)), 1.0);
    put(kTurnByTurn + static_cast<int>(in.abstraction), 1.0);
    put(kSegmentLengthKm, (pj.along_m - pi.along_m) / 1000.0);
    put(kIntersections, in.to - in.from);
    double name_refs = 0, name_sal = 0;
    auto street = [&](int s) {
      name_refs += 1;
      name_sal += map_.streets()[s].saliency;
    };
    if (in.name_out) street(in.out_street);
    if (in.name_along) street(in.along_street);
    if (in.start_frame == StartFrame::kStreet) street(in.start_street);
    if (in.anchor == Anchor::kDestination && in.anchor_street >= 0) street(in.anchor_street);
    put(kStreetNameRefs, name_refs);
    put(kStreetNameSaliency, name_sal);
    if (in.anchor == Anchor::kCrossStreet) {
      put(kCrossStreetRefs, 1.0);
      put(kCrossStreetSaliency, map_.streets()[in.anchor_street].saliency);
    }
    // "Follow the path" refers to the way by its category, as "onto the footpath" does.
    put(kStreetCategoryRefs, (in.category_out ? 1.0 : 0.0) + (in.follow_path ? 1.0 : 0.0));
    put(kCrossCategoryRefs, in.anchor == Anchor::kCrossCategory ? 1.0 : 0.0);
    const int towards = in.start_landmark >= 0 ? in.start_landmark : in.heading_landmark;
    if (towards >= 0) {
      put(kHeadTowardsRefs, 1.0);
      put(kHeadTowardsSaliency, lms[towards].saliency);
      put(kHeadTowardsDistance, (lms[towards].position - pi.position).norm() / 1000.0);
    }
    double lm_refs = 0, lm_dist = 0, lm_sal = 0;
    if (in.anchor_landmark >= 0) {
      const Landmark& l = lms[in.anchor_landmark];
      lm_refs += 1, lm_sal += l.saliency, lm_dist += (l.position - pa.position).norm() / 100.0;
      put(kLandmarkAhead + landmarkDirection(pa.position, pa.heading_in, l.position), 1.0);
    }
    if (in.passing_landmark >= 0) {
      const Landmark& l = lms[in.passing_landmark];
      lm_refs += 1, lm_sal += l.saliency, lm_dist += lateral_m_[in.passing_landmark] / 100.0;
      put(kLandmarkSide, 1.0);
    }
    put(kLandmarkRefs, lm_refs);
    put(kLandmarkDistance, lm_dist);
    put(kLandmarkSaliency, lm_sal);
    put(kAnchorNext + static_cast<int>(in.anchor), 1.0);
    if (in.anchor == Anchor::kMetric) put(in.metric_m < 100 ? kMetricShort : in.metric_m <= 300 ? kMetricMedium : kMetricLong, 1.0);
    if (in.anchor == Anchor::kCounter || in.anchor == Anchor::kSideCounter) put(kCounter1 + std::min(in.counter, 4) - 1, 1.0);
    if (in.turn_frame != TurnFrame::kNone) put(kTurnEgocentric + static_cast<int>(in.turn_frame) - 1, 1.0);
    if (in.start_frame != StartFrame::kNone) put(kStartCardinal + static_cast<int>(in.start_frame) - 1, 1.0);
    if (in.anchor == Anchor::kTimes) put(kTimesChunking, in.counter);
    mdp_.feature_begin_.push_back(static_cast<int>(f.size()));
    (void)begin;

    MdpAction action;
    action.instruction = in;
    const bool goal = isGoal(in.to);
    const PointAnalysis& end = analysis_.points[in.to];
    auto& c = action.context;
    c[static_cast<int>(Context::kIsAtStart)] = in.from == 0;
    c[static_cast<int>(Context::kIsAtGoal)] = goal;
    c[static_cast<int>(Context::kIsDeadEnd)] = in.from == 0 && analysis_.start_dead_end;
    c[static_cast<int>(Context::kIsTurn)] = !goal && end.turn != TurnDirection::kStraight;
    const int turn = static_cast<int>(end.turn);
    const int angle_class = turn == 0 ? 0 : (turn == 1 || turn == 4) ? 1 : (turn == 2 || turn == 5) ? 2 : 3;
    c[static_cast<int>(Context::kTurnAngle)] = static_cast<std::uint8_t>(goal ? 0 : angle_class);
    c[static_cast<int>(Context::kNavigationComplexity)] = static_cast<std::uint8_t>(goal ? 0 : end.complexity - 1);
    c[static_cast<int>(Context::kLandmarkPresent)] = !end.visible_landmarks.empty();
    c[static_cast<int>(Context::kBestLandmarkSaliency)] = static_cast<std::uint8_t>(bucket(end.best_saliency));
    c[static_cast<int>(Context::kStreetNameSaliency)] =
        static_cast<std::uint8_t>(pj.street_out >= 0 ? bucket(map_.streets()[pj.street_out].saliency) : 0);
    c[static_cast<int>(Context::kStreetCategory)] = static_cast<std::uint8_t>(pj.category_out);
    const int diff = std::clamp(static_cast<int>(pj.category_out) - static_cast<int>(pj.category_in), -2, 2);
    c[static_cast<int>(Context::kStreetCategoryDifference)] = static_cast<std::uint8_t>(diff + 2);
    mdp_.actions_.push_back(action);
  }

  const WalkingMap& map_;
  const Route& route_;
  const InstructionMdpOptions& options_;
  InstructionMdp& mdp_;
  RouteAnalysis analysis_;
  AnchorFinder anchors_;
  std::vector<double> lateral_m_;  // per landmark: how close the route passes (0 when it does not)
  bool far_destinations_ = false;  // destinations beyond destination_max_m (only where nothing else is valid)
  bool follow_path_ = false;       // the variants being added say "follow the path"
};

InstructionMdp InstructionMdp::build(const WalkingMap& map, const Route& route, const InstructionMdpOptions& options) {
  std::string why;
  if (!options.isValid(&why)) throw InputError("MDP options", why);
  if (route.points.size() < 2) throw InputError("route", "a route needs a start and a goal");
  Stopwatch watch;
  InstructionMdp mdp;
  mdp.route_ = route;
  mdp.options_ = options;
  MdpBuilder(map, mdp.route_, options, mdp).run();
  mdp.summary_.states = mdp.numStates();
  mdp.summary_.actions = mdp.numActions();
  mdp.summary_.seconds = watch.wallSeconds();
  return mdp;
}

}  // namespace hnav::directions
