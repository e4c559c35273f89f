#pragma once
/// @file
/// The articulation side of eq. 6.1: the cost c(p_{i−1}, p_i) of moving an articulated object, and the candidate
/// articulation states the greedy next-best-view loop (ch. 6.4.6) compares — the current state and, per object,
/// the states where only that object moves (the thesis actuates objects separately, since doors and drawers can
/// block each other) — each with its own obstacle and cost map, as an open door blocks floor.

#include <string>
#include <vector>

#include "hnav/nbv/cost_map.hpp"
#include "hnav/nbv/obstacle_map.hpp"
#include "hnav/scene/pose.hpp"
#include "hnav/scene/scene.hpp"

namespace hnav::nbv {

/// c(p_prev, p) for one object: 0 when p = p_prev, else fixed + per_unit · |p − p_prev| (metres of path, the
/// unit of dist and infl in eq. 6.1).
struct ArticulationCostOptions {
  double fixed = 0.5;     ///< reaching for the handle and grasping, whatever the travel
  double per_unit = 1.0;  ///< per unit of p (0 → 1 is the full range of the joint or animation)

  /// False (with the reason) for negative or non-finite costs.
  bool isValid(std::string* why) const;
};

/// c(p_prev, p) of one object (p values are clamped to [0, 1]).
double articulationCost(double p_prev, double p, const ArticulationCostOptions& options);
/// Σ_a c(p_prev^a, p^a) over the objects of two states of one scene. Throws std::logic_error for different sizes.
double articulationCost(const scene::ArticulationState& previous, const scene::ArticulationState& next,
                        const ArticulationCostOptions& options);

/// What articulationCandidates() builds.
struct CandidateOptions {
  std::vector<double> positions{1.0};  ///< p each object may be moved to (each in [0, 1])
  ObstacleMapOptions obstacles;
  CostMapOptions cost;
  ArticulationCostOptions articulation;

  /// False (with the reason) when a position is outside [0, 1] or a part's options are invalid.
  bool isValid(std::string* why) const;
};

/// One candidate articulation state with its maps.
struct ArticulationCandidate {
  int articulation = -1;            ///< the object moved (index into Scene::articulations), -1: none moved
  double p = 0.0;                   ///< its new position (the current one when none moved)
  scene::ArticulationState state;   ///< the whole state
  double articulation_cost = 0.0;   ///< Σ_a c(p_prev^a, p^a) from the current state
  FloorGrid floor;                  ///< obstacles at this state (same extent for every candidate)
  CostMap cost_map;                 ///< infl at this state
};

/// The current state first, then per object and position (in order, skipping the current position) the state
/// where only that object moves. Cost maps come from `gl` when given (Alg. 6.1), else from the exact CPU
/// reference. Throws InputError for invalid options or a state of the wrong size.
std::vector<ArticulationCandidate> articulationCandidates(const scene::Scene& scene,
                                                          const scene::ArticulationState& current,
                                                          const CandidateOptions& options,
                                                          GlCostMapper* gl = nullptr);

}  // namespace hnav::nbv
