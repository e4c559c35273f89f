// A lone straight-on said with the turn after it (render_fold.hpp): "Carry straight on at the next junction. At
// the next corner, turn left." becomes "Carry straight on at the next junction, then at the next corner, turn left."

#include "directions/render_fold.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <string>
#include <string_view>

namespace hnav::directions {
namespace {

// Opening words of the turn templates that read on in lower case after ", then".
constexpr std::array<std::string_view, 22> kFoldOpenings = {
    "At", "When", "After", "Go", "Turn", "Take", "Walk", "Carry", "Keep", "In", "Some",
    "Bear", "Fork", "Just", "Soon", "Shortly", "A", "On", "Cross", "Double", "Make", "Find"};

std::string_view foldFirstWord(const std::string& s) {
  std::size_t e = 0;
  while (e < s.size() && std::isalpha(static_cast<unsigned char>(s[e]))) ++e;
  return std::string_view(s).substr(0, e);
}

// One sentence only: a single full stop, at the end.
bool foldOneSentence(const std::string& s) {
  return !s.empty() && s.back() == '.' && std::count(s.begin(), s.end(), '.') == 1 && s.find(':') == std::string::npos;
}

// Whether a sentence says "then" already (its opening word aside).
bool foldSaysThen(std::string_view s) { return s.find(" then") != std::string_view::npos; }

// Whether both sentences say one street category ("Cross the footpath and keep going, then at the footpath, keep
// right." reads as one footpath, where they are two).
bool foldSameCategory(const std::string& a, const std::string& b) {
  for (int c = 0; c < kNumStreetCategories; ++c) {
    const std::string phrase = "the " + std::string(streetCategoryPhrase(static_cast<StreetCategory>(c)));
    if (a.find(phrase) != std::string::npos && b.find(phrase) != std::string::npos) return true;
  }
  return false;
}

}  // namespace

void foldLoneStraights(Description& d, int goal, std::size_t max_chars) {
  auto& ins = d.instructions;
  auto& text = d.sentences;
  const std::size_t n = std::min(ins.size(), text.size());
  auto turns = [&](std::size_t k) { return ins[k].turn != TurnDirection::kStraight && ins[k].to != goal; };
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const Instruction& in = ins[k];
    if (in.turn != TurnDirection::kStraight || in.to == goal || in.isDoubleTurn() || !turns(k + 1)) continue;
    if (ins[k - 1].turn == TurnDirection::kStraight) continue;  // a run, not a lone straight-on
    if (!foldOneSentence(text[k]) || !foldOneSentence(text[k + 1])) continue;
    if (text[k].size() + text[k + 1].size() + 6 > max_chars) continue;
    // Not two distances in one sentence ("walk 50 m, then after 50 m …"), nor a second "then".
    if (in.anchor == Anchor::kMetric && ins[k + 1].anchor == Anchor::kMetric) continue;
    if (foldSameCategory(text[k], text[k + 1])) continue;
    // Nor a count after it: "Go straight ahead past two intersections, then at the second intersection, turn
    // right." reads as counting the two just passed.
    const Anchor then = ins[k + 1].anchor;
    if (then == Anchor::kCounter || then == Anchor::kSideCounter || then == Anchor::kTimes) continue;
    if (foldSaysThen(text[k]) || foldSaysThen(std::string_view(text[k + 1]).substr(std::min<std::size_t>(4, text[k + 1].size())))) continue;
    std::string next = text[k + 1];
    const std::string_view first = foldFirstWord(next);  // "Then …" is not among the openings: never folded
    if (std::find(kFoldOpenings.begin(), kFoldOpenings.end(), first) == kFoldOpenings.end()) continue;
    next[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(next[0])));
    text[k].back() = ',';
    text[k] += " then";
    text[k + 1] = next;
    ++k;  // the turn sentence is taken; it cannot fold into the one after it
  }
}

}  // namespace hnav::directions
