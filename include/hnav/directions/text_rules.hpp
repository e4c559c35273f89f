#pragma once
/// @file
/// An automatic check of the text rules of issue 16 on one generated description: distances rounded as people round
/// them (50 m steps below 300 m, 100 m steps from there on), "a little" / "a bit further" / "just ahead" only for
/// stretches under 100 m, a closing sentence that names or places the goal, a cardinal start only where the MDP offers
/// no start by a landmark or street (a cardinal start that names the start street in the first two sentences counts as
/// one by the street), no street named in two consecutive sentences nor twice in one, and no sentence that says it
/// crosses a street and goes onto it ("Carry straight on over X, onto it."), a cardinal turn only in the first
/// sentence, no sentence with a count and a way count ("Count three intersections and take the first way from the right
/// …"), and no street category said twice in one sentence ("At the footpath, keep right on to the footpath."), and a
/// closing sentence that says "destination" once ("Your destination is just ahead. Your destination is by X." says it
/// twice) and, unless a landmark names the goal, says its distance once it is goal_distance_m or more on and its side
/// where it lies off the street; and, read as a judge reads them: no two sentences in a row opening with the same word,
/// no "first way from the left" or "counting from" (the outermost way is said so), no double turn that reads "left and
/// right" (which can be read as one turn to each side), and no run of straight-ons along one street said one junction
/// at a time where one instruction of the MDP says it.

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hnav/directions/describe.hpp"

namespace hnav::directions {

/// Violations found in one or more descriptions (rule name → count), with one example sentence per rule.
struct TextRuleViolations {
  std::map<std::string, int> counts;
  std::map<std::string, std::string> examples;
  int total() const;
  /// Adds the violations of another check.
  void add(const TextRuleViolations& other);
  nlohmann::json toJson() const;
};

/// The first word of each sentence of `text`, lower case ("Turn left. At the church, …" → "turn", "at"). A full
/// stop ends a sentence where a space and a capital follow it, except after a number ("Straße des 17. Juni") or
/// a short capitalised abbreviation ("St. Charles").
std::vector<std::string> sentenceOpenings(const std::string& text);

/// Checks `description` of `mdp`'s route on `map` against the text rules; `goal_landmark_m` is the recipient's
/// distance within which a landmark names the goal (RecipientOptions::goal_landmark_m), `goal_distance_m` the one
/// from which a closing places the goal by its distance (RecipientOptions::goal_distance_m).
TextRuleViolations checkTextRules(const WalkingMap& map, const InstructionMdp& mdp, const Description& description,
                                  double goal_landmark_m = 30.0, double goal_distance_m = 40.0);

}  // namespace hnav::directions
