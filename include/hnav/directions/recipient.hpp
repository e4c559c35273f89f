#pragma once
/// @file
/// The recipient the descriptions are written for (ch. 2.3.1 assumes it executes them correctly): a pedestrian
/// who does not know the town. It knows only what it can see or read where it stands — landmarks near the
/// decision point, targets in sight along the street, street signs at junctions — goes on along the most
/// natural continuation where it is told nothing, and counts only the junctions it perceives. The instruction
/// MDP offers only actions such a pedestrian can execute, and the strict follower (strict_follower.hpp) walks
/// descriptions under the same rules with its own implementation.

#include <string>

#include "hnav/directions/walking_map.hpp"

namespace hnav::directions {

/// The rules of the stranger recipient; every distance in metres, every angle in degrees.
struct RecipientOptions {
  /// A landmark cues a decision point ("turn left at the church") only within this distance of it …
  double landmark_cue_m = 25.0;
  /// … and on or before it: at most this far beyond the decision point in the direction of arrival.
  double landmark_beyond_m = 5.0;
  /// "Head towards / walk to" a target only when it is in sight: within this distance …
  double visible_target_m = 150.0;
  /// … with the route along the current street passing within this distance of it (a line of sight along the
  /// street); a target at the end of the current street is in sight at any distance.
  double line_of_sight_m = 25.0;
  /// A street is straight enough to see along from where one stands to a junction ahead on it when every point of
  /// it in between lies within this distance of the straight line between the two (about half a street's width
  /// between the house fronts): a street meeting it there — a cross street, or the street or square where it ends —
  /// is in sight at any distance (the start cues, describe.hpp). 0: only within visible_target_m.
  double street_sight_offset_m = 10.0;
  /// Counting ("the third intersection", "the second street on the left") goes up to this number.
  int max_count = 3;
  /// … and a count of two or more only over a walk of at most this many metres from where the instruction starts:
  /// over a longer stretch a stranger loses count ("the third intersection" 1.2 km on is fragile).
  double max_count_m = 400.0;
  /// The goal is named by a landmark or named building within this distance; else it is placed by side and
  /// distance.
  double goal_landmark_m = 30.0;
  /// … and by its distance from where the closing instruction starts once that is at least this many metres
  /// ("Your destination is about 50 m further on."); nearer, "just ahead".
  double goal_distance_m = 40.0;
  /// Where nothing is said, the recipient keeps to the branch with the same street name if it bends less than
  /// this …
  double same_name_max_bend_deg = 70.0;
  /// … else to the straightest branch if it bends less than this …
  double straight_max_bend_deg = 35.0;
  /// … and every other branch bends at least this much more; where two are about as straight, it keeps to the one
  /// of the kind it walks on (footway, residential street …) if only one is; otherwise it is lost (an
  /// instruction is needed).
  double straight_margin_deg = 20.0;
  /// At a fork ("keep left / right") the stranger sees the branches ahead this far along them (through bends, up
  /// to the next junction): where two branches leave within a few degrees of each other but part within this
  /// distance, their left-to-right order is still plain to see.
  double fork_view_m = 50.0;
  /// … and the branch taken must be outermost on its side both where the branches leave (15 m out) and at
  /// fork_view_m, clear of the next branch by at least this angle in one of the two views.
  double fork_margin_deg = 10.0;
  /// "Take the second way from the left": every way leaving the junction is counted (footways too), from the
  /// left or from the right up to max_count, when the route's way holds its place in the order both where the
  /// ways leave (15 m out) and fork_view_m along them, and is clear of its neighbours by at least this angle in
  /// one of the two views. Used where neither the turn, a fork nor a side pick singles the way out.
  double ordinal_margin_deg = 5.0;
  /// A way that reaches the next junction (through bends, nodes where only two ways meet) within this walk, with
  /// that junction more than 90° off the way's heading 15 m out (it hooks back), is seen as leading there: its
  /// direction is that of the junction, not of its first metres. RouteOptions::short_way_m is the route's
  /// counterpart (same default).
  double short_way_m = 20.0;
  /// "Follow the path" (an instruction slot, used where the default above is lost at a junction of footways — a
  /// park's paths bend and fork with no branch straight enough): on a footway, told to follow the path, the
  /// stranger goes on at an uninstructed junction along the default where there is one, else along the branch
  /// bending least, if that branch is a footway too and bends less than this …
  double path_max_bend_deg = 60.0;
  /// … and every other branch it notices bends at least this much more (no other way is nearly as straight).
  double path_margin_deg = 25.0;
  /// Whether such instructions are offered (the MDP) and understood (the strict follower). Off: never said.
  bool follow_path = true;
  /// A double turn ("turn right and then immediately left", Instruction::then_turn) is offered and understood when
  /// the second turn is at the very next junction the stranger notices, at most this far past the first one
  /// (a jog: two turns a few metres apart, told as one). 0: never said.
  double double_turn_max_m = 20.0;
  /// Footways, paths and service roads (driveways) branching off a bigger street are not noticed as junctions
  /// (not counted, not a choice at an uninstructed junction) unless the route takes one there. Off when false.
  bool ignore_minor_branches = true;
  /// A stranger walking along a street on its sidewalk walks that street: an unnamed footway running beside a
  /// named street (StreetEdge::beside_street, median offset at most this far from its centre line) carries that
  /// street's name and category — for naming, the same-name continuation and which branches are noticed (a
  /// footway off it is minor). A way mapped as a sidewalk or a crossing (StreetEdge::footway) counts at any offset
  /// up to kBesideMaxM (20 m). 0: footways are footways. RouteOptions::sidewalk_offset_m is the route's
  /// counterpart (same default).
  double sidewalk_offset_m = 10.0;
  /// Walking straight on across a street on a crossing (footway=crossing, not beside a street), the stranger sees
  /// no junction where the crossing meets the street: not counted, no choice. Only where the route turns there
  /// is it one. Off when false.
  bool crossings_not_junctions = true;

  bool isValid(std::string* why) const;
  /// Throws InputError(source, …) when not valid.
  void requireValid(const std::string& source) const;
};

/// Footways/paths and service roads: the branches a pedestrian on a bigger street does not count.
bool isMinorCategory(StreetCategory category);

}  // namespace hnav::directions
