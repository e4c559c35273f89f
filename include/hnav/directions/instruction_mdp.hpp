#pragma once
/// @file
/// The instruction MDP of a route (ch. 2.3.1, Fig. 2.1): states are the route's decision points (the start
/// state carries the unknown start orientation), actions are all valid, unambiguous instructions from one
/// decision point to a later one with every combination of their slots. Each action has the features of
/// Table 2.1 (sparse) and the contexts of Table 2.2; FeatureSpace adds context-dependent copies (eq. 2.8) chosen
/// by mutual information (eq. 2.9) and turns an InstructionMdp into the FeatureMdp that MaxEntIrl learns on.

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "hnav/directions/instruction.hpp"
#include "hnav/directions/max_ent_irl.hpp"
#include "hnav/directions/recipient.hpp"
#include "hnav/directions/route.hpp"
#include "hnav/directions/walking_map.hpp"

namespace hnav::directions {

/// Base features of Table 2.1 (indices into an action's base feature vector). Discretised quantities are one-hot
/// groups; lengths are in km, landmark distances in units of 100 m, saliencies in [0, 1].
namespace feature {
enum : int {
  kInstructions, kSlots1, kSlots2, kSlots3, kSlots4, kSlots5Plus,
  kTurnByTurn, kChunked, kDestinationLevel,
  kSegmentLengthKm, kIntersections,
  kStreetNameRefs, kStreetNameSaliency, kCrossStreetRefs, kCrossStreetSaliency,
  kStreetCategoryRefs, kCrossCategoryRefs,
  kHeadTowardsRefs, kHeadTowardsSaliency, kHeadTowardsDistance,
  kLandmarkRefs, kLandmarkDistance, kLandmarkAhead, kLandmarkSide, kLandmarkBehind, kLandmarkSaliency,
  kAnchorNext, kAnchorCounter, kAnchorSideCounter, kAnchorLandmark, kAnchorMetric, kAnchorCrossStreet,
  kAnchorCrossCategory, kAnchorGoal, kAnchorTimes, kAnchorDestination,
  kMetricShort, kMetricMedium, kMetricLong,
  kCounter1, kCounter2, kCounter3, kCounter4Plus,
  kTurnEgocentric, kTurnCardinal, kTurnCounter,
  kStartCardinal, kStartLandmark, kStartStreet,
  kTimesChunking,
  kCount
};
}  // namespace feature
/// Names of the base features ("instructions", "slots=1", …), feature::kCount entries.
std::span<const std::string_view> baseFeatureNames();

/// Contexts of Table 2.2, evaluated at the decision point where the instruction ends (is_at_start: where it
/// begins).
enum class Context : int {
  kIsAtStart, kIsAtGoal, kIsDeadEnd, kIsTurn, kTurnAngle, kNavigationComplexity, kLandmarkPresent,
  kBestLandmarkSaliency, kStreetNameSaliency, kStreetCategory, kStreetCategoryDifference
};
inline constexpr int kNumContexts = 11;
/// "is_at_start", …
std::string_view contextName(int context);
/// Number of values of a context (2 for the booleans, 4 turn angles, 4 complexities, 3 saliency levels,
/// 7 categories, 5 category differences −2 … +2).
int contextValueCount(int context);
/// A value's label ("90° turn", "+2" …).
std::string contextValueLabel(int context, int value);

/// Limits of MDP construction. Actions are valid only for the stranger `recipient`: landmark cues near and on or
/// before their decision point, "head towards / walk to" targets in sight, counts of perceived junctions up to
/// recipient.max_count, a turn named wherever the default continuation goes elsewhere.
struct InstructionMdpOptions {
  RecipientOptions recipient;       ///< who follows the descriptions (recipient.hpp)
  int max_anchor_landmarks = 3;     ///< turn-anchor landmarks tried per end point (most salient first)
  int max_passing_landmarks = 2;    ///< "pass …" landmarks per instruction
  int max_heading_landmarks = 2;    ///< "head towards …" landmarks per decision point
  int max_cross_streets = 2;        ///< crossing street names tried per end point
  int max_counter = 5;              ///< largest "n-th intersection / street" counted (also ≤ recipient.max_count)
  int max_times = 3;                ///< largest n in "turn right n times"
  double head_towards_cone_deg = 20.0;   ///< a "head towards" landmark lies this close to the heading
  double head_towards_max_m = 600.0;     ///< and at most this far
  double head_towards_min_saliency = 0.3;
  double destination_min_saliency = 0.45;  ///< landmarks salient enough for "Walk to …"
  double destination_radius_m = 50.0;      ///< … when this close to the decision point
  double destination_max_m = 500.0;        ///< … and at most this far along the route (a stranger finds it),
                                           ///< unless no other instruction leaves the decision point
  double street_destination_max_m = 500.0; ///< "Walk to <street>" (reached at its nearest point) at most this far
  bool isValid(std::string* why) const;
};

/// One action of the MDP: the instruction and its contexts.
struct MdpAction {
  Instruction instruction;
  std::array<std::uint8_t, kNumContexts> context{};
};

/// What building an MDP produced.
struct InstructionMdpSummary {
  int states = 0;
  int actions = 0;
  int fallback_actions = 0;  ///< instructions kept although ambiguous, so every state reaches the goal
  double seconds = 0.0;
  nlohmann::json toJson() const;
};

/// All valid descriptions of one route.
class InstructionMdp {
 public:
  /// Builds the MDP. Throws InputError("route", …) for a route without decision points.
  static InstructionMdp build(const WalkingMap& map, const Route& route, const InstructionMdpOptions& options = {});

  int numStates() const { return static_cast<int>(route_.points.size()); }
  int numActions() const { return static_cast<int>(actions_.size()); }
  const std::vector<MdpAction>& actions() const { return actions_; }
  /// Action ids leaving state s (contiguous).
  std::pair<int, int> actionsFrom(int s) const { return {state_begin_[s], state_begin_[s + 1]}; }
  /// The sparse base features of action a: (feature index, value) pairs.
  std::span<const std::pair<std::uint16_t, float>> baseFeatures(int a) const;
  /// Dense base feature vector of action a (feature::kCount).
  std::vector<double> denseBaseFeatures(int a) const;
  const Route& route() const { return route_; }
  /// The options it was built with (its recipient is who the descriptions are for: describeRoute's start cues).
  const InstructionMdpOptions& options() const { return options_; }
  const InstructionMdpSummary& summary() const { return summary_; }

 private:
  Route route_;
  InstructionMdpOptions options_;
  std::vector<MdpAction> actions_;
  std::vector<int> state_begin_;
  std::vector<int> feature_begin_;
  std::vector<std::pair<std::uint16_t, float>> features_;
  InstructionMdpSummary summary_;
  friend class MdpBuilder;
};

/// The learned feature set: the base features plus, for each selected (feature, context) pair, one copy per
/// context value that is active only in that value (eq. 2.8).
struct FeatureSpace {
  std::vector<std::pair<int, int>> pairs;  ///< (base feature, context)

  /// Total number of features.
  int size() const;
  /// Names: base names, then "<feature>|<context>=<value>".
  std::vector<std::string> names() const;
  /// The MDP with these features, ready for MaxEntIrl.
  FeatureMdp featureMdp(const InstructionMdp& mdp) const;
  /// Picks the `max_pairs` pairs with the largest mutual information MI(f; c) = H(f) − H(f | c) (bits, eq. 2.9)
  /// over the demonstrated actions, keeping only pairs above `min_bits`. Continuous features are binned.
  static FeatureSpace select(std::span<const InstructionMdp> mdps, std::span<const Demonstration> demonstrations,
                             int max_pairs = 24, double min_bits = 0.02);
  nlohmann::json toJson() const;
  /// Reads toJson()'s form; throws InputError(source, …) for unknown names.
  static FeatureSpace fromJson(const nlohmann::json& json, const std::string& source);
};

}  // namespace hnav::directions
