#pragma once
/// @file
/// Route descriptions from a reward model (ch. 2.4.1): a model is a FeatureSpace plus weights θ; a description is
/// a trajectory through the route's InstructionMdp — sampled from the MaxEnt policy (seeded) or the most likely
/// one — rendered to text with sentence templates (several variants per instruction type, never the same
/// phrasing twice in a row). The turn-by-turn baseline is a fixed model in the style of web routing services.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hnav/directions/instruction_mdp.hpp"

namespace hnav::directions {

/// A learned (or hand-set) reward: r(a) = θᵀ φ(a) over `space`.
struct DirectionsModel {
  std::string name = "model";
  FeatureSpace space;
  std::vector<double> weights;  ///< θ, one per space.names() entry

  /// {"name", "features": [names], "context_features": [...], "weights": [...]} (docs/formats.md).
  nlohmann::json toJson() const;
  /// Throws InputError(source, …) for a malformed document or a weight count that does not match.
  static DirectionsModel fromJson(const nlohmann::json& json, const std::string& source);
  static DirectionsModel load(const std::filesystem::path& path);
  void save(const std::filesystem::path& path) const;

  /// Web-service style: start with a cardinal direction on the street, then one instruction per turn with the
  /// distance and the street name, no landmarks.
  static DirectionsModel turnByTurnBaseline();
  /// A teacher that prefers landmarks, few instructions and chunking (for experiments). Both teachers use the
  /// base features plus instructions | is_turn.
  static DirectionsModel landmarkTeacher();
  /// A teacher that prefers street names, distances and turn-by-turn instructions (for experiments).
  static DirectionsModel streetTeacher();
};

/// How to pick the trajectory.
enum class DescribeMode { kSample, kMostLikely };

/// A rendered description.
struct Description {
  std::vector<int> actions;                ///< action ids in the route's MDP
  std::vector<int> drawn_actions;          ///< the trajectory as drawn, before describeRoute's repairs
  std::vector<Instruction> instructions;
  std::vector<std::string> sentences;      ///< one paragraph per instruction
  std::vector<std::vector<int>> templates; ///< template ids used by each paragraph
  double log_likelihood = 0.0;             ///< ln p_θ(τ) under the model used
  /// The whole text, paragraphs joined by spaces.
  std::string text() const;
  nlohmann::json toJson(const InstructionMdp& mdp) const;
};

/// The repetition filter of ch. 2.4.4: runs of plain "go straight on at the next intersection" instructions are
/// replaced by the MDP's counted instruction over the same stretch where one exists ("… through three
/// intersections"), and such a run with the plain turn at the next junction after it by the MDP's counted turn
/// ("Turn left at the second intersection."); the result is still a trajectory of `mdp`.
std::vector<int> mergeRepeatedStraights(const InstructionMdp& mdp, std::vector<int> actions);

/// A turn and a turn at the very next junction, two sentences ("Turn right at the next corner. Shortly after, turn
/// left onto the footpath.", the second by any anchor but a landmark: the next junction, a street or category
/// there, a few metres), replaced by the MDP's double turn that says the same in one ("… turn right and then
/// immediately left") where it has one (RecipientOptions::double_turn_max_m) and the second turn says nothing else
/// (no branch pick, street to follow, path, landmark passed or turned at: the double turn cannot say it); the double
/// turn naming the street the second named is preferred.
/// The result is still a trajectory of `mdp`.
std::vector<int> mergeJogs(const InstructionMdp& mdp, std::vector<int> actions);

/// Whether `in` goes straight on at its end (not a double turn, not the goal): one step of a straight-on run.
bool isStraightOn(const InstructionMdp& mdp, const Instruction& in);

/// Whether `candidate` says in one instruction what the run from `first` to `last` says (same start and end
/// point, `last`'s turn, double turn, way pick and street into; no count of turns or side streets; a start by a
/// landmark or street kept): the MDP offers it only where the stranger walks the junctions between unaided
/// (the same-name / straightest continuation).
bool coversStraightRun(const Instruction& first, const Instruction& last, const Instruction& candidate);

/// Runs of two or more straight-on instructions ("Go straight across the next intersection. Keep to X. At the
/// junction after that, go straight on again. Walk past Y, …"), with the instruction after them where one covers
/// both, replaced by the MDP's one instruction over the stretch (coversStraightRun) — one that names the street
/// followed, a landmark passed or the end where any does ("Follow X past Y as far as Z"), the most likely under θ
/// among those; else the longest part of the run that one instruction covers. The result is still a trajectory
/// of `mdp`.
std::vector<int> mergeStraightRuns(const InstructionMdp& mdp, const FeatureMdp& fm, std::span<const double> theta,
                                   std::vector<int> actions);

/// The thesis's other repetition (ch. 2.4.4): two consecutive instructions naming the same landmark (or two
/// landmarks of the same name) in any role. The later one is replaced by the most likely (under θ, over `fm`) instruction for the same stretch that does not name it,
/// else the earlier one, else one instruction covering both stretches; the result is still a trajectory of `mdp`.
/// `unresolved` (when not null) gets the number of repeats no replacement could remove.
std::vector<int> avoidRepeatedLandmarks(const WalkingMap& map, const InstructionMdp& mdp, const FeatureMdp& fm,
                                        std::span<const double> theta, std::vector<int> actions,
                                        int* unresolved = nullptr);

/// No street named twice in consecutive sentences, nor twice in one ("Follow X" right after a sentence naming X,
/// or in the sentence that turns onto X; "onto X" where the anchor is X): the instruction is replaced by the MDP's
/// twin without the redundant mentions where one exists (else without one of two), else (the name is needed there:
/// an anchor, a landmark of that name, a turn that must be named) the previous instruction by its twin without it;
/// "Follow X" also goes where a landmark of the same instruction carries the name X. Streets are compared by name
/// (`map`'s), so two ways of one street count as one. The result is still a trajectory of `mdp`.
std::vector<int> avoidRepeatedStreetNames(const WalkingMap& map, const InstructionMdp& mdp, std::vector<int> actions);

/// The names instruction `in` says: its streets in any role (the street names of `map`) and its landmarks (a
/// landmark may carry a street's name, "Place d'Armes" as a square). Used to keep a name out of consecutive sentences.
std::vector<std::string> namesSaid(const WalkingMap& map, const Instruction& in);

/// Where a description's start can be given without a compass (giveStartByCue), in this order of preference:
/// (1) along the start street towards a named street meeting it in sight ahead — within
/// RecipientOptions::visible_target_m, the nearest first — and not in sight the other way ("Walk along S towards
/// X"); (2) a landmark ahead; (3) a landmark beside; (4) one behind; (5) a landmark at the route's first turn
/// ("towards L", where the first instruction turns); (6) towards the street or square where the start street ends,
/// any distance, when the street is straight enough to see along to it (RecipientOptions::street_sight_offset_m:
/// "… towards X, at the end of the street"); (7) towards the first named cross street further ahead on such a
/// straight stretch, where the route follows the start street to it; (8) away from a named street in sight the
/// other way along the start way and not the way the route goes ("Walk away from X first", for park
/// paths and footways that meet no named street ahead); (9) a landmark in sight ahead but to one side, between
/// landmark_cone_deg and ahead_side_max_deg off the heading ("Set off with L ahead on your left"); (10) one as far
/// off straight behind ("Set off with L behind you on your right"). A compass direction only where none exists.
/// Every distance of a cue is the recipient's (how far a street or landmark is in sight, how close a landmark beside
/// must be, where a sidewalk is its street): giveStartByCue takes the RecipientOptions the description is for, so
/// that the strict follower executes every cue offered.
struct StartCueOptions {
  /// "Head towards L" / "walk away from L": a landmark within this angle of the heading or of straight behind
  /// (default 20°) …
  double landmark_cone_deg = 20.0;
  /// … and at least this far from the start (default 30 m; behind: a third of it).
  double landmark_min_m = 30.0;
  /// "With L on your left": a landmark within RecipientOptions::landmark_cue_m of the start and between these angles
  /// off the heading (defaults 50° and 130°).
  double beside_min_deg = 50.0;
  double beside_max_deg = 130.0;  ///< the farthest a beside landmark may be from the heading (default 130°)
  /// "With L ahead on your left": a landmark landmark_min_m … RecipientOptions::visible_target_m (and its own
  /// Landmark::visibility_m) from the start,
  /// more than landmark_cone_deg and at most this far off the heading (default 60°; the stranger heads 45° to the
  /// side of it, so it is never told a direction near the perpendicular, where the two ways are hard to tell); the
  /// same angles off straight behind for "with L behind you on your left".
  double ahead_side_max_deg = 60.0;
  /// A landmark at the first turn: within RecipientOptions::landmark_cue_m of the first decision point where the
  /// description turns, and within this angle of the heading seen from the start (default 45°).
  double turn_landmark_cone_deg = 45.0;
  double min_saliency = 0.3;  ///< landmarks salient enough for a start cue (default 0.3)
  /// The generator's margin on the recipient's line of sight along a straight street (default 2 m): a street is
  /// offered as seen ahead only when it keeps within street_sight_offset_m minus this, and one is taken as seen
  /// behind (no direction) already within street_sight_offset_m plus this, so that rounding never makes a cue the
  /// stranger cannot resolve.
  double sight_margin_m = 2.0;

  bool isValid(std::string* why) const;
  /// Throws InputError(source, …) when not valid.
  void requireValid(const std::string& source) const;
};

/// The start cue giveStartByCue would give instructions[0] (a copy with the start rewritten), or nullopt where the
/// start is not a compass direction or no cue exists. A street cue or landmark named by the first two instructions
/// is not used (no name twice in consecutive sentences). Throws InputError for invalid options.
std::optional<Instruction> startCue(const WalkingMap& map, const Route& route, const std::vector<Instruction>& instructions,
                                    const RecipientOptions& recipient = {}, const StartCueOptions& options = {});
/// Replaces a compass start of instructions[0] by startCue's; returns whether it did.
bool giveStartByCue(const WalkingMap& map, const Route& route, std::vector<Instruction>& instructions,
                    const RecipientOptions& recipient = {}, const StartCueOptions& options = {});
/// The shared rule that resolves "along the start street towards `street`": +1 when walking the start street in
/// the route's direction sees `street` (meets it within recipient.visible_target_m, or further on along a stretch
/// straight enough to see along, street_sight_offset_m) and the other way does not (within twice
/// visible_target_m, nor along a straight stretch), −1 the reverse, 0 neither or both. `margin_m`: the generator's
/// StartCueOptions::sight_margin_m (0 for a follower).
int startCrossStreetSide(const WalkingMap& map, const Route& route, int street, const RecipientOptions& recipient = {},
                         double margin_m = 0.0);

/// Describes the route of `mdp` with `model` (samples pass through mergeRepeatedStraights, mergeJogs and mergeStraightRuns, every description
/// through avoidRepeatedLandmarks and avoidRepeatedStreetNames; log_likelihood is that of the final actions). Throws InputError("model", …)
/// when the model's weights do not fit.
/// `filter_repeats` = false keeps samples exactly as drawn from the policy (demonstrations with a known reward).
Description describeRoute(const WalkingMap& map, const InstructionMdp& mdp, const DirectionsModel& model,
                          DescribeMode mode, std::uint64_t seed = 1, bool filter_repeats = true);

/// Renders instructions to text (seeded choice among template variants, no template reused by consecutive
/// paragraphs). Fills description.sentences and .templates. The closing names and places the goal by `recipient`'s
/// goal_landmark_m and goal_distance_m (describeRoute passes the MDP's).
void renderDescription(const WalkingMap& map, const Route& route, Description& description, std::uint64_t seed,
                       const RecipientOptions& recipient = {});

/// How a sentence names a landmark: with what it is where its name does not say so and a stranger could not
/// tell ("the Büffeljagd sculpture", "the Spar supermarket", "the Albrecht von Roon memorial"); the bare name
/// where it says it ("Café Viktoria", "Pharmacie Marsan"), for famous landmarks and for kinds not listed. The
/// name itself is always said verbatim.
std::string landmarkPhrase(const Landmark& landmark);

/// Number of sentence templates (all instruction types, slots and variants).
int templateCount();

}  // namespace hnav::directions
