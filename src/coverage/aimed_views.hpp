#pragma once
// Candidates aimed at the ROI voxels the count-ranked rounds left unseen (AimOptions, viewpoints.hpp).

#include "hnav/coverage/planner.hpp"

#include <cstdint>
#include <vector>

namespace hnav::coverage::detail {

/// The camera heights and viewing elevations the planner's rays keep to (m above the floor, rad).
struct ViewLimits {
  double min_height = 0, max_height = 0, min_elevation = -M_PI / 2, max_elevation = M_PI / 2;
};

/// Whole-body-valid poses aimed at each voxel of `unseen` in turn (skipping voxels an earlier aimed pose sees),
/// ranked by `counts` (the utility map of the unseen voxels). Adds the candidate cameras tried to *tried.
std::vector<PlannedPose> aimedPoses(const SceneMap& map, const WholeBodyChecker& checker,
                                    const InverseReachabilityMap& irm, const CoveragePlannerOptions& options,
                                    const std::vector<std::size_t>& unseen, const std::vector<std::uint32_t>& counts,
                                    const ViewLimits& limits, BodyCheckStats* stats, std::size_t* tried);

}  // namespace hnav::coverage::detail
