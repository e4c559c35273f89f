// The sentence templates (render_templates.hpp; ch. 2.5: "multiple templates for each instruction type … selected
// by random shuffling to avoid repeating the same instruction template").

#include "directions/render_templates.hpp"

#include <iterator>

namespace hnav::directions {
namespace {

// clang-format off
constexpr SentenceTemplate kSentenceTemplates[] = {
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
  {"start_beside", "Start with {L} on your {side}."}, {"start_beside", "Set off with {L} on your {side}."},
  {"start_beside", "Stand with {L} on your {side} and start walking."},
  {"start_beside", "Begin walking with {L} on your {side}."},
  {"start_away", "Start by walking away from {L}."}, {"start_away", "Set off with {L} behind you."},
  {"start_away", "Walk away from {L} first."}, {"start_away", "With your back to {L}, start walking."},
  {"start_along_towards", "Walk along {S} towards {X}."}, {"start_along_towards", "Set off along {S}, towards {X}."},
  {"start_along_towards", "Follow {S} in the direction of {X}."},
  {"start_along_towards", "Start on {S}, walking towards {X}."},
  {"start_towards_street", "Set off towards {X}."}, {"start_towards_street", "Start walking towards {X}."},
  {"start_towards_street", "Begin by heading for {X}."}, {"start_towards_street", "Walk towards {X} first."},
  {"start_along_to_end", "Walk along {S} towards {X}, at the end of the street."},
  {"start_along_to_end", "Set off along {S} towards {X}, where it ends."},
  {"start_along_to_end", "Follow {S} in the direction of {X}, at its far end."},
  {"start_along_to_end", "Start on {S}, walking towards {X} at the end of the street."},
  {"start_towards_end", "Set off towards {X}, at the end of the street."},
  {"start_towards_end", "Start walking towards {X}, where this street ends."},
  {"start_towards_end", "Begin by heading for {X} at the end of the street."},
  {"start_towards_end", "Head for {X}, at the far end of the street."},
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
  // The next junction a few metres on: said as what follows at once, not as one more "next intersection".
  {"next_short", "Shortly after, {turn}."}, {"next_short", "Just after that, {turn}."},
  {"next_short", "A few steps on, {turn}."}, {"next_short", "Soon after, {turn}."}, {"next_short", "Then {turn}."},
  {"next_straight", "Go straight on at the next intersection."}, {"next_straight", "Keep straight on over the next crossing."},
  {"next_straight", "Carry straight on at the next junction."}, {"next_straight", "Continue straight ahead."},
  {"next_straight", "Go straight across the next intersection."}, {"next_straight", "Keep going straight ahead."},
  {"next_straight_again", "At the junction after that, go straight on again."},
  {"next_straight_again", "Keep straight on at the one after that, too."},
  {"next_straight_again", "Go straight over the following junction as well."},
  {"next_straight_again", "Carry straight on at the one after, too."},
  // Counting intersections.
  {"counter", "{Turn} at the {nth} intersection."}, {"counter", "At the {nth} junction, {turn}."},
  {"counter", "Go straight on until the {nth} intersection, then {turn}."}, {"counter", "{Turn} at the {nth} crossing."},
  {"counter", "Count {n} intersections and {turn} at the last one."}, {"counter", "At the {nth} intersection, {turn}."},
  {"counter", "Walk on to the {nth} junction and {turn} there."},
  {"counter", "When you get to the {nth} junction, {turn}."}, {"counter", "Walk on to the {nth} crossing and {turn}."},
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
  {"side_counter_first", "Go on and turn {side} into the first street."},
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
  {"cross_street", "Carry on as far as {S} and {turn}."},
  {"cross_street_straight", "Go straight across {S}."}, {"cross_street_straight", "Keep straight on when you reach {S}."},
  {"cross_street_straight", "Cross {S} and keep going."}, {"cross_street_straight", "At {S}, go straight on."},
  {"cross_street_straight", "Carry straight on over {S}."}, {"cross_street_straight", "Walk on and cross {S}."},
  // Straight on where the route goes on along the street the anchor names (so not "over" or "across" it).
  {"straight_into_street", "When you reach {S}, go straight on into it."},
  {"straight_into_street", "Go on until {S} and keep straight on into it."},
  {"straight_into_street", "At {S}, carry straight on into it."},
  {"straight_into_street", "Once you reach {S}, keep straight on into it."},
  {"straight_along_street", "When you reach {S}, keep straight on along it."},
  {"straight_along_street", "At {S}, go straight on along it."},
  {"straight_along_street", "Once you reach {S}, carry straight on along it."},
  {"straight_along_street", "Keep straight on along {S} when you get to it."},
  {"cross_category", "{Turn} at the {C}."}, {"cross_category", "When you come to the {C}, {turn}."},
  {"cross_category", "Go on until you reach the {C}, then {turn}."}, {"cross_category", "At the {C}, {turn}."},
  {"cross_category", "{Turn} when you get to the {C}."}, {"cross_category", "Walk up to the {C} and {turn} there."},
  {"cross_category", "Carry on as far as the {C} and {turn}."},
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
  {"goal_near", "A little further on, your destination is on the {side}."},
  {"goal_ahead", "After about {d} you reach your destination."}, {"goal_ahead", "Your destination is about {d} ahead."},
  {"goal_ahead", "Go on for about {d} to your destination."},
  {"goal_ahead", "Carry on for about {d} and you are there."}, {"goal_ahead", "Keep going for about {d} to your destination."},
  {"goal_ahead", "Your destination lies about {d} further on."}, {"goal_ahead", "Walk on for roughly {d} and you have arrived."},
  {"goal_ahead_near", "Your destination is just ahead."}, {"goal_ahead_near", "Walk on a little and you are there."},
  {"goal_ahead_near", "Go on a bit further and you have arrived."},
  {"goal_ahead_near", "Carry on a little and you are there."}, {"goal_ahead_near", "You are nearly there: your destination is just ahead."},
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
  // Counting the ways leaving a junction: the first from a side is the outermost one, said so.
  {"turn_ordinal", "take the {nth} way from the {side}"}, {"turn_ordinal", "take the {nth} way along from the {side}"},
  {"turn_ordinal_first", "take the {side}most way"}, {"turn_ordinal_first", "take the way furthest to the {side}"},
  {"turn_ordinal_first", "keep to the {side}most way"},
  {"turn_side_by_side", "take the {nth} of the paths side by side, from the {side}"},
  {"turn_side_by_side_first", "take the {side}most of the paths side by side"},
  {"turn_side_by_side_first", "of the paths side by side, take the one furthest {side}"},
  // A double turn: the first turn phrase, then the second turn at the very next junction.
  {"double_turn", "{first} and then immediately {second}"}, {"double_turn", "{first}, then straight away {second}"},
  {"double_turn", "{first}, and just after that {second}"}, {"double_turn", "{first} and then {second} again straight away"},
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

}  // namespace

std::span<const SentenceTemplate> sentenceTemplates() { return kSentenceTemplates; }

}  // namespace hnav::directions
