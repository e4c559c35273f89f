#pragma once
/// @file
/// What "covered" is measured against, and how good the estimated utility map is. Not every region-of-interest
/// texel can be seen from a camera surface at camera height (the cupboard's bottom and back are hidden), so
/// coverage is the share of the *observable* texels observed: a texel is observable when the segment from its
/// centre (on its triangle) to some sampled camera position is free (Embree ray cast, camera surfaces are no
/// obstacles), the texel faces that position and is resolvable there — its edge (√(region area / texels)),
/// foreshortened, spans at least one pixel of the loop's camera (horizontal_fov / camera_width); the sampled positions are every `stride`-th floor cell (in x and
/// y) on a camera surface, reachable from the robot's start, at `heights` heights over the camera-height range,
/// in the start state and every state where one object is moved (the loop's candidate states). Any orientation
/// counts (the loop samples them), so the field of view does not limit observability; the range does (`far`).
/// The ground-truth utility map (thesis Fig. 6.5) is the exhaustive alternative to Alg. 6.6: at every sampled
/// cell the best IG (Alg. 6.4) over the loop's cameras at that cell.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "hnav/core/grid.hpp"
#include "hnav/nbv/planner.hpp"

namespace hnav::nbv {

/// How densely observableTexels() samples camera positions.
struct ObservableOptions {
  int stride = 2;     ///< every stride-th floor cell in x and y
  int heights = 3;    ///< heights over [camera_height_min, camera_height_max] (1: the middle)
  double far = 10.0;  ///< metres: farther texels do not count as visible

  bool isValid(std::string* why) const;
};

/// Where one observable texel was found visible: the loop's fallback looks from there when no ranked view gains.
struct TexelWitness {
  std::size_t region = 0;
  std::size_t index = 0;                       ///< texel index in the region's grid
  std::vector<double> state;                   ///< the articulation state it is visible in (p per object)
  Eigen::Vector3d eye = Eigen::Vector3d::Zero();     ///< the camera position, world metres
  Eigen::Vector3d point = Eigen::Vector3d::Zero();   ///< the texel's centre, world metres
};

/// Observable texels per region.
struct ObservableTexels {
  std::vector<std::vector<std::uint8_t>> observable;  ///< per region, size² flags (1 = observable)
  std::size_t count = 0;      ///< observable texels
  std::size_t total = 0;      ///< texels of all regions
  std::size_t positions = 0;  ///< camera positions sampled (over all states and heights)
  std::vector<TexelWitness> witnesses;  ///< one per observable texel (the first state and position found)

  /// count / total (0 without texels).
  double fraction() const;
  /// Observed texels that are observable.
  std::size_t covered(const TexelObservations& observed) const;
  /// covered / count: the coverage the loop is judged by (1 without observable texels).
  double coverage(const TexelObservations& observed) const;
  nlohmann::json toJson() const;
};

/// The observable texels of the planner's scene from its start (CPU ray caster; seconds on small grids).
/// Throws InputError for invalid options.
ObservableTexels observableTexels(NbvPlanner& planner, const ObservableOptions& options = {});

/// An estimated utility map against the exhaustive one on the sampled cells.
struct UtilityComparison {
  std::size_t cells = 0;        ///< cells compared (camera-surface cells at the stride with finite cost)
  double rank_correlation = 0;  ///< Spearman's ρ of estimated vs true gain (ties get mean ranks)
  int top_k = 0;                ///< k of the overlap
  double top_k_overlap = 0;     ///< |top-k estimated ∩ top-k true| / k, by utility
  std::size_t gaining = 0;      ///< cells whose best checked view gains a texel
  std::size_t unestimated = 0;  ///< of them, cells the estimate gives no gain (no panorama sees them usefully)
  Grid2D<std::int64_t> true_gain;  ///< best IG per sampled cell (−1: not sampled)
  nlohmann::json toJson() const;
};

/// Spearman's rank correlation of two equally long samples (0 when either is constant).
double rankCorrelation(const std::vector<double>& a, const std::vector<double>& b);

/// The ground truth of `candidate` (one of planner.lastUtilities(), or any utility map on the planner's frame):
/// the true gain at every `stride`-th cell where the candidate's cost is finite, compared by rank correlation
/// and top-k overlap (utilities: gain_factor · gain − cost). Throws InputError for stride or top_k < 1.
UtilityComparison compareWithGroundTruth(NbvPlanner& planner, const CandidateUtility& candidate, int stride,
                                         int top_k);

}  // namespace hnav::nbv
