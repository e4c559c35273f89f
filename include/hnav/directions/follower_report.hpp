#pragma once
/// @file
/// `hnav directions follow`: how strangers fare with the descriptions of each model. Seeded random routes on
/// several maps are described by every model (sampled, one seed per route) and walked by the strict follower;
/// the report gives per model the share that reaches the goal (with the reasons of the failures), the share of
/// landmark cues within the recipient's cue distance of their decision point, the sentences that say "onto"
/// the street one is already on, and the routes on which two models give word-for-word the same text.

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "hnav/core/progress.hpp"
#include "hnav/directions/describe.hpp"
#include "hnav/directions/recipient.hpp"
#include "hnav/directions/text_rules.hpp"

namespace hnav::directions {

/// Settings of the report.
struct FollowerReportOptions {
  int routes_per_map = 100;        ///< random routes per map
  double min_route_m = 300.0;      ///< route lengths (metres)
  double max_route_m = 2000.0;
  std::uint64_t seed = 1;          ///< route seed (map k uses seed + k)
  std::uint64_t describe_seed = 1; ///< describeRoute seed of every description
  RecipientOptions recipient;      ///< the MDP's and the follower's stranger
  int examples = 3;                ///< failed descriptions kept per model (text and reason)
  double short_step_m = 20.0;      ///< an instruction covering less walk than this (metres) is a short step
  int texts = 0;                   ///< descriptions of the first routes of each map kept per model (for reading)
  bool isValid(std::string* why) const;
};

/// Landmark use at the turns of routes (issue 16: "landmark style names a landmark wherever a person would"). A
/// turn is a decision point between start and goal where the route does not simply continue (an instruction must
/// tell it); it is cued where a landmark visible there cues the stranger (landmarkCues: within
/// RecipientOptions::landmark_cue_m, on or before it); offered where the MDP has a valid action whose anchor
/// (kLandmark, or kDestination by a landmark) is that landmark at that turn; named where the description's
/// instruction anchored there names one.
struct LandmarkUse {
  int turns = 0;          ///< decision points where the route does not simply continue
  int cued = 0;           ///< turns a landmark cues
  int offered = 0;        ///< turns with a valid landmark-anchored action
  int named = 0;          ///< turns where the description names a landmark as the anchor
  int named_offered = 0;  ///< … of the offered turns (equal to named: only valid actions are said)
  void add(const LandmarkUse& other);
  /// named_offered / offered in percent (100 when nothing was offered).
  double namedPercent() const { return offered > 0 ? 100.0 * named_offered / offered : 100.0; }
  nlohmann::json toJson() const;
};

/// The landmark use of `instructions` (a description of mdp's route) at the route's turns.
LandmarkUse landmarkUse(const WalkingMap& map, const InstructionMdp& mdp, const std::vector<Instruction>& instructions);

/// One model's figures.
struct ModelFollowStats {
  std::string model;
  int descriptions = 0;
  int reached = 0;                        ///< strict follower arrived
  std::map<std::string, int> failures;    ///< reason → count
  int landmark_cues = 0;                  ///< instructions ending at a landmark (not the goal)
  int landmark_cues_near = 0;             ///< … within landmark_cue_m of their decision point
  int turn_onto_current = 0;              ///< sentences saying "onto/into <the street one is on>"
  int fallback_routes = 0;                ///< routes whose MDP needed an ambiguous fallback action
  LandmarkUse landmark_use;               ///< landmarks named at the turns where one is on offer
  /// … the same for the sampled instructions before describeRoute's repairs (mergeJogs, avoidRepeatedLandmarks, …):
  /// where the two differ, a repair dropped an offered landmark
  LandmarkUse landmark_use_sampled;
  /// How the descriptions give the start: "cardinal", "landmark ahead", "landmark beside", "landmark behind",
  /// "street towards a street", "street" (towards the landmark walked to) → count
  std::map<std::string, int> starts;
  std::map<std::string, int> instructions; ///< map → instructions given
  std::map<std::string, int> short_steps;  ///< map → instructions covering less than short_step_m of walk
  TextRuleViolations text_rules;          ///< the text rules broken (checkTextRules), summed over descriptions
  std::vector<nlohmann::json> examples;   ///< failed descriptions: map, route, text, reason
  std::vector<nlohmann::json> texts;      ///< the descriptions of the first `texts` routes per map: map, route, text
  double reachedPercent() const { return descriptions > 0 ? 100.0 * reached / descriptions : 0.0; }
  double nearCuePercent() const { return landmark_cues > 0 ? 100.0 * landmark_cues_near / landmark_cues : 100.0; }
  nlohmann::json toJson() const;
};

/// The whole report.
struct FollowerReport {
  std::vector<std::string> maps;
  int routes = 0;
  double mean_route_m = 0.0;
  std::vector<ModelFollowStats> models;
  int duplicate_pairs = 0;   ///< (route, model pair) with identical texts
  int same_instruction_pairs = 0;  ///< (route, model pair) choosing the same instructions (worded apart or not)
  int compared_pairs = 0;    ///< (route, model pair) compared
  std::vector<nlohmann::json> duplicate_examples;
  double seconds = 0.0;
  nlohmann::json toJson() const;
};

/// Runs the report over `maps` (name, map) and `models`. Throws InputError("follower report", …) for invalid
/// options and InputError("map", …) when a map has too few routes of the requested length.
FollowerReport runFollowerReport(const std::vector<std::pair<std::string, const WalkingMap*>>& maps,
                                 const std::vector<DirectionsModel>& models, const FollowerReportOptions& options,
                                 Progress* progress = nullptr);

/// Sentences of `description` that name as the street turned onto the street the route is already on there
/// ("… onto Main Street" while on Main Street).
int countTurnsOntoCurrentStreet(const WalkingMap& map, const Route& route, const Description& description);

}  // namespace hnav::directions
