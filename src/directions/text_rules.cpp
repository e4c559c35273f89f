// The text-rule check (text_rules.hpp): reads the rendered sentences, compares them with the instructions and
// the map, and counts what breaks a rule.

#include "hnav/directions/text_rules.hpp"

#include "directions/render_goal.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>

namespace hnav::directions {
namespace {

// Every "<number> m" and "<number>[.<digit>] km" said in a sentence, in metres; `metres_from_1km` counts the
// distances of 1,000 m or more said in metres ("about 1200 m": people say "about 1.2 km").
std::vector<int> distancesSaid(const std::string& s, int* metres_from_1km = nullptr) {
  std::vector<int> out;
  for (std::size_t k = 0; k < s.size(); ++k) {
    if (!std::isdigit(static_cast<unsigned char>(s[k])) || (k > 0 && std::isalnum(static_cast<unsigned char>(s[k - 1])))) {
      continue;
    }
    std::size_t e = k;
    int value = 0;
    while (e < s.size() && std::isdigit(static_cast<unsigned char>(s[e]))) value = value * 10 + (s[e++] - '0');
    int tenths = -1;  // "1.2 km": the digit after the point
    if (e + 1 < s.size() && s[e] == '.' && std::isdigit(static_cast<unsigned char>(s[e + 1]))) {
      tenths = s[e + 1] - '0';
      if (s.compare(e + 2, 3, " km") == 0) e += 2;
    }
    auto unitEnds = [&](std::size_t u) { return u == s.size() || !std::isalpha(static_cast<unsigned char>(s[u])); };
    if (s.compare(e, 2, " m") == 0 && unitEnds(e + 2)) {
      out.push_back(value);
      if (metres_from_1km != nullptr && value >= 1000) ++*metres_from_1km;
    } else if (s.compare(e, 3, " km") == 0 && unitEnds(e + 3)) {
      out.push_back(value * 1000 + std::max(tenths, 0) * 100);
    }
    k = e;
  }
  return out;
}

bool says(const std::string& s, const char* phrase) { return s.find(phrase) != std::string::npos; }

// Street names a sentence says (those of the streets any instruction of the description refers to), each as often
// as it is said; a name inside a longer street or landmark name said there ("Uffhauser Straße" in "Ausfahrt
// Uffhauser Straße", "Rascasse" in "La Rascasse") is not counted.
std::map<std::string, int> streetsSaid(const WalkingMap& map, const std::vector<int>& streets, std::string s) {
  std::vector<std::pair<std::string, bool>> names;  // name, a street's
  for (const int street : streets) {
    if (!map.streets()[street].name.empty()) names.emplace_back(map.streets()[street].name, true);
  }
  for (const Landmark& l : map.landmarks()) {
    if (!l.name.empty() && s.find(l.name) != std::string::npos) names.emplace_back(l.name, false);
  }
  std::stable_sort(names.begin(), names.end(), [](const auto& a, const auto& b) { return a.first.size() > b.first.size(); });
  std::map<std::string, int> out;
  for (const auto& [name, street] : names) {
    for (std::size_t p = s.find(name); p != std::string::npos; p = s.find(name, p + name.size())) {
      if (street) ++out[name];
      s.replace(p, name.size(), std::string(name.size(), '\x01'));
    }
  }
  return out;
}

}  // namespace

std::vector<std::string> sentenceOpenings(const std::string& text) {
  std::vector<std::string> out;
  auto wordAt = [&](std::size_t p) {
    std::string w;
    for (; p < text.size() && std::isalpha(static_cast<unsigned char>(text[p])); ++p) {
      w += static_cast<char>(std::tolower(static_cast<unsigned char>(text[p])));
    }
    return w;
  };
  std::size_t start = 0;
  while (start < text.size() && text[start] == ' ') ++start;
  if (start < text.size()) out.push_back(wordAt(start));
  for (std::size_t p = text.find(". "); p != std::string::npos; p = text.find(". ", p + 1)) {
    if (p + 2 >= text.size() || !std::isupper(static_cast<unsigned char>(text[p + 2]))) continue;
    std::size_t b = p;  // the word before the full stop
    while (b > 0 && text[b - 1] != ' ') --b;
    const std::string before = text.substr(b, p - b);
    if (before.empty() || std::isdigit(static_cast<unsigned char>(before.back()))) continue;
    if (before.size() <= 3 && std::isupper(static_cast<unsigned char>(before.front()))) continue;
    out.push_back(wordAt(p + 2));
  }
  return out;
}

int TextRuleViolations::total() const {
  int n = 0;
  for (const auto& [rule, count] : counts) n += count;
  return n;
}

void TextRuleViolations::add(const TextRuleViolations& other) {
  for (const auto& [rule, count] : other.counts) counts[rule] += count;
  for (const auto& [rule, text] : other.examples) examples.emplace(rule, text);
}

nlohmann::json TextRuleViolations::toJson() const { return {{"counts", counts}, {"examples", examples}}; }

TextRuleViolations checkTextRules(const WalkingMap& map, const InstructionMdp& mdp, const Description& description,
                                  double goal_landmark_m, double goal_distance_m) {
  TextRuleViolations v;
  auto flag = [&](const char* rule, const std::string& sentence) {
    ++v.counts[rule];
    v.examples.emplace(rule, sentence);
  };
  const Route& route = mdp.route();
  const auto& sentences = description.sentences;
  const auto& ins = description.instructions;
  std::vector<int> streets;
  for (const Instruction& in : ins) {
    for (const int s : {in.out_street, in.along_street, in.start_street, in.anchor_street, in.start_cue_street}) {
      if (s >= 0) streets.push_back(s);
    }
  }
  for (const DecisionPoint& d : route.points) {
    for (const int s : {d.street_in, d.street_out}) {
      if (s >= 0) streets.push_back(s);
    }
  }
  std::sort(streets.begin(), streets.end());
  streets.erase(std::unique(streets.begin(), streets.end()), streets.end());
  std::map<std::string, int> before;
  std::string opening_before;  // the first word of the sentence before
  for (std::size_t k = 0; k < sentences.size() && k < ins.size(); ++k) {
    const std::string& s = sentences[k];
    const Instruction& in = ins[k];
    const std::vector<std::string> openings = sentenceOpenings(s);
    for (std::size_t o = 0; o < openings.size(); ++o) {
      const std::string& previous = o == 0 ? opening_before : openings[o - 1];
      if (!previous.empty() && previous == openings[o]) {
        flag("two sentences in a row open with the same word", k > 0 && o == 0 ? sentences[k - 1] + " / " + s : s);
        break;
      }
    }
    if (!openings.empty()) opening_before = openings.back();
    // The outermost way is "the leftmost way", not "the first way from the left".
    if (says(s, "first way") || says(s, "first of the paths") || says(s, "counting from")) {
      flag("a way counted as the first from a side", s);
    }
    // "Go straight on at the next intersection. Carry straight on at the next junction.": the second straight-on
    // at the next junction refers back to the first ("… go straight on again"), unless it says more (the street
    // it goes on into).
    auto straightAtNext = [](const Instruction& x) {
      return x.anchor == Anchor::kNext && x.turn == TurnDirection::kStraight && x.ordinal == 0 &&
             x.turn_frame == TurnFrame::kEgocentric;
    };
    if (k > 0 && straightAtNext(in) && straightAtNext(ins[k - 1]) && !in.name_out && !in.category_out &&
        !says(s, " again") && !says(s, " too") && !says(s, " as well")) {
      flag("straight on at the next junction twice in a row", sentences[k - 1] + " / " + s);
    }
    // "Keep to X. Go straight on at the next junction. At the junction after that, go straight on again.": two
    // straight-ons in a row along one street, where one instruction of the MDP says both.
    if (k > 0 && isStraightOn(mdp, in) && isStraightOn(mdp, ins[k - 1])) {
      const int a = ins[k - 1].along_street, b = in.along_street;
      if (a >= 0 && b >= 0 && !map.streets()[a].name.empty() && map.streets()[a].name == map.streets()[b].name) {
        const auto [begin, end] = mdp.actionsFrom(ins[k - 1].from);
        bool covered = false;
        for (int c = begin; c < end && !covered; ++c) covered = coversStraightRun(ins[k - 1], in, mdp.actions()[c].instruction);
        if (covered) flag("straight-on run along one street said in steps", sentences[k - 1] + " / " + s);
      }
    }
    // "turn left and right after that right": a double turn must not read as one turn to each side.
    if (says(s, "left and right") || says(s, "right and left")) flag("a double turn reads 'left and right'", s);
    int in_metres = 0;
    for (const int m : distancesSaid(s, &in_metres)) {
      if (m < 300 ? m % 50 != 0 || m == 0 : m % 100 != 0) flag("distance not rounded", s);
    }
    if (in_metres > 0) flag("1,000 m or more said in metres", s);
    const double stretch = route.points[in.to].along_m - route.points[in.from].along_m;
    if ((says(s, "a little") || says(s, "a bit further") || says(s, "just ahead")) && stretch >= 100.0) {
      flag("'a little' for 100 m or more", s);
    }
    // Crossing a street and going onto it are two different things: one sentence must not say both.
    if ((says(s, "cross ") || says(s, "Cross ") || says(s, " over ")) && (says(s, "onto it") || says(s, "into it"))) {
      flag("crosses the street it goes onto", s);
    }
    // A cardinal direction for the start only; later the turn is told relative to the walker.
    if (k > 0 && in.turn_frame == TurnFrame::kCardinal) flag("cardinal turn after the start", s);
    // One count per sentence: not the junctions (or turns) and the ways at the last one.
    const bool counted = in.anchor == Anchor::kCounter || in.anchor == Anchor::kSideCounter || in.anchor == Anchor::kTimes;
    if (counted && in.ordinal != 0) flag("a count and a way count in one sentence", s);
    // A paragraph ending in ", then" goes on in the next one (a straight-on folded into its turn): one sentence.
    const std::string joined = s.ends_with(", then") && k + 1 < sentences.size() ? s + " " + sentences[k + 1] : s;
    for (int c = 0; c < kNumStreetCategories; ++c) {
      const std::string phrase(streetCategoryPhrase(static_cast<StreetCategory>(c)));
      const std::size_t first = joined.find(phrase);
      if (first != std::string::npos && joined.find(phrase, first + phrase.size()) != std::string::npos) {
        flag("street category said twice in one sentence", joined);
        break;
      }
    }
    const std::map<std::string, int> now = streetsSaid(map, streets, s);
    for (const auto& [name, times] : now) {
      if (times > 1) {
        flag("street named twice in one sentence", s);
        break;
      }
    }
    for (const auto& [name, times] : now) {
      if (before.count(name) > 0) {
        flag("street named in consecutive sentences", sentences[k - 1] + " / " + s);  // both, to see the name
        break;
      }
    }
    before = now;
  }
  // The closing sentence names the goal (a landmark within goal_landmark_m) or places it (a side, a distance).
  if (!sentences.empty()) {
    const std::string& last = sentences.back();
    bool placed = says(last, " left") || says(last, " right") || !distancesSaid(last).empty() ||
                  says(last, "just ahead") || says(last, "a little") || says(last, "a bit further");
    for (const Landmark& l : map.landmarks()) {
      if ((l.position - route.goal).norm() <= goal_landmark_m && says(last, l.name.c_str())) placed = true;
    }
    if (!placed) flag("closing sentence neither names nor places the goal", last);
    // Not only "just ahead": a goal goal_distance_m or more on is placed by its distance, and a goal off the street
    // by its side, unless a landmark names it (the closing's own anchor, or one within goal_landmark_m).
    if (!ins.empty() && ins.back().to + 1 == static_cast<int>(route.points.size())) {
      const Instruction& close = ins.back();
      bool named = close.anchor_landmark >= 0 && (close.anchor == Anchor::kLandmark || close.anchor == Anchor::kDestination);
      for (const Landmark& l : map.landmarks()) {
        if ((l.position - route.goal).norm() <= goal_landmark_m && says(last, l.name.c_str())) named = true;
      }
      const double stretch = route.points[close.to].along_m - route.points[close.from].along_m;
      if (!named && stretch >= goal_distance_m && distancesSaid(last).empty()) {
        flag("closing says no distance to a goal that far on", last);
      }
      if (!named && goalSideOfStreet(map, route) != 0 && !says(last, " left") && !says(last, " right")) {
        flag("closing says no side of a goal off the street", last);
      }
    }
    const std::size_t first = last.find("destination");
    if (first != std::string::npos && last.find("destination", first + 1) != std::string::npos) {
      flag("the destination said twice at the close", last);
    }
  }
  // A cardinal start only where no start by a landmark or street was on offer (by any first instruction).
  if (!ins.empty() && ins.front().start_frame == StartFrame::kCardinal) {
    bool landmark = false, street = false;
    const auto [begin, end] = mdp.actionsFrom(0);
    for (int a = begin; a < end; ++a) {
      const StartFrame f = mdp.actions()[a].instruction.start_frame;
      landmark = landmark || f == StartFrame::kLandmark;
      street = street || f == StartFrame::kStreet;
    }
    // The street is given where the first or second sentence names the street the route starts on ("Start on X,
    // heading north." or "Head north. Follow X."): the cardinal direction then only says which way along it.
    const int on = route.points[0].street_out;
    bool street_said = false;
    for (std::size_t k = 0; k < sentences.size() && k < 2 && on >= 0 && !map.streets()[on].name.empty(); ++k) {
      street_said = street_said || says(sentences[k], map.streets()[on].name.c_str());
    }
    if (landmark) flag("cardinal start with a landmark start on offer", sentences.front());
    if (street && !landmark && !street_said) flag("cardinal start with a street start on offer", sentences.front());
  }
  // A compass start only where no start a stranger sets off by without one exists (startCue: the start street
  // towards the next named street ahead, a landmark ahead, beside or behind).
  if (!ins.empty() && !sentences.empty() && startCue(map, route, ins, mdp.options().recipient)) {
    flag("cardinal start where a street/landmark cue existed", sentences.front());
  }
  return v;
}

}  // namespace hnav::directions
