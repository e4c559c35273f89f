#pragma once
/// @file
/// One instruction of a route description (an action of the instruction MDP, ch. 2.3.1): it takes the recipient
/// from decision point `from` to decision point `to` and fills slots — how the end is recognised (anchor), how
/// the turn there is told (reference frame), street names and categories, landmarks in their roles, counters,
/// metric distance, "n times" chunking and, at the start, how the initial heading is negotiated.

#include <cstdint>
#include <string_view>

#include <nlohmann/json.hpp>

#include "hnav/directions/walking_map.hpp"

namespace hnav::directions {

/// Granularity of an instruction (Table 2.1, "abstraction level").
enum class Abstraction : std::uint8_t {
  kTurnByTurn,  ///< one decision point ("Turn left.")
  kChunked,     ///< several decision points ("Turn left at the third intersection.", "Turn right twice.")
  kDestination  ///< an intermediate goal without the way there ("Walk to the cathedral.")
};

/// How the recipient recognises where the instruction ends (Table 2.1, "turn anchor").
enum class Anchor : std::uint8_t {
  kNext,          ///< the next intersection
  kCounter,       ///< the n-th intersection
  kSideCounter,   ///< the n-th street on the turn side ("take the second street on the left")
  kLandmark,      ///< at a landmark
  kMetric,        ///< after a distance
  kCrossStreet,   ///< at a named crossing street
  kCrossCategory, ///< at a crossing street of a category ("at the main road")
  kGoal,          ///< when you reach the destination
  kTimes,         ///< after n turns in the same direction ("turn right twice")
  kDestination    ///< a salient landmark as intermediate goal (abstraction kDestination)
};
inline constexpr int kNumAnchors = 10;

/// Turn (or start heading) directions relative to the recipient.
enum class TurnDirection : std::uint8_t { kStraight, kSlightLeft, kLeft, kSharpLeft, kSlightRight, kRight, kSharpRight };

/// How the turn at the end is told (Table 2.1, "reference frame at turns").
enum class TurnFrame : std::uint8_t {
  kNone,        ///< no turn (the goal)
  kEgocentric,  ///< "turn left" (the thesis calls it allocentric)
  kCardinal,    ///< "turn north"
  kCounter      ///< by counting streets on that side (with Anchor::kSideCounter)
};

/// How the initial heading is negotiated (Table 2.1, "reference frame at start"); kNone after the start.
enum class StartFrame : std::uint8_t { kNone, kCardinal, kLandmark, kStreet };

/// Where the start landmark lies as the walk sets off (start frame kLandmark): "towards L", "with L on your left /
/// right", "away from L", "with L ahead on your left / right" (half-way between ahead and beside), "with L behind
/// you on your left / right" (half-way between beside and behind; giveStartByCue).
/// With start frame kStreet and a cue street, kBehind says "away from X" (the street seen behind), else kAhead.
enum class StartSide : std::uint8_t { kAhead, kLeft, kRight, kBehind, kAheadLeft, kAheadRight, kBehindLeft, kBehindRight };

/// Which start cue giveStartByCue put in place of a compass start (StartCueOptions, describe.hpp); kNone: the
/// start frame is the MDP action's own.
enum class StartCue : std::uint8_t {
  kNone,
  kStreetAhead,     ///< along the start street towards a named street in sight ahead
  kLandmarkAhead,   ///< towards a landmark ahead
  kLandmarkBeside,  ///< with a landmark on the left / right
  kLandmarkBehind,  ///< away from a landmark behind
  kTurnLandmark,    ///< towards a landmark at the first turn
  kStreetEnd,       ///< towards the street or square where the start street ends, seen along it
  kStreetFar,       ///< towards a named cross street further ahead, seen along a straight start street
  kStreetBehind,    ///< away from a named street in sight behind along the start way
  kLandmarkAheadSide,  ///< with a landmark ahead on the left / right
  kLandmarkBehindSide  ///< with a landmark behind on the left / right
};

/// The slots of one instruction. Indices refer to the route's decision points, the map's streets and landmarks.
struct Instruction {
  int from = 0, to = 0;
  Abstraction abstraction = Abstraction::kTurnByTurn;
  Anchor anchor = Anchor::kNext;
  int counter = 0;             ///< kCounter / kSideCounter / kTimes: n
  double metric_m = 0.0;       ///< kMetric: the rounded distance said
  int anchor_landmark = -1;    ///< kLandmark / kDestination
  int anchor_street = -1;      ///< kCrossStreet
  StreetCategory anchor_category = StreetCategory::kFootway;  ///< kCrossCategory
  TurnFrame turn_frame = TurnFrame::kNone;
  TurnDirection turn = TurnDirection::kStraight;  ///< at `to` (egocentric class)
  int cardinal = -1;           ///< 0 … 7 = N, NE, E, … NW with turn frame kCardinal
  int start_cardinal = -1;     ///< 0 … 7 with start frame kCardinal
  StartFrame start_frame = StartFrame::kNone;
  int start_landmark = -1;     ///< start frame kLandmark: "head towards"
  int start_street = -1;       ///< start frame kStreet
  StartSide start_side = StartSide::kAhead;  ///< kLandmark: where start_landmark lies; kStreet: kBehind "away from"
  /// Start frame kStreet: "… towards <street>", the next named street meeting the start street ahead, or with
  /// start_side kBehind "… away from <street>", one met behind (giveStartByCue); −1: none (the landmark walked to
  /// gives the direction).
  int start_cue_street = -1;
  StartCue start_cue = StartCue::kNone;  ///< the cue giveStartByCue gave (start frame kStreet / kLandmark)
  /// Where several branches fit the turn told at `to`: +1 the sharpest of them, −1 the least sharp ("turn right,
  /// taking the sharper of the ways to the right"); 0 when the turn alone picks the branch.
  int side_pick = 0;
  /// Where nothing else singles the branch out: +k "take the k-th way from the left", −k "… from the right"
  /// (every way leaving `to` but the arrival is counted); 0 otherwise.
  int ordinal = 0;
  /// The ordinal counts ways side by side that are too close to be told apart at a glance (the fallback, where
  /// nothing else singles the way out): the stranger is told so and keeps them in order.
  bool ways_side_by_side = false;
  bool name_out = false;       ///< "onto <street>" at `to`
  bool category_out = false;   ///< "onto the <category>" at `to`
  bool name_along = false;     ///< "follow <street>" from `from`
  /// "Follow the path" from `from`: on footways the stranger keeps to the path through junctions where nothing
  /// else is said (pathContinuation, RecipientOptions::follow_path).
  bool follow_path = false;
  /// A double turn ("turn right and then immediately left"): the anchor and `turn` are told at decision point
  /// `to` − 1, and `then_turn` at `to`, the very next junction, at most RecipientOptions::double_turn_max_m on;
  /// the street naming (`name_out`, `category_out`) is that of `to`. kStraight: a single turn.
  TurnDirection then_turn = TurnDirection::kStraight;
  int out_street = -1;         ///< the street left on at `to` (said when name_out)
  StreetCategory out_category = StreetCategory::kFootway;  ///< its category (said when category_out)
  int along_street = -1;       ///< the street followed from `from` (said when name_along)
  int passing_landmark = -1;   ///< "pass <landmark> on your left/right"
  int passing_side = 0;        ///< +1 left, −1 right
  int heading_landmark = -1;   ///< "head towards <landmark>" after `from` (not at the start)

  /// Pieces of information the recipient must remember (Mark's slots, ch. 2.3.3).
  int slots() const;
  /// Whether this is a double turn (then_turn set).
  bool isDoubleTurn() const { return then_turn != TurnDirection::kStraight; }
  /// The decision point the anchor and `turn` describe: `to`, or `to` − 1 for a double turn.
  int anchorPoint() const { return isDoubleTurn() ? to - 1 : to; }
  nlohmann::json toJson() const;
};

std::string_view abstractionName(Abstraction a);
std::string_view anchorName(Anchor a);
std::string_view turnDirectionName(TurnDirection d);
std::string_view turnFrameName(TurnFrame f);
std::string_view startFrameName(StartFrame f);
/// "street ahead", "landmark at the first turn", … ("" for kNone).
std::string_view startCueName(StartCue c);
/// "north", "north-east", … for 0 … 7.
std::string_view cardinalName(int cardinal);
/// True for the three left turns.
bool isLeft(TurnDirection d);

}  // namespace hnav::directions
