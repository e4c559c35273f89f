// The mentions of route descriptions that are not names: distances, counted intersections and streets, turns
// and sides, cardinal directions, street categories, repetitions ("twice"), "straight on" and the goal.

#include "directions/mention_patterns.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

namespace hnav::directions::text {

const std::string& MentionPatterns::w(std::size_t i) const {
  static const std::string empty;
  return i < tokens_.size() ? tokens_[i].norm : empty;
}

bool MentionPatterns::sameSegment(std::size_t i, std::size_t j) const {
  return i < tokens_.size() && j < tokens_.size() && tokens_[i].segment == tokens_[j].segment;
}

NameRole MentionPatterns::roleBefore(std::size_t first) const { return text::roleBefore(tokens_, first); }

Mention MentionPatterns::make(MentionKind kind, std::size_t first, std::size_t last) const {
  Mention m;
  m.kind = kind;
  m.segment = tokens_[first].segment;
  m.begin = tokens_[first].begin, m.end = tokens_[last].end;
  return m;
}

bool MentionPatterns::segmentHas(MentionKind kind, int segment) const {
  return std::any_of(out_.mentions.begin(), out_.mentions.end(),
                     [&](const Mention& m) { return m.kind == kind && m.segment == segment; });
}

void MentionPatterns::push(Mention m, std::size_t first, std::size_t last) {
  for (std::size_t k = first; k <= last && k < used_.size(); ++k) used_[k] = true;
  out_.mentions.push_back(std::move(m));
}

int MentionPatterns::numberAt(std::size_t i) const {
  if (tokens_[i].number && w(i).size() <= 5) return std::stoi(w(i));
  return numberWord(w(i));
}

bool MentionPatterns::findDistance(std::size_t i) {
  double value = 0.0, tolerance = 0.25;
  std::size_t unit = i + 1;
  if (tokens_[i].number || numberWord(w(i)) > 0) {
    value = numberAt(i);
    if (isAny(w(i + 1), {"hundred"})) value *= 100, ++unit;
    if (tokens_[i].decimal_point && sameSegment(i, i + 1)) {  // "1.2 km" (digits after the sixth ignored)
      const std::string digits = w(i + 1).substr(0, 6);
      value += std::stoi(digits) / std::pow(10.0, static_cast<double>(digits.size()));
      ++unit;
    } else if (tokens_[i].number && sameSegment(i, i + 1) && tokens_[i + 1].number && w(i + 1).size() <= 5) {
      // "100-200 m"
      value = 0.5 * (value + std::stoi(w(i + 1))), tolerance = 0.4, ++unit;
    }
  } else if (w(i) == "a" && isAny(w(i + 1), {"hundred"})) {
    value = 100, unit = i + 2;
  } else if (isAny(w(i), {"few", "several", "couple"}) && (w(i + 1) == "hundred" || w(i + 2) == "hundred")) {
    value = w(i) == "couple" ? 200 : w(i) == "few" ? 300 : 400, tolerance = 0.5;
    unit = w(i + 1) == "hundred" ? i + 2 : i + 3;
  } else if (w(i) == "half" && w(i + 1) == "a" && isAny(w(i + 2), {"kilometre", "kilometer", "km", "mile"})) {
    value = w(i + 2) == "mile" ? 800 : 500, tolerance = 0.3;
    push(distance(i, i + 2, value, tolerance), i, i + 2);
    return true;
  } else {
    return false;
  }
  if (!sameSegment(i, unit)) return false;
  const std::string& u = w(unit);
  if (isAny(u, {"m", "metre", "metres", "meter", "meters", "mtrs"})) {
  } else if (isAny(u, {"km", "kilometre", "kilometres", "kilometer", "kilometers"})) {
    value *= 1000.0;
  } else if (isAny(u, {"yards", "yard", "yds"})) {
    value *= 0.9144;
  } else if (isAny(u, {"minutes", "minute", "min", "mins"})) {
    value *= 80.0, tolerance = 0.5;
  } else {
    return false;
  }
  if (!(value > 0.0)) return false;
  Mention m = distance(i, unit, value, tolerance);
  // "50 m further on", "50 m from there": how much further (text_mentions.cpp keeps it for a goal sentence only).
  const std::size_t after = unit + 1;
  m.to_goal = sameSegment(unit, after) &&
              (isAny(w(after), {"further", "farther"}) || (w(after) == "from" && w(after + 1) == "there" && sameSegment(after, after + 1)));
  push(m, i, unit);
  return true;
}

Mention MentionPatterns::distance(std::size_t first, std::size_t last, double metres, double tolerance) const {
  Mention m = make(MentionKind::kDistance, first, last);
  m.metres = metres, m.tolerance = tolerance;
  return m;
}

bool MentionPatterns::findCounter(std::size_t i) {
  int n = ordinalWord(w(i));
  std::size_t first = i, last = i;
  if (n == 0 && tokens_[i].number && isAny(w(i + 1), {"st", "nd", "rd", "th"}) && sameSegment(i, i + 1)) {
    n = numberAt(i), last = i + 1;
  }
  const bool ordinal = n > 0;
  if (!ordinal) n = numberAt(i);
  if (n <= 0 || n > 12) return false;
  // Counted nouns after it (skipping fillers).
  int kind = 0;
  std::size_t k = last + 1;
  for (int skipped = 0; k < tokens_.size() && sameSegment(i, k) && skipped <= 3; ++k, ++skipped) {
    kind = counterNoun(w(k));
    if (kind != 0) break;
    if (!isAny(w(k), {"side", "possible", "available", "small", "little", "big", "of", "cross", "traffic"})) break;
  }
  const bool plural = kind != 0 && w(k).back() == 's' && w(k) != "crossroads";
  if (ordinal) {
    if (kind == 0) {
      // "at the third", "the second one"; not "first, head north" or "next to".
      if (w(i) == "next" || i == 0 || w(i - 1) != "the" || !sameSegment(i - 1, i)) return false;
      if (k < tokens_.size() && sameSegment(i, k) && !isAny(w(k), {"one", "and", "then"})) return false;
    }
  } else if (kind == 0 || !plural) {
    return false;
  }
  // "at each of the next two intersections": n turns in a row.
  const bool each = i >= 3 && w(i - 1) == "next" && w(i - 2) == "the" && w(i - 3) == "of";
  Mention m = make(each ? MentionKind::kTimes : MentionKind::kCounter, first, kind != 0 ? k : last);
  m.count = n;
  m.count_kind = kind;
  if (kind == 2 && isAny(w(k), {"left", "right"})) {  // "the first left" is also the turn
    push(m, first, last);
    return true;
  }
  push(m, first, kind != 0 ? k : last);
  return true;
}

bool MentionPatterns::findTurn(std::size_t i) {
  if (!isAny(w(i), {"left", "right"})) return false;
  const int side = w(i) == "left" ? 1 : -1;
  auto before = [&](std::size_t back) -> std::string {
    return i >= back && sameSegment(i - back, i) ? w(i - back) : std::string();
  };
  const bool turn_verb = isAny(before(1), {"turn", "go", "bear", "keep", "fork", "take", "veer", "hang", "swing",
                                          "make", "head", "sharp", "sharply", "slight", "slightly", "hard", "first",
                                          "second", "third", "next", "a", "turning", "back"}) ||
                         isAny(before(2), {"turn", "turns", "go", "take", "make", "bear"});
  const bool side_phrase = (isAny(before(1), {"your", "the", "its", "my"}) && isAny(before(2), {"on", "to", "at"})) ||
                           (before(1) == "the" && before(2) == "on");
  if (side == -1 && !turn_verb && !side_phrase &&
      isAny(w(i + 1), {"there", "here", "away", "now", "in", "next", "by", "behind", "opposite", "across", "after",
                       "before", "beside", "under", "outside", "ahead", "where", "at", "opposite", "on"})) {
    return false;
  }
  if (side == 1 && isAny(before(1), {"ve", "have", "has", "is", "was"})) return false;
  const bool street_side = side_phrase && counterNoun(before(3)) == 2;
  if (side_phrase && !street_side && !(before(2) == "to" && before(1) == "the")) {
    Mention m = make(MentionKind::kSide, i, i);
    m.side = side;
    push(m, i, i);
    return true;
  }
  Mention m = make(MentionKind::kTurn, i, i);
  m.side = side;
  // The word right before ("bear left", "sharp right"), or the one before "a"/"the"/"to" ("make a hard left").
  std::vector<std::string> modifiers = {before(1)};
  if (isAny(before(1), {"a", "the", "to"}) || isAny(before(2), {"a", "the"})) modifiers.push_back(before(2));
  if (isAny(before(1), {"to"}) && isAny(before(2), {"the"})) modifiers.push_back(before(3));
  for (const std::string& b : modifiers) {
    if (isAny(b, {"slight", "slightly", "bear", "fork", "veer", "half", "keep"})) m.degree = 1;
    if (isAny(b, {"sharp", "sharply", "hard", "double"})) m.degree = 2;
  }
  push(m, i, i);
  return true;
}

bool MentionPatterns::findCardinal(std::size_t i) {
  auto base = [](std::string s) {
    for (const char* suffix : {"wards", "ward", "erly"}) {
      const std::string x(suffix);
      if (s.size() > x.size() + 3 && s.ends_with(x)) return s.substr(0, s.size() - x.size());
    }
    return s;
  };
  static const std::map<std::string, int> k = {{"north", 0}, {"northeast", 1}, {"east", 2}, {"southeast", 3},
                                               {"south", 4}, {"southwest", 5}, {"west", 6}, {"northwest", 7}};
  const auto it = k.find(base(w(i)));
  if (it == k.end()) return false;
  int c = it->second;
  std::size_t last = i;
  if ((c == 0 || c == 4) && sameSegment(i, i + 1)) {
    const std::string next = base(w(i + 1));
    if (next == "east") c = c == 0 ? 1 : 3, last = i + 1;
    if (next == "west") c = c == 0 ? 7 : 5, last = i + 1;
  }
  Mention m = make(MentionKind::kCardinal, i, last);
  m.cardinal = c;
  push(m, i, last);
  return true;
}

bool MentionPatterns::findCategory(std::size_t i) {
  const std::string& a = w(i);
  const std::string b = sameSegment(i, i + 1) ? w(i + 1) : "";
  int category = -1;
  std::size_t last = i;
  if (isAny(a, {"footpath", "footway", "path", "walkway", "steps", "stairs", "staircase", "stairway", "pathway"})) {
    category = 0;
  } else if (a == "living" && b == "street") {
    category = 1, last = i + 1;
  } else if ((a == "service" && b == "road") || isAny(a, {"alley", "alleyway"}) ||
             // "the lane" / "a lane" as the renderer says it; not "Park Lane", "cycle lane", "bus lane".
             (a == "lane" && i > 0 && isAny(w(i - 1), {"the", "a"}) && sameSegment(i - 1, i))) {
    category = 2, last = a == "service" ? i + 1 : i;
  } else if ((isAny(a, {"residential", "small", "little"}) && isAny(b, {"street", "road"})) || (a == "side" && b == "street")) {
    category = 3, last = i + 1;
  } else if ((a == "side" || a == "through") && b == "road") {
    category = 4, last = i + 1;
  } else if (isAny(a, {"main", "big", "busy", "large", "wide"}) && isAny(b, {"road", "street"})) {
    category = 5, last = i + 1;
  } else if (a == "major" && b == "road") {
    category = 6, last = i + 1;
  }
  if (category < 0) return false;
  Mention m = make(MentionKind::kCategory, i, last);
  m.category = static_cast<StreetCategory>(category);
  m.role = roleBefore(i);
  push(m, i, last);
  return true;
}

void MentionPatterns::findAt(std::size_t i) {
  if (findDistance(i) || findCounter(i) || findTurn(i) || findCardinal(i) || findCategory(i)) return;
  const std::string& a = w(i);
  const int segment = tokens_[i].segment;
  if (a == "twice" || (a == "times" && i > 0 && numberAt(i - 1) > 0) || (a == "again" && segmentHas(MentionKind::kTurn, segment))) {
    Mention m = make(MentionKind::kTimes, a == "times" ? i - 1 : i, i);
    m.count = a == "times" ? numberAt(i - 1) : 2;
    if (!segmentHas(MentionKind::kTimes, segment)) push(m, i, i);
    return;
  }
  if ((a == "row" && i > 1 && w(i - 1) == "a" && w(i - 2) == "in") || a == "succession" ||
      (a == "other" && i > 2 && w(i - 2) == "after")) {
    if (segmentHas(MentionKind::kTimes, segment)) return;
    Mention m = make(MentionKind::kTimes, i, i);
    m.count = 2;
    for (std::size_t k = 0; k < tokens_.size(); ++k) {
      if (tokens_[k].segment == segment && numberAt(k) >= 2 && numberAt(k) <= 5) m.count = numberAt(k);
    }
    push(m, i, i);
    return;
  }
  if (a == "straight" && !segmentHas(MentionKind::kStraight, segment)) {
    push(make(MentionKind::kStraight, i, i), i, i);
    return;
  }
  const bool there = a == "there" && i >= 2 && w(i - 2) == "you" && isAny(w(i - 1), {"re", "are"});
  if ((isAny(a, {"destination", "arrive", "arrived", "goal", "target"}) || there ||
       (a == "made" && w(i + 1) == "it")) &&
      !segmentHas(MentionKind::kGoal, segment)) {
    push(make(MentionKind::kGoal, i, i), i, i);
  }
}

}  // namespace hnav::directions::text
