// No street named twice in a row (describe.hpp, avoidRepeatedStreetNames): the redundant mention is dropped by
// switching to the MDP's twin action without it.

#include <algorithm>
#include <vector>

#include "hnav/directions/describe.hpp"

namespace hnav::directions {
namespace {

// The streets an instruction names, in any role.
std::vector<int> namedStreets(const Instruction& in) {
  std::vector<int> s;
  if (in.name_out && in.out_street >= 0) s.push_back(in.out_street);
  if (in.name_along && in.along_street >= 0) s.push_back(in.along_street);
  if (in.start_frame == StartFrame::kStreet && in.start_street >= 0) s.push_back(in.start_street);
  if ((in.anchor == Anchor::kCrossStreet || in.anchor == Anchor::kDestination) && in.anchor_street >= 0) {
    s.push_back(in.anchor_street);
  }
  return s;
}

bool names(const std::vector<int>& streets, int s) {
  return s >= 0 && std::find(streets.begin(), streets.end(), s) != streets.end();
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

}  // namespace

std::vector<int> avoidRepeatedStreetNames(const InstructionMdp& mdp, std::vector<int> actions) {
  std::vector<int> previous;
  for (std::size_t k = 0; k < actions.size(); ++k) {
    int& a = actions[k];
    const Instruction& in = mdp.actions()[a].instruction;
    // "Follow X" right after naming X, or in the sentence that also turns onto X at its end; "onto X" in the
    // sentence whose anchor is X already ("turn left onto X when you reach X") or right after naming X.
    const bool drop_along = in.name_along && (names(previous, in.along_street) ||
                                              (in.name_out && in.out_street == in.along_street));
    const bool drop_out = in.name_out && (((in.anchor == Anchor::kCrossStreet || in.anchor == Anchor::kDestination) &&
                                           in.anchor_street == in.out_street) ||
                                          names(previous, in.out_street));
    if (drop_along || drop_out) {
      const int twin = twinNaming(mdp, a, in.name_along && !drop_along, in.name_out && !drop_out);
      if (twin >= 0) {
        a = twin;
      } else if (k > 0 && drop_out && names(previous, in.out_street)) {
        // The turn needs the name: the earlier sentence drops it instead, where it can.
        const Instruction& p = mdp.actions()[actions[k - 1]].instruction;
        const bool p_along = p.name_along && p.along_street != in.out_street;
        const bool p_out = p.name_out && p.out_street != in.out_street;
        const int earlier = twinNaming(mdp, actions[k - 1], p_along, p_out);
        if (earlier >= 0) actions[k - 1] = earlier;
      }
    }
    previous = namedStreets(mdp.actions()[a].instruction);
  }
  return actions;
}

}  // namespace hnav::directions
