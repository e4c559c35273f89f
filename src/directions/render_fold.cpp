// A lone straight-on said with the turn after it (render_fold.hpp): "Carry straight on at the next junction. At
// the next corner, turn left." becomes "Carry straight on at the next junction, then at the next corner, turn left."

#include "directions/render_fold.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <string>
#include <string_view>
#include <utility>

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

// Whether two words are one, regardless of case.
bool foldSameWord(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
  }
  return true;
}

// "At once" phrases: one per sentence ("Just after that, turn left, then shortly after, right." says it twice).
int foldAtOncePhrases(const std::string& s) {
  std::string low;
  for (const char c : s) low += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  int n = 0;
  for (const char* p : {"shortly after", "just after that", "immediately", "straight away", "straight after",
                        "a few steps on", "soon after"}) {
    for (std::size_t at = low.find(p); at != std::string::npos; at = low.find(p, at + 1)) ++n;
  }
  return n;
}

// Whether paragraphs ta (of a) and tb (of b), one sentence each, may be joined by ", then" at all: short enough,
// not two distances ("walk 50 m, then after 50 m …"), not one category for two ways, no count after the join
// ("Go straight ahead past two intersections, then at the second intersection, turn right." reads as counting
// the two just passed), no "then" said already.
bool foldJoinable(const Instruction& a, const Instruction& b, const std::string& ta, const std::string& tb,
                  std::size_t max_chars) {
  if (!foldOneSentence(ta) || !foldOneSentence(tb)) return false;
  if (ta.size() + tb.size() + 6 > max_chars) return false;
  if (a.anchor == Anchor::kMetric && b.anchor == Anchor::kMetric) return false;
  if (foldSameCategory(ta, tb)) return false;
  if (b.anchor == Anchor::kCounter || b.anchor == Anchor::kSideCounter || b.anchor == Anchor::kTimes) return false;
  return !foldSaysThen(ta) && !foldSaysThen(std::string_view(tb).substr(std::min<std::size_t>(4, tb.size())));
}

// Joins `next` (the second paragraph's words) to `first` by ", then" into one sentence, `second` keeping the rest.
void foldJoin(std::string& first, std::string& second, std::string next) {
  next[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(next[0])));
  first.back() = ',';
  first += " then";
  second = std::move(next);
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
    if (!foldJoinable(in, ins[k + 1], text[k], text[k + 1], max_chars)) continue;
    const std::string_view first = foldFirstWord(text[k + 1]);  // "Then …" is not among the openings: never folded
    if (std::find(kFoldOpenings.begin(), kFoldOpenings.end(), first) == kFoldOpenings.end()) continue;
    foldJoin(text[k], text[k + 1], text[k + 1]);
    ++k;  // the turn sentence is taken; it cannot fold into the one after it
  }
}

void foldShortTurns(Description& d, const Route& route, double max_gap_m, std::size_t max_chars) {
  auto& ins = d.instructions;
  auto& text = d.sentences;
  const int goal = static_cast<int>(route.points.size()) - 1;
  const std::size_t n = std::min(ins.size(), text.size());
  auto turns = [&](std::size_t k) { return ins[k].turn != TurnDirection::kStraight && ins[k].to != goal; };
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const Instruction& second = ins[k + 1];
    if (!turns(k) || !turns(k + 1)) continue;
    if (route.points[second.to].along_m - route.points[second.from].along_m > max_gap_m) continue;
    if (!foldJoinable(ins[k], second, text[k], text[k + 1], max_chars)) continue;
    if (std::islower(static_cast<unsigned char>(text[k][0])) != 0) continue;  // the second half of a fold already
    if (foldAtOncePhrases(text[k]) + foldAtOncePhrases(text[k + 1]) > 1) continue;
    if (foldFirstWord(text[k]) == "Then") continue;  // "Then keep right, then left." says "then" twice
    std::string next = text[k + 1];
    if (foldFirstWord(next) == "Then" && next.size() > 5 && next[4] == ' ') {
      next.erase(0, 5);  // "Then keep left." (a turn phrase) goes on as "…, then keep left."
      // Not where its first word is the opening before or after it ("Turn right …, then turn left.").
      if (foldSameWord(foldFirstWord(next), foldFirstWord(text[k])) ||
          (k + 2 < text.size() && foldSameWord(foldFirstWord(next), foldFirstWord(text[k + 2])))) {
        continue;
      }
    } else if (std::find(kFoldOpenings.begin(), kFoldOpenings.end(), foldFirstWord(next)) == kFoldOpenings.end()) {
      continue;
    }
    foldJoin(text[k], text[k + 1], std::move(next));
    ++k;
  }
}

}  // namespace hnav::directions
