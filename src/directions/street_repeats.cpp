// No street named twice in a row (describe.hpp, avoidRepeatedStreetNames): the redundant mention is dropped by
// switching to the MDP's twin action without it.

#include <algorithm>
#include <string>
#include <vector>

#include "hnav/directions/describe.hpp"

namespace hnav::directions {
namespace {

bool names(const std::vector<std::string>& said, const WalkingMap& map, int street) {
  return street >= 0 && std::find(said.begin(), said.end(), map.streets()[street].name) != said.end();
}

// Whether the two instructions say a name in common.
bool shareName(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  for (const std::string& n : a) {
    if (std::find(b.begin(), b.end(), n) != b.end()) return true;
  }
  return false;
}

// Two instructions with every slot equal except the "follow <street>" and "onto <street>" flags.
bool sameButNaming(const Instruction& a, const Instruction& b) {
  Instruction x = a, y = b;
  x.name_along = y.name_along = false;
  x.name_out = y.name_out = false;
  return x.toJson() == y.toJson();
}

// The twin of action `a` (same slots, same end) with the "follow" / "onto" naming given, or −1.
int twinNaming(const InstructionMdp& mdp, int a, bool along, bool out) {
  const Instruction& in = mdp.actions()[a].instruction;
  const auto [begin, end] = mdp.actionsFrom(in.from);
  for (int c = begin; c < end; ++c) {
    const Instruction& t = mdp.actions()[c].instruction;
    if (t.to == in.to && t.name_along == along && t.name_out == out && sameButNaming(t, in)) return c;
  }
  return -1;
}

// Two instructions with every slot equal except where they anchor (the anchor and its street, landmark, category,
// count or distance, and the abstraction that follows from it).
bool sameButAnchor(const Instruction& a, const Instruction& b) {
  Instruction x = a, y = b;
  for (Instruction* i : {&x, &y}) {
    i->anchor = Anchor::kNext;
    i->counter = 0, i->metric_m = 0.0, i->anchor_landmark = -1, i->anchor_street = -1;
    i->anchor_category = StreetCategory::kFootway;
    i->abstraction = Abstraction::kTurnByTurn;
  }
  return x.toJson() == y.toJson();
}

// An action like `a` (same start, end and turn) whose anchor says none of `previous`, the one with the fewest
// slots; −1 where the MDP has none. Used where a street anchors two sentences in a row ("At X, go straight on. /
// Go right at X.": the route crosses X and meets it again).
int otherAnchor(const WalkingMap& map, const InstructionMdp& mdp, int a, const std::vector<std::string>& previous) {
  const Instruction& in = mdp.actions()[a].instruction;
  const auto [begin, end] = mdp.actionsFrom(in.from);
  int best = -1;
  for (int c = begin; c < end; ++c) {
    const Instruction& t = mdp.actions()[c].instruction;
    if (c == a || t.to != in.to || !sameButAnchor(t, in) || shareName(previous, namesSaid(map, t))) continue;
    if (best < 0 || t.slots() < mdp.actions()[best].instruction.slots()) best = c;
  }
  return best;
}

// Action `a` without its passing landmark (same slots otherwise), or −1 where the MDP has none.
int withoutPassing(const InstructionMdp& mdp, int a) {
  Instruction plain = mdp.actions()[a].instruction;
  plain.passing_landmark = -1, plain.passing_side = 0;
  const nlohmann::json want = plain.toJson();
  const auto [begin, end] = mdp.actionsFrom(plain.from);
  for (int c = begin; c < end; ++c) {
    if (mdp.actions()[c].instruction.to == plain.to && mdp.actions()[c].instruction.toJson() == want) return c;
  }
  return -1;
}

}  // namespace

std::vector<std::string> namesSaid(const WalkingMap& map, const Instruction& in) {
  std::vector<std::string> s;
  auto street = [&](int id) {
    if (id >= 0 && !map.streets()[id].name.empty()) s.push_back(map.streets()[id].name);
  };
  if (in.name_out) street(in.out_street);
  if (in.name_along) street(in.along_street);
  if (in.start_frame == StartFrame::kStreet) street(in.start_street);
  if (in.start_frame == StartFrame::kStreet) street(in.start_cue_street);
  if (in.anchor == Anchor::kCrossStreet || in.anchor == Anchor::kDestination) street(in.anchor_street);
  for (const int l : {in.anchor_landmark, in.passing_landmark, in.heading_landmark, in.start_landmark}) {
    if (l >= 0) s.push_back(map.landmarks()[l].name);
  }
  return s;
}

std::vector<int> avoidRepeatedStreetNames(const WalkingMap& map, const InstructionMdp& mdp, std::vector<int> actions) {
  std::vector<std::string> previous;
  for (std::size_t k = 0; k < actions.size(); ++k) {
    int& a = actions[k];
    // A landmark passed that carries a name the previous sentence says ("Fork left when you get to Boulevard des
    // Moulins. / You pass Boulevard des Moulins on your left.", a stop of the street's name): left unsaid, before
    // any name the sentences need is moved.
    const int passed = mdp.actions()[a].instruction.passing_landmark;
    if (k > 0 && passed >= 0 && shareName(previous, {map.landmarks()[passed].name})) {
      const int plain = withoutPassing(mdp, a);
      if (plain >= 0) a = plain;
    }
    const Instruction& in = mdp.actions()[a].instruction;
    auto same = [&](int x, int y) { return x >= 0 && y >= 0 && map.streets()[x].name == map.streets()[y].name; };
    // "Follow X" right after naming X, in the sentence that also turns onto X at its end or whose anchor is X
    // ("Walk along X. When you reach X, …": the street is mapped as several ways of one name); "onto X" in the
    // sentence whose anchor is X already ("turn left onto X when you reach X") or right after naming X.
    // A landmark of the sentence carrying the street's name ("Boulevard des Moulins", a stop) says it already.
    std::vector<std::string> landmarks;
    for (const int l : {in.anchor_landmark, in.passing_landmark, in.heading_landmark, in.start_landmark}) {
      if (l >= 0) landmarks.push_back(map.landmarks()[l].name);
    }
    const bool anchor_street = in.anchor == Anchor::kCrossStreet || in.anchor == Anchor::kDestination;
    const bool drop_along = in.name_along && (names(previous, map, in.along_street) || names(landmarks, map, in.along_street) ||
                                              (in.name_out && same(in.out_street, in.along_street)) ||
                                              (anchor_street && same(in.anchor_street, in.along_street)));
    const bool drop_out = in.name_out && ((anchor_street && same(in.anchor_street, in.out_street)) ||
                                          names(previous, map, in.out_street));
    if (drop_along || drop_out) {
      // Both mentions dropped where the MDP has that twin, else the one it has.
      int twin = twinNaming(mdp, a, in.name_along && !drop_along, in.name_out && !drop_out);
      if (twin < 0 && drop_along && drop_out) twin = twinNaming(mdp, a, false, in.name_out);
      if (twin < 0 && drop_along && drop_out) twin = twinNaming(mdp, a, in.name_along, false);
      if (twin >= 0) a = twin;
    }
    // A name this sentence needs (its anchor, a landmark, a turn that must be named) said in the previous one:
    // the earlier sentence drops its "follow" / "onto" mention of it, where it can.
    const std::vector<std::string> now = namesSaid(map, mdp.actions()[a].instruction);
    if (k > 0 && shareName(previous, now)) {
      const Instruction& p = mdp.actions()[actions[k - 1]].instruction;
      const bool p_along = p.name_along && !names(now, map, p.along_street);
      const bool p_out = p.name_out && !names(now, map, p.out_street);
      if (p_along != p.name_along || p_out != p.name_out) {
        const int earlier = twinNaming(mdp, actions[k - 1], p_along, p_out);
        if (earlier >= 0) actions[k - 1] = earlier;
      }
    }
    // Still a name in common where both sentences need it (two anchors at one street): this one anchors
    // otherwise, where the MDP offers that.
    if (k > 0) previous = namesSaid(map, mdp.actions()[actions[k - 1]].instruction);
    if (k > 0 && shareName(previous, namesSaid(map, mdp.actions()[a].instruction))) {
      const int other = otherAnchor(map, mdp, a, previous);
      if (other >= 0) {
        a = other;
      } else {
        // None for this one ("Keep straight on when you reach X. / When you reach X, take a right into it.": the
        // route crosses X and turns into it at the next junction): the earlier sentence anchors otherwise, by a
        // name neither of its neighbours says.
        std::vector<std::string> around = namesSaid(map, mdp.actions()[a].instruction);
        if (k > 1) {
          const std::vector<std::string> two_back = namesSaid(map, mdp.actions()[actions[k - 2]].instruction);
          around.insert(around.end(), two_back.begin(), two_back.end());
        }
        const int earlier = otherAnchor(map, mdp, actions[k - 1], around);
        if (earlier >= 0) actions[k - 1] = earlier;
      }
    }
    previous = namesSaid(map, mdp.actions()[a].instruction);
  }
  return actions;
}

}  // namespace hnav::directions
