// Articulation costs c(p_prev, p) of eq. 6.1 and the candidate states of the greedy loop with their maps.

#include "hnav/nbv/articulation_states.hpp"

#include <algorithm>
#include <cmath>

#include "hnav/core/error.hpp"

namespace hnav::nbv {

bool ArticulationCostOptions::isValid(std::string* why) const {
  return checkRange(fixed, 0.0, 1e6, "fixed", why) && checkRange(per_unit, 0.0, 1e6, "per_unit", why);
}

double articulationCost(double p_prev, double p, const ArticulationCostOptions& options) {
  const double travel = std::abs(std::clamp(p, 0.0, 1.0) - std::clamp(p_prev, 0.0, 1.0));
  return travel == 0.0 ? 0.0 : options.fixed + options.per_unit * travel;
}

double articulationCost(const scene::ArticulationState& previous, const scene::ArticulationState& next,
                        const ArticulationCostOptions& options) {
  if (previous.p.size() != next.p.size()) throw std::logic_error("articulationCost: states of different scenes");
  double sum = 0.0;
  for (std::size_t a = 0; a < next.p.size(); ++a) sum += articulationCost(previous.p[a], next.p[a], options);
  return sum;
}

bool CandidateOptions::isValid(std::string* why) const {
  for (double p : positions) {
    if (!checkRange(p, 0.0, 1.0, "positions", why)) return false;
  }
  return obstacles.isValid(why) && cost.isValid(why) && articulation.isValid(why);
}

std::vector<ArticulationCandidate> articulationCandidates(const scene::Scene& scene,
                                                          const scene::ArticulationState& current,
                                                          const CandidateOptions& options, GlCostMapper* gl) {
  requireValid(options, "candidate options");
  if (current.p.size() != scene.articulations.size()) {
    throw InputError("articulation state", "has " + std::to_string(current.p.size()) + " positions for " +
                                               std::to_string(scene.articulations.size()) + " articulations");
  }
  auto make = [&](int articulation, double p) {
    ArticulationCandidate c;
    c.articulation = articulation;
    c.state = current;
    if (articulation >= 0) c.state.p[static_cast<std::size_t>(articulation)] = p;
    c.p = articulation >= 0 ? p : 0.0;
    c.articulation_cost = articulationCost(current, c.state, options.articulation);
    c.floor = obstacleMap(scene, c.state, options.obstacles);
    c.cost_map = gl != nullptr ? gl->compute(c.floor.obstacles, c.floor.resolution, options.cost)
                               : costMapCpu(c.floor.obstacles, c.floor.resolution, options.cost);
    return c;
  };
  std::vector<ArticulationCandidate> candidates;
  candidates.push_back(make(-1, 0.0));
  for (std::size_t a = 0; a < scene.articulations.size(); ++a) {
    for (double p : options.positions) {
      if (p == current.p[a]) continue;
      candidates.push_back(make(static_cast<int>(a), p));
    }
  }
  return candidates;
}

}  // namespace hnav::nbv
