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

}  // namespace

std::vector<int> avoidRepeatedStreetNames(const InstructionMdp& mdp, std::vector<int> actions) {
  std::vector<int> previous;
  for (int& a : actions) {
    const Instruction& in = mdp.actions()[a].instruction;
    // "Follow X" right after naming X, or in the sentence that also turns onto X at its end; "onto X" in the
    // sentence whose anchor is X already ("turn left onto X when you reach X").
    const bool drop_along = in.name_along && (names(previous, in.along_street) ||
                                              (in.name_out && in.out_street == in.along_street));
    const bool drop_out = in.name_out && (in.anchor == Anchor::kCrossStreet || in.anchor == Anchor::kDestination) &&
                          in.anchor_street == in.out_street;
    if (drop_along || drop_out) {
      const auto [begin, end] = mdp.actionsFrom(in.from);
      for (int c = begin; c < end; ++c) {
        const Instruction& t = mdp.actions()[c].instruction;
        if (t.to != in.to || t.name_along != (in.name_along && !drop_along) || t.name_out != (in.name_out && !drop_out)) {
          continue;
        }
        if (sameButNaming(t, in)) {
          a = c;
          break;
        }
      }
    }
    previous = namedStreets(mdp.actions()[a].instruction);
  }
  return actions;
}

}  // namespace hnav::directions
