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

#include "directions/route_analysis.hpp"
#include "hnav/directions/describe.hpp"
#include "hnav/directions/recipient.hpp"

namespace hnav::directions {
namespace {

struct Template {
  const char* key;
  const char* text;
};

// clang-format off
constexpr Template kTemplates[] = {
  // Negotiating the start.
  {"start_cardinal", "Start by heading {dir}."}, {"start_cardinal", "Set off {dir}wards."},
  {"start_cardinal", "Begin walking {dir}."}, {"start_cardinal", "First head {dir}."},
  {"start_cardinal", "Face {dir} and start walking."}, {"start_cardinal", "Walk {dir} to begin with."},
  {"start_landmark", "Start by heading towards {L}."}, {"start_landmark", "Set off in the direction of {L}."},
  {"start_landmark", "Begin by walking towards {L}."}, {"start_landmark", "Face {L} and start walking."},
  {"start_landmark", "With {L} ahead of you, start walking."}, {"start_landmark", "Walk towards {L} first."},
  {"start_street", "Start on {S}."}, {"start_street", "Begin on {S}."}, {"start_street", "You start out on {S}."},
  {"start_street", "Set off along {S}."}, {"start_street", "Walk along {S} to begin with."},
  {"start_street", "Start by following {S}."}, {"start_street", "Your walk begins on {S}."},
  {"start_cardinal", "Go {dir} first."}, {"start_landmark", "Start out towards {L}."},
  // Following a street, heading towards a landmark, passing one.
  {"along", "Follow {S}."}, {"along", "Stay on {S}."}, {"along", "Walk along {S}."}, {"along", "Keep to {S}."},
  {"along", "Carry on along {S}."}, {"along", "Go along {S}."}, {"along", "Stick to {S}."},
  {"path", "Follow the path."}, {"path", "Stay on the path."}, {"path", "Keep to the path."},
  {"path", "Keep to the path as it bends."}, {"path", "Follow the path as it winds on."}, {"path", "Stick to the path."},
  {"heading", "Head towards {L}."}, {"heading", "Walk towards {L}."}, {"heading", "Set off towards {L}."},
  {"heading", "Keep {L} ahead of you."}, {"heading", "Make for {L}."}, {"heading", "Walk in the direction of {L}."}, {"heading", "Aim for {L}."},
  {"passing", "You pass {L} on your {side}."}, {"passing", "On the way, {L} is on your {side}."},
  {"passing", "You will see {L} on your {side}."}, {"passing", "Walk past {L}, which is on your {side}."},
  {"passing", "{L} will be on your {side}."}, {"passing", "Along the way you pass {L} on the {side}."},
  {"passing", "You go by {L}, on your {side}."},
  // The next intersection.
  {"next", "{Turn} at the next intersection."}, {"next", "At the next corner, {turn}."},
  {"next", "{Turn} at the next junction."}, {"next", "Then {turn}."}, {"next", "{Turn} at the next crossing."},
  {"next", "When you get to the next intersection, {turn}."}, {"next", "At the next junction, {turn}."},
  {"next", "Walk to the next intersection and {turn}."}, {"next", "{Turn} at the next corner."},
  {"next_straight", "Go straight on at the next intersection."}, {"next_straight", "Keep straight on over the next crossing."},
  {"next_straight", "Carry straight on at the next junction."}, {"next_straight", "Continue straight ahead."},
  {"next_straight", "Go straight across the next intersection."}, {"next_straight", "Keep going straight ahead."},
  // Counting intersections.
  {"counter", "{Turn} at the {nth} intersection."}, {"counter", "At the {nth} junction, {turn}."},
  {"counter", "Go straight on until the {nth} intersection, then {turn}."}, {"counter", "{Turn} at the {nth} crossing."},
  {"counter", "Count {n} intersections and {turn} at the last one."}, {"counter", "At the {nth} intersection, {turn}."},
  {"counter", "Walk on to the {nth} junction and {turn} there."},
  {"counter_straight", "Go straight on through {n} intersections."}, {"counter_straight", "Keep straight on across {n} junctions."},
  {"counter_straight", "Cross {n} intersections, going straight on."}, {"counter_straight", "Continue straight ahead over {n} crossings."},
  {"counter_straight", "Carry straight on through the next {n} junctions."}, {"counter_straight", "Go straight ahead past {n} intersections."},
  // Counting side streets.
  {"side_counter", "Take the {nth} street on the {side}."}, {"side_counter", "Turn {side} into the {nth} street."},
  {"side_counter", "Take the {nth} {side}."}, {"side_counter", "Turn into the {nth} street on your {side}."},
  {"side_counter", "The {nth} street on the {side} is yours: take it."}, {"side_counter", "Go on and take the {nth} turning on the {side}."},
  {"side_counter_first", "Take the first street on the {side}."}, {"side_counter_first", "Take the next {side}."},
  {"side_counter_first", "Turn {side} at the first opportunity."}, {"side_counter_first", "Take the first turning on the {side}."},
  {"side_counter_first", "Turn into the first street on your {side}."}, {"side_counter_first", "Take the first possible {side}."},
  // Landmarks as turn anchors.
  {"landmark", "{Turn} at {L}."}, {"landmark", "When you reach {L}, {turn}."}, {"landmark", "Go on until {L}, then {turn}."},
  {"landmark", "At {L}, {turn}."}, {"landmark", "{Turn} when you get to {L}."}, {"landmark", "Walk up to {L} and {turn} there."},
  {"landmark", "Once you are at {L}, {turn}."}, {"landmark", "You will come to {L}: {turn} there."},
  {"landmark_straight", "Go straight on at {L}."}, {"landmark_straight", "Keep straight ahead when you reach {L}."},
  {"landmark_straight", "At {L}, carry straight on."}, {"landmark_straight", "Walk on to {L} and keep going straight."},
  {"landmark_straight", "Continue straight ahead past {L}."}, {"landmark_straight", "When you get to {L}, go straight across."},
  // Distances.
  {"metric", "{Turn} after {d}."}, {"metric", "After about {d}, {turn}."}, {"metric", "Walk {d}, then {turn}."},
  {"metric", "In {d}, {turn}."}, {"metric", "Go on for about {d} and {turn}."}, {"metric", "After roughly {d}, {turn}."}, {"metric", "Some {d} further on, {turn}."},
  {"metric_straight", "Go straight on for about {d}."}, {"metric_straight", "Keep straight ahead for {d}."},
  {"metric_straight", "Walk straight on for roughly {d}."}, {"metric_straight", "Continue for about {d}."},
  {"metric_straight", "Carry on straight for {d}."}, {"metric_straight", "Go on for some {d}, straight ahead."},
  // Crossing streets and categories.
  {"cross_street", "{Turn} at {S}."}, {"cross_street", "When you reach {S}, {turn}."},
  {"cross_street", "Go on until {S} and {turn} there."}, {"cross_street", "At the crossing with {S}, {turn}."},
  {"cross_street", "{Turn} when you get to {S}."}, {"cross_street", "Walk on as far as {S}, then {turn}."},
  {"cross_street_straight", "Go straight across {S}."}, {"cross_street_straight", "Keep straight on when you reach {S}."},
  {"cross_street_straight", "Cross {S} and keep going."}, {"cross_street_straight", "At {S}, go straight on."},
  {"cross_street_straight", "Carry straight on over {S}."}, {"cross_street_straight", "Walk on and cross {S}."},
  // Straight on where the route goes on along the street the anchor names (so not "over" or "across" it).
  {"straight_into_street", "When you reach {S}, go straight on into it."},
  {"straight_into_street", "Go on until {S} and keep straight on into it."},
  {"straight_into_street", "At {S}, carry straight on into it."},
  {"straight_along_street", "When you reach {S}, keep straight on along it."},
  {"straight_along_street", "At {S}, go straight on along it."},
  {"cross_category", "{Turn} at the {C}."}, {"cross_category", "When you come to the {C}, {turn}."},
  {"cross_category", "Go on until you reach the {C}, then {turn}."}, {"cross_category", "At the {C}, {turn}."},
  {"cross_category", "{Turn} when you get to the {C}."}, {"cross_category", "Walk up to the {C} and {turn} there."},
  {"cross_category_straight", "Go straight across the {C}."}, {"cross_category_straight", "Cross the {C} and keep going."},
  {"cross_category_straight", "Keep straight on over the {C}."}, {"cross_category_straight", "At the {C}, go straight on."},
  {"cross_category_straight", "Carry straight on across the {C}."}, {"cross_category_straight", "When you reach the {C}, go straight across."},
  // "n times" chunking.
  {"times", "{Turn} {n} times."}, {"times", "Make {n} {side} turns in a row."}, {"times_two", "{Turn}, and then {side} again."},
  {"times_two", "{Turn} twice."}, {"times_two", "Turn {side} two times in a row."},
  {"times", "Take {n} turns to the {side}, one after the other."}, {"times", "{Turn} at each of the next {n} intersections."},
  {"times", "Turn {side} {n} times in succession."},
  // Destinations (intermediate goals).
  {"destination", "Walk to {L}, then {turn}."}, {"destination", "Make your way to {L} and {turn} there."},
  {"destination", "Head for {L}; there, {turn}."}, {"destination", "Go to {L} and {turn}."},
  {"destination", "Find your way to {L}, where you {turn}."}, {"destination", "Walk over to {L}, then {turn}."},
  {"destination_goal", "Walk to {L}; your destination is right there."}, {"destination_goal", "Make your way to {L}, and you have arrived."},
  {"destination_goal", "Head for {L}: that is where you are going."}, {"destination_goal", "Go to {L}; you will find your destination there."},
  {"destination_goal", "Find your way to {L}, your destination."}, {"destination_goal", "Your goal is at {L}: just walk there."},
  {"destination_street", "Walk to {S}, then {turn}."}, {"destination_street", "Make your way to {S} and {turn} there."},
  {"destination_street", "Find your way to {S}; there, {turn}."}, {"destination_street", "Get to {S} and {turn}."},
  {"destination_street", "Walk over to {S}, then {turn}."}, {"destination_street", "Head for {S} and {turn} when you reach it."},
  // Arriving.
  {"goal", "After about {d}, your destination is on your {side}."}, {"goal", "Your destination is on the {side} in about {d}."},
  {"goal", "Go on for about {d}; your destination is on your {side}."}, {"goal", "About {d} further on, the destination is on the {side}."},
  {"goal_near", "Your destination is just ahead on the {side}."}, {"goal_near", "Walk on a little: the destination is on your {side}."},
  {"goal_near", "Go on a bit further; your destination is on the {side}."},
  {"goal_ahead", "After about {d} you reach your destination."}, {"goal_ahead", "Your destination is about {d} ahead."},
  {"goal_ahead", "Go on for about {d} to your destination."},
  {"goal_ahead", "Carry on for about {d} and you are there."}, {"goal_ahead", "Keep going for about {d} to your destination."},
  {"goal_ahead", "Your destination lies about {d} further on."}, {"goal_ahead", "Walk on for roughly {d} and you have arrived."},
  {"goal_ahead_near", "Your destination is just ahead."}, {"goal_ahead_near", "Walk on a little and you are there."},
  {"goal_ahead_near", "Go on a bit further and you have arrived."},
  // Said after the goal sentence, which names the destination already: "it", not a second "Your destination is".
  {"goal_named", "It is by {L}."}, {"goal_named", "You will find it next to {L}."},
  {"goal_named", "It is right by {L}."},
  {"goal_landmark", "Your destination is at {L}."}, {"goal_landmark", "You will find your destination next to {L}."},
  {"goal_landmark", "Walk on until {L}: you have arrived."}, {"goal_landmark", "You are at your target when you reach {L}."},
  {"goal_landmark", "Your destination is right by {L}."}, {"goal_landmark", "Go on to {L}; your destination is there."},
  {"goal_metric", "After {d} you reach your destination."}, {"goal_metric", "Your destination is about {d} ahead."},
  {"goal_metric", "Walk another {d} and you are there."}, {"goal_metric", "Go on for about {d} to your destination."},
  {"goal_metric", "In roughly {d} you will arrive."}, {"goal_metric", "About {d} further on, you have arrived."},
  // Turn phrases.
  {"turn_left", "turn left"}, {"turn_left", "go left"}, {"turn_left", "take a left"}, {"turn_left", "turn to the left"},
  {"turn_right", "turn right"}, {"turn_right", "go right"}, {"turn_right", "take a right"}, {"turn_right", "turn to the right"},
  {"turn_slight_left", "bear left"}, {"turn_slight_left", "keep left"}, {"turn_slight_left", "fork left"},
  {"turn_slight_right", "bear right"}, {"turn_slight_right", "keep right"}, {"turn_slight_right", "fork right"},
  {"turn_sharp_left", "turn sharply left"}, {"turn_sharp_left", "make a hard left"}, {"turn_sharp_left", "double back to the left"},
  {"turn_sharp_right", "turn sharply right"}, {"turn_sharp_right", "make a hard right"}, {"turn_sharp_right", "double back to the right"},
  {"turn_straight", "go straight on"}, {"turn_straight", "continue straight ahead"}, {"turn_straight", "keep straight on"}, {"turn_straight", "carry straight on"},
  {"turn_cardinal", "turn {dir}"}, {"turn_cardinal", "head {dir}"}, {"turn_cardinal", "go {dir}"},
  {"turn_counter", "turn {side}"}, {"turn_counter", "go {side}"},
  {"turn_sharpest", "take the sharpest turning to the {side}"}, {"turn_sharpest", "take the sharpest way off to the {side}"},
  {"turn_gentlest", "take the gentlest turning to the {side}"}, {"turn_gentlest", "take the gentlest way off to the {side}"},
  {"turn_ordinal", "take the {nth} way from the {side}"}, {"turn_ordinal", "take the {nth} way counting from the {side}"},
  {"turn_side_by_side", "take the {nth} of the paths side by side, counting from the {side}"},
  // A double turn: the first turn phrase, then the second turn at the very next junction.
  {"double_turn", "{first} and then immediately {second}"}, {"double_turn", "{first}, then straight away {second}"},
  {"double_turn", "{first} and right after that {second}"}, {"double_turn", "{first} and at once {second} again"},
  {"double_turn", "{first}, and straight after that {second}"},
  {"then_left", "left"}, {"then_right", "right"}, {"then_slight_left", "bear left"}, {"then_slight_right", "bear right"},
  {"then_sharp_left", "sharp left"}, {"then_sharp_right", "sharp right"},
  // Naming the street or category turned into.
  {"onto_street", "onto {S}"}, {"onto_street", "into {S}"}, {"onto_street", "on to {S}"},
  {"onto_category", "onto the {C}"}, {"onto_category", "into the {C}"}, {"onto_category", "on to the {C}"},
  {"stay_on_street", "to stay on {S}"}, {"stay_on_street", "to keep to {S}"}, {"stay_on_street", "staying on {S}"},
  // A cardinal start on a named street: the street one stands on (its sign is there) with the direction along it.
  {"start_cardinal_street", "Start on {S}, heading {dir}."}, {"start_cardinal_street", "You start on {S}: head {dir}."},
  {"start_cardinal_street", "Begin on {S} and walk {dir}."}, {"start_cardinal_street", "Your walk begins on {S}; set off {dir}."},
  {"start_cardinal_street", "Start on {S} and head {dir}."}, {"start_cardinal_street", "You begin on {S}: set off {dir}."},
  {"start_cardinal_street", "Begin on {S}, walking {dir}."},
  // Turning onto the street the sentence's anchor names already ("When you reach Oak Street, turn left onto it.").
  {"onto_it", "onto it"}, {"onto_it", "into it"},
  {"stay_on_it", "to stay on it"}, {"stay_on_it", "staying on it"},
};
// clang-format on

std::string ordinal(int n) {
  static const char* const k[] = {"zeroth", "first", "second", "third", "fourth", "fifth", "sixth",
                                  "seventh", "eighth", "ninth"};
  return n >= 0 && n < 10 ? k[n] : std::to_string(n) + "th";
}

std::string distanceText(double m) { return std::to_string(static_cast<int>(std::lround(m))) + " m"; }

std::string capitalize(std::string s) {
  if (!s.empty()) s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
  return s;
}

void replaceAll(std::string& s, const std::string& from, const std::string& to) {
  for (std::size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size())) s.replace(p, from.size(), to);
}

class Renderer {
 public:
  Renderer(const WalkingMap& map, const Route& route, std::uint64_t seed) : map_(map), route_(route), rng_(seed) {
    for (int t = 0; t < static_cast<int>(std::size(kTemplates)); ++t) by_key_[kTemplates[t].key].push_back(t);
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
    const std::vector<int>& pool = fresh.empty() ? options : fresh;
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
    replaceAll(s, "{d}", distanceText(in.metric_m));
    if (in.anchor_street >= 0) replaceAll(s, "{S}", map_.streets()[in.anchor_street].name);
    if (in.anchor == Anchor::kCrossCategory) replaceAll(s, "{C}", std::string(streetCategoryPhrase(in.anchor_category)));
    if (in.anchor_landmark >= 0) replaceAll(s, "{L}", map_.landmarks()[in.anchor_landmark].name);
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
      parts.push_back(simple("start_landmark", "{L}", map_.landmarks()[in.start_landmark].name, used));
    } else if (in.start_frame == StartFrame::kStreet) {
      parts.push_back(simple("start_street", "{S}", map_.streets()[in.start_street].name, used));
    }
    if (in.heading_landmark >= 0) parts.push_back(simple("heading", "{L}", map_.landmarks()[in.heading_landmark].name, used));
    if (in.name_along && in.along_street >= 0) parts.push_back(simple("along", "{S}", map_.streets()[in.along_street].name, used));
    if (in.follow_path) parts.push_back(capitalize(kTemplates[pick("path", used)].text));
    if (in.passing_landmark >= 0) {
      parts.push_back(simple("passing", "{L}", map_.landmarks()[in.passing_landmark].name, used, "{side}",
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

  // The turn phrase with the street or category turned into ("turn left into Oak Street", "bear right and then
  // immediately left"); not said towards the goal.
  std::string turnPhrase(const Instruction& in, const Naming& n, std::vector<int>& used) {
    std::string key = in.turn_frame == TurnFrame::kCardinal ? "turn_cardinal"
                      : in.turn_frame == TurnFrame::kCounter ? "turn_counter"
                                                             : "turn_" + std::string(turnDirectionName(in.turn));
    if (in.side_pick != 0) key = in.side_pick > 0 ? "turn_sharpest" : "turn_gentlest";
    if (in.ordinal != 0) key = in.ways_side_by_side ? "turn_side_by_side" : "turn_ordinal";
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
      std::string onto = kTemplates[pick(n.stays ? "stay_on_street" : "onto_street", used)].text;
      replaceAll(onto, "{S}", map_.streets()[in.out_street].name);
      turn += " " + onto;
    } else if (in.category_out) {
      std::string onto = kTemplates[pick("onto_category", used)].text;
      replaceAll(onto, "{C}", std::string(streetCategoryPhrase(in.out_category)));
      turn += " " + onto;
    }
    return turn;
  }

  // The template pool of the sentence's anchor; `straight_said`: straight on, said as such (not a cardinal frame).
  std::string anchorKey(const Instruction& in, const Naming& n, bool to_goal, bool straight, bool straight_said) {
    switch (in.anchor) {
      case Anchor::kNext: return straight && in.turn_frame == TurnFrame::kEgocentric ? "next_straight" : "next";
      case Anchor::kCounter: return straight && in.turn_frame == TurnFrame::kEgocentric ? "counter_straight" : "counter";
      case Anchor::kSideCounter: return in.counter == 1 ? "side_counter_first" : "side_counter";
      case Anchor::kLandmark: return to_goal ? "goal_landmark" : straight_said ? "landmark_straight" : "landmark";
      case Anchor::kMetric: return to_goal ? "goal_metric" : straight_said ? "metric_straight" : "metric";
      case Anchor::kCrossStreet:
        // Straight on along the street the anchor names: into it, not across it (said or not as "onto").
        return !straight_said                                ? "cross_street"
               : n.anchor_names_out                          ? "straight_into_street"
               : sameName(in.anchor_street, in.out_street)   ? "straight_along_street"
                                                             : "cross_street_straight";
      case Anchor::kCrossCategory: return straight_said ? "cross_category_straight" : "cross_category";
      case Anchor::kGoal: return goalKey(in);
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
    const std::string turn = to_goal ? std::string() : turnPhrase(in, n, used);
    // A cardinal frame is said even where the route goes on straight ("At the church, head south.").
    const bool straight_said = straight && in.turn_frame != TurnFrame::kCardinal;
    const std::string key = anchorKey(in, n, to_goal, straight, straight_said);
    // Straight on through n intersections: the route goes straight at all n, the n-th included.
    std::string core = capitalize(fill(pick(key, used, n.anchor_names_out, in.isDoubleTurn()),
                                       in.anchor == Anchor::kGoal ? goalSlots(in) : in, turn));
    // Side-street counts name no turn phrase: the street turned into follows ("…, into Oak Street.").
    if (in.anchor == Anchor::kSideCounter && (in.name_out || in.category_out)) {
      core.pop_back();
      core += in.name_out && in.out_street >= 0 ? n.into_word + map_.streets()[in.out_street].name + "."
                                                : ", into the " + std::string(streetCategoryPhrase(in.out_category)) + ".";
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
    if (last.anchor_landmark >= 0 && (last.anchor == Anchor::kLandmark || last.anchor == Anchor::kDestination)) return "";
    const double radius = RecipientOptions{}.goal_landmark_m;
    // Not a name this or the previous sentence says already, as a landmark or a street ("Carry on along Place
    // d'Armes. The destination is right by Place d'Armes."): the nearest other landmark places the goal, else the
    // sentence's own side and distance do.
    std::vector<std::string> said = namesSaid(map_, last);
    if (before != nullptr) {
      const std::vector<std::string> b = namesSaid(map_, *before);
      said.insert(said.end(), b.begin(), b.end());
    }
    int best = -1;
    for (int l = 0; l < static_cast<int>(map_.landmarks().size()); ++l) {
      const double d = (map_.landmarks()[l].position - route_.goal).norm();
      if (d > radius || std::find(said.begin(), said.end(), map_.landmarks()[l].name) != said.end()) continue;
      if (best < 0 || d < (map_.landmarks()[best].position - route_.goal).norm()) best = l;
    }
    return best < 0 ? "" : simple("goal_named", "{L}", map_.landmarks()[best].name, used);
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
  // Remaining metres from the instruction's start to the goal.
  double toGoal(const Instruction& in) const { return route_.length_m - route_.points[in.from].along_m; }
  // +1 when the requested goal lies left of the street at the end, −1 right, 0 on it (snapped less than 3 m).
  int goalSide() const {
    if (route_.goal_snap_m < 3.0) return 0;
    const Eigen::Vector2d to = map_.projection().toLocal(route_.to);
    const double h = route_.points.back().heading_in;
    const Eigen::Vector2d ahead(std::cos(h), std::sin(h)), off = to - route_.goal;
    return ahead.x() * off.y() - ahead.y() * off.x() > 0.0 ? 1 : -1;
  }
  // Goal sentences place the goal by side and distance; "a little" and "just ahead" only under 100 m.
  std::string goalKey(const Instruction& in) const {
    const bool near = toGoal(in) < 100.0;
    if (goalSide() == 0) return near ? "goal_ahead_near" : "goal_ahead";
    return near ? "goal_near" : "goal";
  }
  // The goal's distance and side as the slots the templates fill ({d}, {side}).
  Instruction goalSlots(const Instruction& in) const {
    Instruction g = in;
    g.metric_m = roundedDistance(toGoal(in));
    g.turn = goalSide() > 0 ? TurnDirection::kLeft : TurnDirection::kRight;
    return g;
  }

  const WalkingMap& map_;
  const Route& route_;
  std::mt19937_64 rng_;
  std::map<std::string, std::vector<int>> by_key_;
  std::map<std::string, int> last_;
};

}  // namespace

int templateCount() { return static_cast<int>(std::size(kTemplates)); }

void renderDescription(const WalkingMap& map, const Route& route, Description& description, std::uint64_t seed) {
  Renderer renderer(map, route, seed);
  description.sentences.clear();
  description.templates.clear();
  const int goal = static_cast<int>(route.points.size()) - 1;
  const auto& ins = description.instructions;
  for (std::size_t k = 0; k < ins.size(); ++k) {
    const Instruction& in = ins[k];
    std::vector<int> used;
    description.sentences.push_back(renderer.render(in, k > 0 ? &ins[k - 1] : nullptr, k + 1 < ins.size() ? &ins[k + 1] : nullptr,
                                                          in.to == goal, used));
    if (in.to == goal) {
      const std::string name = renderer.goalName(in, k > 0 ? &ins[k - 1] : nullptr, used);
      if (!name.empty()) description.sentences.back() += " " + name;
    }
    description.templates.push_back(std::move(used));
  }
}

}  // namespace hnav::directions
