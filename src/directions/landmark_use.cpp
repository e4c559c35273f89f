// Landmark use at the turns of a route (LandmarkUse, follower_report.hpp).

#include <algorithm>

#include "directions/route_analysis.hpp"
#include "hnav/directions/follower_report.hpp"

namespace hnav::directions {

namespace {

// The landmark an instruction names as its anchor (a turn anchor, or "walk to" a landmark), −1 where none.
int anchorLandmarkOfUse(const Instruction& in) {
  if (in.anchor != Anchor::kLandmark && in.anchor != Anchor::kDestination) return -1;
  return in.anchor_landmark;
}

}  // namespace

void LandmarkUse::add(const LandmarkUse& other) {
  turns += other.turns;
  cued += other.cued;
  offered += other.offered;
  named += other.named;
  named_offered += other.named_offered;
}

nlohmann::json LandmarkUse::toJson() const {
  return {{"turns", turns}, {"cued", cued}, {"offered", offered}, {"named", named},
          {"named_offered", named_offered}, {"named_percent", namedPercent()}};
}

LandmarkUse landmarkUse(const WalkingMap& map, const InstructionMdp& mdp, const std::vector<Instruction>& instructions) {
  const Route& route = mdp.route();
  const int n = static_cast<int>(route.points.size());
  const RouteAnalysis analysis = analyseRoute(map, route, mdp.options());
  const RecipientOptions& r = mdp.options().recipient;
  std::vector<char> offered(n, 0), named(n, 0);
  for (const MdpAction& a : mdp.actions()) {
    const Instruction& in = a.instruction;
    if (anchorLandmarkOfUse(in) >= 0 && in.anchorPoint() > 0 && in.anchorPoint() < n - 1) offered[in.anchorPoint()] = 1;
  }
  for (const Instruction& in : instructions) {
    if (anchorLandmarkOfUse(in) >= 0 && in.anchorPoint() > 0 && in.anchorPoint() < n - 1) named[in.anchorPoint()] = 1;
  }
  LandmarkUse out;
  for (int j = 1; j + 1 < n; ++j) {
    if (analysis.points[j].continues) continue;
    ++out.turns;
    const auto& visible = analysis.points[j].visible_landmarks;
    const bool cued = std::any_of(visible.begin(), visible.end(), [&](int l) {
      return landmarkCues(route.points[j], map.landmarks()[l].position, r);
    });
    out.cued += cued ? 1 : 0;
    out.offered += offered[j];
    out.named += named[j];
    out.named_offered += offered[j] && named[j] ? 1 : 0;
  }
  return out;
}

}  // namespace hnav::directions
