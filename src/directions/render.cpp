// Sentence templates for instructions (ch. 2.5: "multiple templates for each instruction type … selected by random
// shuffling to avoid repeating the same instruction template"). Placeholders: {turn} the turn phrase (with "onto
// …" when the street is named), {L} a landmark, {S} a street, {C} a street category, {d} a distance, {nth} an
// ordinal, {n} a count, {side} left/right, {dir} a cardinal direction.

#include <algorithm>
#include <cctype>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "directions/render_fold.hpp"
#include "directions/render_goal.hpp"
#include "directions/render_templates.hpp"
#include "directions/route_analysis.hpp"
#include "hnav/directions/describe.hpp"
#include "hnav/directions/recipient.hpp"
#include "hnav/directions/text_rules.hpp"

namespace hnav::directions {
namespace {

// The template table (render_templates.cpp), by id.
const std::span<const SentenceTemplate> kTemplates = sentenceTemplates();

// A turn at the next junction less than this far on (metres) is said as following at once ("Shortly after, …").
constexpr double kShortNextM = 30.0;

// Draws of one paragraph's templates tried for sentence openings that differ from the one before.
constexpr int kOpeningDraws = 12;

// Pairs of consecutive sentences with the same opening word: `before` (the sentence before, or empty) and then
// `openings`.
int repeatedOpenings(const std::string& before, const std::vector<std::string>& openings) {
  int n = 0;
  for (std::size_t k = 0; k < openings.size(); ++k) {
    const std::string& previous = k == 0 ? before : openings[k - 1];
    if (!previous.empty() && openings[k] == previous) ++n;
  }
  return n;
}

std::string ordinal(int n) {
  static const char* const k[] = {"zeroth", "first", "second", "third", "fourth", "fifth", "sixth",
                                  "seventh", "eighth", "ninth"};
  return n >= 0 && n < 10 ? k[n] : std::to_string(n) + "th";
}

std::string capitalize(std::string s) {
  if (!s.empty()) s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
  return s;
}

void replaceAll(std::string& s, const std::string& from, const std::string& to) {
  for (std::size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size())) s.replace(p, from.size(), to);
}

class Renderer {
 public:
  Renderer(const WalkingMap& map, const Route& route, std::uint64_t seed, const RecipientOptions& recipient)
      : map_(map), route_(route), recipient_(recipient), rng_(seed) {
    for (int t = 0; t < static_cast<int>(kTemplates.size()); ++t) by_key_[kTemplates[t].key].push_back(t);
  }

  // A template of `key`, never the one this key used last; with `street_first`, only those naming the street
  // before the turn phrase (so that "it" can refer back to it).
  // With `turn_last`, only those ending in the turn phrase after a comma or "and" (a double turn is said last,
  // with no "then" before it).
  int pick(const std::string& key, std::vector<int>& used, bool street_first = false, bool turn_last = false) {
    std::vector<int> options = by_key_.at(key);
    if (turn_last) {
      std::vector<int> last = options;
      std::erase_if(last, [](int t) {
        const std::string_view text = kTemplates[t].text;
        return !(text.ends_with(", {turn}.") || text.ends_with(" and {turn}.")) || text.ends_with("then {turn}.");
      });
      if (!last.empty()) options = last;
    }
    if (street_first) {
      std::vector<int> first = options;
      std::erase_if(first, [](int t) {
        const std::string_view text = kTemplates[t].text;
        const std::size_t turn = std::min(text.find("{turn}"), text.find("{Turn}"));
        return text.find("{S}") > turn || text.find(" it") != std::string_view::npos;
      });
      if (!first.empty()) options = first;
    }
    const auto last = last_.find(key);
    std::vector<int> fresh;
    for (const int t : options) {
      if (last == last_.end() || t != last->second) fresh.push_back(t);
    }
    std::vector<int> pool = fresh.empty() ? options : fresh;
    if (!avoid_opening_.empty()) {
      // Not a template opening with the word the sentence before opens with (placeholders are not words).
      std::vector<int> other = pool;
      std::erase_if(other, [&](int t) {
        const std::vector<std::string> opening = sentenceOpenings(kTemplates[t].text);
        return !opening.empty() && opening.front() == avoid_opening_;
      });
      if (!other.empty()) pool = std::move(other);
    }
    const int t = pool[std::uniform_int_distribution<std::size_t>(0, pool.size() - 1)(rng_)];
    last_[key] = t;
    used.push_back(t);
    return t;
  }

  std::string fill(int t, const Instruction& in, const std::string& turn) const {
    std::string s = kTemplates[t].text;
    const bool left = isLeft(in.turn);
    replaceAll(s, "{Turn}", capitalize(turn));
    replaceAll(s, "{turn}", turn);
    replaceAll(s, "{side}", left ? "left" : "right");
    replaceAll(s, "{nth}", ordinal(in.counter));
    replaceAll(s, "{n}", in.counter == 2 ? "two" : in.counter == 3 ? "three" : std::to_string(in.counter));
    replaceAll(s, "{d}", spokenDistance(in.metric_m));
    if (in.anchor_street >= 0) replaceAll(s, "{S}", map_.streets()[in.anchor_street].name);
    if (in.anchor == Anchor::kCrossCategory) replaceAll(s, "{C}", std::string(streetCategoryPhrase(in.anchor_category)));
    if (in.anchor_landmark >= 0) replaceAll(s, "{L}", landmarkPhrase(map_.landmarks()[in.anchor_landmark]));
    if (in.turn_frame == TurnFrame::kCardinal) replaceAll(s, "{dir}", std::string(cardinalName(in.cardinal)));
    return s;
  }

  std::string simple(const std::string& key, const std::string& placeholder, const std::string& value,
                     std::vector<int>& used, const std::string& placeholder2 = "", const std::string& value2 = "") {
    std::string s = kTemplates[pick(key, used)].text;
    replaceAll(s, placeholder, value);
    if (!placeholder2.empty()) replaceAll(s, placeholder2, value2);
    return capitalize(s);
  }

  // The parts said before the anchor: the start, a heading landmark, "follow <street>", "follow the path" and a
  // passing landmark; `next` (or null) is the instruction after this one.
  std::vector<std::string> leadParts(const Instruction& in, const Instruction* next, std::vector<int>& used) {
    std::vector<std::string> parts;
    if (in.start_frame == StartFrame::kCardinal) {
      const std::string dir(cardinalName(in.start_cardinal));
      const int on = startStreetToName(in, next);
      parts.push_back(on < 0 ? simple("start_cardinal", "{dir}", dir, used)
                             : simple("start_cardinal_street", "{dir}", dir, used, "{S}", map_.streets()[on].name));
    } else if (in.start_frame == StartFrame::kLandmark) {
      const std::string l = landmarkPhrase(map_.landmarks()[in.start_landmark]);
      if (in.start_side == StartSide::kLeft || in.start_side == StartSide::kRight) {
        parts.push_back(simple("start_beside", "{L}", l, used, "{side}", in.start_side == StartSide::kLeft ? "left" : "right"));
      } else if (in.start_side == StartSide::kAheadLeft || in.start_side == StartSide::kAheadRight) {
        parts.push_back(simple("start_ahead_side", "{L}", l, used, "{side}", in.start_side == StartSide::kAheadLeft ? "left" : "right"));
      } else if (in.start_side == StartSide::kBehindLeft || in.start_side == StartSide::kBehindRight) {
        parts.push_back(simple("start_behind_side", "{L}", l, used, "{side}", in.start_side == StartSide::kBehindLeft ? "left" : "right"));
      } else {
        parts.push_back(simple(in.start_side == StartSide::kBehind ? "start_away" : "start_landmark", "{L}", l, used));
      }
    } else if (in.start_frame == StartFrame::kStreet && in.start_cue_street >= 0) {
      const std::string x = map_.streets()[in.start_cue_street].name;
      const bool end = in.start_cue == StartCue::kStreetEnd;  // "… towards X, at the end of the street"
      const bool away = in.start_side == StartSide::kBehind;   // "… away from X"
      const char* lone = away ? "start_away_street" : end ? "start_towards_end" : "start_towards_street";
      const char* along = away ? "start_along_away" : end ? "start_along_to_end" : "start_along_towards";
      parts.push_back(in.start_street < 0 ? simple(lone, "{X}", x, used)
                                          : simple(along, "{S}", map_.streets()[in.start_street].name, used, "{X}", x));
    } else if (in.start_frame == StartFrame::kStreet) {
      parts.push_back(simple("start_street", "{S}", map_.streets()[in.start_street].name, used));
    }
    if (in.heading_landmark >= 0) {
      parts.push_back(simple("heading", "{L}", landmarkPhrase(map_.landmarks()[in.heading_landmark]), used));
    }
    if (in.name_along && in.along_street >= 0) {
      // "Stay on X" only where the text has put the walker on X; else "Follow X".
      const std::string& x = map_.streets()[in.along_street].name;
      parts.push_back(simple(x == on_named_ ? "along" : "along_new", "{S}", x, used));
    }
    if (in.follow_path) parts.push_back(capitalize(kTemplates[pick("path", used)].text));
    if (in.passing_landmark >= 0) {
      parts.push_back(simple("passing", "{L}", landmarkPhrase(map_.landmarks()[in.passing_landmark]), used, "{side}",
                             in.passing_side > 0 ? "left" : "right"));
    }
    return parts;
  }

  // How a sentence refers to the street it turns into.
  struct Naming {
    bool stays = false;             // the street turned into is the one walked on: "staying on"
    bool anchor_names_out = false;  // the anchor names it already: "… onto it"
    bool along_names_out = false;   // the sentence (or the one before) walks it by name: "… to stay on it"
    std::string into_word, onto_word;
  };

  bool sameName(int a, int b) const { return a >= 0 && b >= 0 && map_.streets()[a].name == map_.streets()[b].name; }

  Naming naming(const Instruction& in, const Instruction* previous, bool to_goal) const {
    Naming n;
    n.stays = !to_goal && in.name_out && in.out_street >= 0 && in.out_street == route_.points[in.to].street_in;
    n.into_word = n.stays ? ", staying on " : ", into ";
    n.onto_word = n.stays ? ", staying on " : ", onto ";
    // A landmark anchor may carry the street's name too (a stop called "Boulevard des Moulins").
    const bool landmark_names_out = (in.anchor == Anchor::kLandmark || in.anchor == Anchor::kDestination) &&
                                    in.anchor_landmark >= 0 && in.out_street >= 0 &&
                                    map_.landmarks()[in.anchor_landmark].name == map_.streets()[in.out_street].name;
    n.anchor_names_out = !to_goal && !n.stays && in.name_out && in.out_street >= 0 &&
                         (((in.anchor == Anchor::kCrossStreet || in.anchor == Anchor::kDestination) &&
                           sameName(in.anchor_street, in.out_street)) ||
                          landmark_names_out);
    // Staying on the street this sentence follows by name already: "… left, to stay on it".
    // Or the sentence before ended turning onto it and this one names no other street first: "… into Oak Street. /
    // At the next corner, bear left to stay on it."
    const bool previous_names_out = previous != nullptr && !in.name_along &&
                                    (previous->name_out || (previous->anchor == Anchor::kCrossStreet &&
                                                            sameName(previous->anchor_street, in.out_street))) &&
                                    in.start_frame != StartFrame::kStreet && in.anchor != Anchor::kCrossStreet &&
                                    in.anchor != Anchor::kDestination && sameName(previous->out_street, in.out_street);
    // Or the sentence starts on it by name ("Your walk begins on X. At the statue, turn right to stay on it.").
    const bool start_names_out = in.start_frame == StartFrame::kStreet && sameName(in.start_street, in.out_street);
    n.along_names_out = !to_goal && n.stays && in.name_out &&
                        ((in.name_along && sameName(in.along_street, in.out_street)) || previous_names_out ||
                         start_names_out);
    return n;
  }

  // A double turn's phrase without its "at once" words ("keep right, and just after that left" → "keep right and
  // then left"), for a sentence whose opening says it follows at once already.
  static void dropSecondAtOnce(std::string& turn) {
    for (const char* at_once : {" and then immediately ", ", then straight away ", ", and just after that ",
                                ", and straight after that "}) {
      replaceAll(turn, at_once, " and then ");
    }
    replaceAll(turn, " straight away", "");
  }

  // The turn phrase with the street or category turned into ("turn left into Oak Street", "bear right and then
  // immediately left"); not said towards the goal.
  std::string turnPhrase(const Instruction& in, const Naming& n, std::vector<int>& used) {
    std::string key = in.turn_frame == TurnFrame::kCardinal ? "turn_cardinal"
                      : in.turn_frame == TurnFrame::kCounter ? "turn_counter"
                                                             : "turn_" + std::string(turnDirectionName(in.turn));
    if (in.side_pick != 0) key = in.side_pick > 0 ? "turn_sharpest" : "turn_gentlest";
    if (in.ordinal != 0) {
      key = in.ways_side_by_side ? "turn_side_by_side" : "turn_ordinal";
      if (std::abs(in.ordinal) == 1) key += "_first";  // "the leftmost way", not "the first way from the left"
    }
    std::string turn = kTemplates[pick(key, used)].text;
    replaceAll(turn, "{dir}", std::string(cardinalName(in.cardinal)));
    replaceAll(turn, "{nth}", std::string(ordinal(std::abs(in.ordinal))));
    replaceAll(turn, "{side}", in.ordinal != 0 ? (in.ordinal > 0 ? "left" : "right") : isLeft(in.turn) ? "left" : "right");
    if (in.isDoubleTurn()) {
      std::string both = kTemplates[pick("double_turn", used)].text;
      replaceAll(both, "{first}", turn);
      replaceAll(both, "{second}", kTemplates[pick("then_" + std::string(turnDirectionName(in.then_turn)), used)].text);
      // "… and at once left again" only for a second turn to the same side.
      if (isLeft(in.then_turn) != isLeft(in.turn)) replaceAll(both, " again", "");
      turn = both;
    }
    if (n.anchor_names_out || n.along_names_out) {
      turn += " " + std::string(kTemplates[pick(n.anchor_names_out ? "onto_it" : "stay_on_it", used)].text);
    } else if (in.name_out && in.out_street >= 0) {
      // Staying on a street the text has not put the walker on: "to follow X", not "to stay on X".
      const bool named_on = map_.streets()[in.out_street].name == on_named_;
      std::string onto =
          kTemplates[pick(n.stays ? (named_on ? "stay_on_street" : "follow_street") : "onto_street", used)].text;
      replaceAll(onto, "{S}", map_.streets()[in.out_street].name);
      turn += " " + onto;
    } else if (in.category_out) {
      std::string onto = kTemplates[pick("onto_category", used)].text;
      // One goes onto a path, not into it ("turn left into the footpath").
      if (in.out_category == StreetCategory::kFootway && onto.starts_with("into ")) onto.replace(0, 4, "onto");
      replaceAll(onto, "{C}", std::string(streetCategoryPhrase(in.out_category)));
      turn += " " + onto;
    }
    return turn;
  }

  // The template pool of the sentence's anchor; `straight_said`: straight on, said as such (not a cardinal frame).
  // `after_previous`: the sentence follows another instruction's, right after its anchor (no lead part between);
  // `after_straight`: the instruction before went straight on at the next junction.
  std::string anchorKey(const Instruction& in, const Naming& n, bool to_goal, bool straight, bool straight_said,
                        bool after_previous, bool after_straight) {
    switch (in.anchor) {
      case Anchor::kNext:
        if (straight && in.turn_frame == TurnFrame::kEgocentric) {
          // Straight on at the junction after one just crossed straight on: "… go straight on again".
          return after_straight && !in.name_out && !in.category_out ? "next_straight_again" : "next_straight";
        }
        // A turn at a junction a few metres after the previous one: "Shortly after, turn left."
        return after_previous && stretchTo(in, in.anchorPoint()) < kShortNextM ? "next_short" : "next";
      case Anchor::kCounter: return straight && in.turn_frame == TurnFrame::kEgocentric ? "counter_straight" : "counter";
      case Anchor::kSideCounter: return in.counter == 1 ? "side_counter_first" : "side_counter";
      case Anchor::kLandmark: return to_goal ? "goal_landmark" : straight_said ? "landmark_straight" : "landmark";
      case Anchor::kMetric:
        if (to_goal) return goalSideOfStreet(map_, route_) != 0 ? "goal_metric_side" : "goal_metric";
        return straight_said ? "metric_straight" : "metric";
      case Anchor::kCrossStreet:
        // Straight on along the street the anchor names: into it, not across it (said or not as "onto").
        return !straight_said                                ? "cross_street"
               : n.anchor_names_out                          ? "straight_into_street"
               : sameName(in.anchor_street, in.out_street)   ? "straight_along_street"
                                                             : "cross_street_straight";
      case Anchor::kCrossCategory: return straight_said ? "cross_category_straight" : "cross_category";
      case Anchor::kGoal: return goalClosingPool(map_, route_, in, recipient_.goal_distance_m);
      case Anchor::kTimes: return in.counter == 2 && std::uniform_int_distribution<int>(0, 2)(rng_) == 0 ? "times_two" : "times";
      case Anchor::kDestination:
        return in.anchor_street >= 0 ? "destination_street" : to_goal ? "destination_goal" : "destination";
    }
    return "next";
  }

  // One instruction's sentence; `next` (or null) is the instruction after it, whose names this one does not repeat,
  // `previous` (or null) the one before it.
  std::string render(const Instruction& in, const Instruction* previous, const Instruction* next, bool to_goal,
                     std::vector<int>& used) {
    std::vector<std::string> parts = leadParts(in, next, used);
    const Naming n = naming(in, previous, to_goal);
    const bool straight = in.turn == TurnDirection::kStraight && in.ordinal == 0;
    std::string turn = to_goal ? std::string() : turnPhrase(in, n, used);
    // A cardinal frame is said even where the route goes on straight ("At the church, head south.").
    const bool straight_said = straight && in.turn_frame != TurnFrame::kCardinal;
    const bool after_previous = previous != nullptr && parts.empty();
    const bool after_straight = previous != nullptr && previous->anchor == Anchor::kNext &&
                                previous->turn == TurnDirection::kStraight && previous->ordinal == 0 &&
                                previous->turn_frame == TurnFrame::kEgocentric;
    const std::string key = anchorKey(in, n, to_goal, straight, straight_said, after_previous, after_straight);
    // "Just after that, keep right, and just after that left.": one "at once" per sentence; the opening says it.
    if (key == "next_short" && in.isDoubleTurn()) dropSecondAtOnce(turn);
    // Straight on through n intersections: the route goes straight at all n, the n-th included.
    Instruction slots = in;
    if (to_goal && (in.anchor == Anchor::kGoal || key == "goal_metric_side")) {
      slots = goalClosingSlots(map_, route_, in);
      if (key == "goal_metric_side") slots.metric_m = in.metric_m;  // the metric action's own distance, its side
    }
    std::string core = capitalize(fill(pick(key, used, n.anchor_names_out, in.isDoubleTurn()), slots, turn));
    // Side-street counts name no turn phrase: the street turned into follows ("…, into Oak Street.").
    if (in.anchor == Anchor::kSideCounter && (in.name_out || in.category_out)) {
      core.pop_back();
      core += in.name_out && in.out_street >= 0 ? n.into_word + map_.streets()[in.out_street].name + "."
                : (in.out_category == StreetCategory::kFootway ? ", onto the " : ", into the ") +
                      std::string(streetCategoryPhrase(in.out_category)) + ".";
    }
    if (straight_said && !to_goal && (in.name_out || in.category_out) &&
        (key == "next_straight" || key == "counter_straight" || key.ends_with("_straight"))) {
      core.pop_back();  // drop the full stop: ", staying on …"
      core += n.anchor_names_out                    ? ", onto it."
              : n.along_names_out                   ? ", staying on it."
              : in.name_out && in.out_street >= 0 ? n.onto_word + map_.streets()[in.out_street].name + "."
                                                : ", onto the " + std::string(streetCategoryPhrase(in.out_category)) + ".";
    }
    parts.push_back(core);
    std::string text;
    for (const std::string& p : parts) text += (text.empty() ? "" : " ") + p;
    return text;
  }

  // The closing sentence for a goal no landmark marks yet: the landmark or named building within the recipient's
  // goal distance, if any ("Your destination is by the town hall.").
  std::string goalName(const Instruction& last, const Instruction* before, std::vector<int>& used) {
    const int l = goalNamingLandmark(map_, route_, last, before, recipient_.goal_landmark_m);
    return l < 0 ? "" : simple("goal_named", "{L}", landmarkPhrase(map_.landmarks()[l]), used);
  }

  // The template each pool used last (a paragraph drawn again starts from the same).
  std::map<std::string, int> lastPicks() const { return last_; }
  void setLastPicks(std::map<std::string, int> picks) { last_ = std::move(picks); }
  // Templates opening with `word` (lower case; empty: none) are left out where their pool has others.
  void avoidOpening(std::string word) { avoid_opening_ = std::move(word); }

  // After the sentence of `in` (`next`: the instruction after it, or null): the name of the street the text has
  // put the walker on by then ("Start on X", "Follow X", "… onto X", "At X, turn left" into X), kept while the
  // route goes on along a street of that name, else none.
  void afterInstruction(const Instruction& in, const Instruction* next) {
    std::string name = on_named_;
    if (in.start_frame == StartFrame::kStreet && in.start_street >= 0) name = map_.streets()[in.start_street].name;
    if (in.start_frame == StartFrame::kCardinal) {
      const int on = startStreetToName(in, next);
      if (on >= 0) name = map_.streets()[on].name;
    }
    if (in.name_along && in.along_street >= 0) name = map_.streets()[in.along_street].name;
    const int after = route_.points[in.to].street_out;
    if (in.name_out && in.out_street >= 0) {
      name = map_.streets()[in.out_street].name;
    } else if (in.anchor == Anchor::kCrossStreet && sameName(in.anchor_street, in.out_street)) {
      name = map_.streets()[in.out_street].name;
    } else if (after < 0 || map_.streets()[after].name != name) {
      name.clear();
    }
    on_named_ = name;
  }

 private:
  // The named street the route starts on, for a cardinal start to name, or -1: none, or this or the next
  // instruction names a street of that name anyway (no name twice in a sentence or in consecutive ones).
  int startStreetToName(const Instruction& in, const Instruction* next) const {
    const int on = route_.points[0].street_out;
    if (on < 0 || map_.streets()[on].name.empty()) return -1;
    const std::string& name = map_.streets()[on].name;
    auto same = [&](bool said, int street) { return said && street >= 0 && map_.streets()[street].name == name; };
    for (const Instruction* i : {&in, next}) {
      if (i == nullptr) continue;
      if (same(i->name_along, i->along_street) || same(i->name_out, i->out_street) || same(true, i->anchor_street)) return -1;
    }
    return on;
  }
  // Metres walked from the instruction's start to decision point `point`.
  double stretchTo(const Instruction& in, int point) const {
    return route_.points[point].along_m - route_.points[in.from].along_m;
  }
  const WalkingMap& map_;
  const Route& route_;
  const RecipientOptions& recipient_;  // its goal distances place and name the goal
  std::mt19937_64 rng_;
  std::map<std::string, std::vector<int>> by_key_;
  std::map<std::string, int> last_;
  std::string avoid_opening_;
  std::string on_named_;  // the street the text has put the walker on (afterInstruction), or empty
};

}  // namespace

int templateCount() { return static_cast<int>(kTemplates.size()); }

void renderDescription(const WalkingMap& map, const Route& route, Description& description, std::uint64_t seed,
                       const RecipientOptions& recipient) {
  Renderer renderer(map, route, seed, recipient);
  description.sentences.clear();
  description.templates.clear();
  const int goal = static_cast<int>(route.points.size()) - 1;
  const auto& ins = description.instructions;
  std::string previous_opening;  // the first word of the sentence before
  for (std::size_t k = 0; k < ins.size(); ++k) {
    const Instruction& in = ins[k];
    // Drawn again (other templates) while two sentences in a row would open with the same word ("Turn right at
    // the next corner. Turn left at …"); the draw with the fewest such pairs is kept.
    std::string best_text;
    std::vector<int> best_used;
    std::map<std::string, int> best_picks;
    int best_clashes = -1;
    const std::map<std::string, int> picks = renderer.lastPicks();
    for (int attempt = 0; attempt < kOpeningDraws && best_clashes != 0; ++attempt) {
      renderer.setLastPicks(picks);
      renderer.avoidOpening(previous_opening);
      std::vector<int> used;
      std::string text = renderer.render(in, k > 0 ? &ins[k - 1] : nullptr, k + 1 < ins.size() ? &ins[k + 1] : nullptr,
                                         in.to == goal, used);
      if (in.to == goal) {
        const std::string name = renderer.goalName(in, k > 0 ? &ins[k - 1] : nullptr, used);
        if (!name.empty()) text += " " + name;
      }
      const int clashes = repeatedOpenings(previous_opening, sentenceOpenings(text));
      if (best_clashes < 0 || clashes < best_clashes) {
        best_text = std::move(text), best_used = std::move(used), best_picks = renderer.lastPicks();
        best_clashes = clashes;
      }
    }
    renderer.setLastPicks(best_picks);
    renderer.afterInstruction(in, k + 1 < ins.size() ? &ins[k + 1] : nullptr);
    const std::vector<std::string> openings = sentenceOpenings(best_text);
    previous_opening = openings.empty() ? std::string() : openings.back();
    description.sentences.push_back(std::move(best_text));
    description.templates.push_back(std::move(best_used));
  }
  foldLoneStraights(description, goal);
  foldShortTurns(description, route, recipient.double_turn_max_m);
}

}  // namespace hnav::directions
