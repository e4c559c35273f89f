#pragma once
/// @file
/// Grounding raw human route descriptions in the instruction MDP (ch. 2.4.1 did this by hand): the text is cut
/// into clauses; street names (fuzzy: "Rue Grimaldi", "rue grimaldi", "Grimaldi street", "-straße"/"-str."),
/// landmark names and categories, turn words, counters ("the third", "2nd", "two streets"), "n times", distances
/// ("200 m", "a few hundred metres"), cardinal directions, street categories and arrival words are found in each
/// clause; dynamic programming over (MDP state, clauses consumed) then picks the valid trajectory whose actions'
/// slots best match consecutive groups of clauses. Each grounded description gets a confidence in [0, 1].

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "hnav/directions/corpus.hpp"
#include "hnav/directions/instruction_mdp.hpp"

namespace hnav::directions {

/// What a piece of text says.
enum class MentionKind : std::uint8_t {
  kName,          ///< a street or landmark (by name or landmark category): candidates carry the ids
  kTurn,          ///< "turn left", "bear right", "the first left"
  kStraight,      ///< "straight on", "continue", "carry on"
  kSide,          ///< "on your left" (where a landmark or side street is)
  kCounter,       ///< "the third intersection", "2nd street", "two blocks", "the next left"
  kTimes,         ///< "twice", "three times", "… again"
  kDistance,      ///< "200 m", "a few hundred metres", "5 minutes"
  kCardinal,      ///< "north", "south-west", "eastwards"
  kCategory,      ///< a street category: "footpath", "the main road", "steps"
  kGoal           ///< "destination", "you have arrived", "you are there"
};
std::string_view mentionKindName(MentionKind kind);

/// The role cue in front of a name ("onto", "along", "at", "past", "towards", "walk to", "start on").
enum class NameRole : std::uint8_t { kAny, kOnto, kAlong, kAt, kPast, kTowards, kTo, kStart };

/// A street or landmark a name mention may refer to, with how well the words match (0, 1].
struct NameCandidate {
  bool landmark = false;  ///< false: street index, true: landmark index
  int id = -1;
  double quality = 0.0;
};

/// One thing found in the text.
struct Mention {
  MentionKind kind = MentionKind::kName;
  int segment = 0;                     ///< clause index
  std::size_t begin = 0, end = 0;      ///< byte range in the description's text
  NameRole role = NameRole::kAny;
  std::vector<NameCandidate> candidates;  ///< kName
  int side = 0;                        ///< kTurn / kSide: +1 left, −1 right
  int degree = 0;                      ///< kTurn: 0 plain, 1 slight, 2 sharp
  int count = 0;                       ///< kCounter / kTimes: n
  int count_kind = 0;                  ///< kCounter: 0 unspecified, 1 intersections, 2 streets on a side
  double metres = 0.0, tolerance = 0.0;///< kDistance: said value and relative tolerance
  /// kDistance: how much further on the goal is, said in a sentence about the goal ("Your destination is about
  /// 50 m further on.", "… 50 m from there"): the goal's distance from where the closing starts, no distance anchor.
  bool to_goal = false;
  int cardinal = -1;                   ///< kCardinal: 0 … 7 = N … NW
  StreetCategory category = StreetCategory::kFootway;  ///< kCategory
  nlohmann::json toJson() const;
};

/// A clause of the description.
struct TextSegment {
  std::size_t begin = 0, end = 0;  ///< byte range in the text
  std::string text;
  bool sentence_start = true;      ///< false for a clause inside a sentence ("…, then turn left")
};

/// The clauses of a description and what they mention. Only streets and landmarks that some action of `mdp`
/// names (or that the route passes) are looked for.
struct TextAnalysis {
  std::vector<TextSegment> segments;
  std::vector<Mention> mentions;  ///< in text order
};
TextAnalysis analyseText(const WalkingMap& map, const InstructionMdp& mdp, std::string_view text);

/// Scores of the alignment (all dimensionless, higher = better match).
struct GroundingOptions {
  double match_weight = 2.0;         ///< a mention that supports a slot (times the match quality, ≤ 1.25×)
  double unmatched_penalty = 1.3;    ///< a content mention that no slot uses (or a skipped clause has)
  double contradiction_penalty = 2.0;///< a mention that contradicts the action (left vs right, wrong count)
  double unsupported_penalty = 1.2;  ///< an information slot of the action the text does not mention
  double silent_turn_penalty = 0.4;  ///< a turn the text does not mention
  double action_penalty = 0.3;       ///< per action (fewer, longer instructions where the text allows)
  double empty_action_penalty = 0.8; ///< an action covering no text (people skip small zigzags)
  double mid_sentence_penalty = 0.6; ///< an instruction starting inside a sentence
  int max_group = 6;                 ///< most clauses one instruction may span
  bool isValid(std::string* why) const;
};

/// One grounded instruction: the action, the clauses it covers and how well they agree.
struct GroundedInstruction {
  int action = -1;
  int segment_begin = 0, segment_end = 0;  ///< clauses [begin, end); equal for an instruction without text
  std::string snippet;                     ///< the covered text
  double score = 0.0;
  int mentions = 0, mentions_matched = 0;  ///< content mentions in the clauses, and those a slot used
  int slots = 0, slots_supported = 0;      ///< information slots of the action, and those the text mentions
  int contradictions = 0;
  double confidence = 0.0;                 ///< see Grounding::confidence
};

/// The closest valid trajectory for a text.
struct Grounding {
  std::vector<GroundedInstruction> instructions;
  std::vector<int> actions;                 ///< action ids, start to goal
  std::vector<int> skipped_segments;        ///< clauses no instruction covers
  double score = 0.0;
  int mentions = 0, mentions_matched = 0, slots = 0, slots_supported = 0, contradictions = 0, empty_actions = 0;
  /// F1 of (mentions matched / mentions, slots supported / slots) × max(0, 1 − 0.15 · contradictions) ×
  /// (1 − 0.5 · instructions without text / instructions); 0 for a text without any mention.
  double confidence = 0.0;
  nlohmann::json toJson(const InstructionMdp& mdp) const;
};

/// Grounds one description. Throws InputError("grounding options", …) for invalid options.
Grounding groundText(const WalkingMap& map, const InstructionMdp& mdp, std::string_view text,
                     const GroundingOptions& options = {});

/// What annotating a corpus found.
struct AnnotateSummary {
  int descriptions = 0;
  int routes = 0;
  double mean_confidence = 0.0, min_confidence = 1.0;
  int low_confidence = 0;  ///< below AnnotateOptions::warn_below
  double seconds = 0.0;
  nlohmann::json toJson() const;
};

struct AnnotateOptions {
  GroundingOptions grounding;
  double warn_below = 0.6;            ///< descriptions below this confidence are counted (and listed by the CLI)
  std::filesystem::path picture_dir;  ///< non-empty: one PNG and SVG per description (grounding_<k>.png/.svg)
  bool isValid(std::string* why) const;
};

/// Grounds every description of `corpus` (actions it already has are replaced) and stores each grounding in
/// CorpusEntry::grounding. Throws like groundCorpus for unusable maps or routes.
Corpus annotateCorpus(const Corpus& corpus, const AnnotateOptions& options, AnnotateSummary* summary = nullptr,
                      Progress* progress = nullptr);

}  // namespace hnav::directions
