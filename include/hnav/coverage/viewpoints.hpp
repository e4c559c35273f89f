#pragma once
/// @file
/// Candidate viewing poses (ch. 5.6.1): 512 equal-area cones cast from every ROI voxel into free space, clipped
/// to the camera's range, count how many ROI voxels reach each free voxel (the utility map); voxels at heights the IRM reaches are sorted
/// by that count; each gets camera orientations — yaw uniform, roll and pitch from the IRM's bins at that height —
/// and each pose's utility is the number of ROI voxels in its frustum with a clear line of sight.

#include "hnav/coverage/irm.hpp"
#include "hnav/coverage/voxel_map.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace hnav::coverage {

/// The head camera: field of view and the range it observes surfaces well (defaults: the Nao's top camera,
/// 60.97° × 47.64°, and the 1.5 m range of the thesis's real-scene experiment). Optical frame: z forward, x right,
/// y down.
struct CameraModel {
  double horizontal_fov = 1.0641;  ///< rad
  double vertical_fov = 0.8315;    ///< rad
  double min_range = 0.1;          ///< m
  double max_range = 1.5;          ///< m
  bool isValid(std::string* why = nullptr) const;
  /// True when the camera-frame point lies inside the frustum and the range.
  bool sees(const Eigen::Vector3d& p_camera) const;
};

/// How rays leave the ROI voxels.
enum class RaySampling {
  kEqualArea,  ///< the thesis: the sphere split into equal-area cones, each walked by a bundle of sub-rays
  kRandom,     ///< Dornhege's baseline: uniformly random linear rays, drawn anew per voxel (seeded)
};

/// "equal-area" / "random"; parseRaySampling throws InputError("--ray-sampling") for anything else.
std::string toString(RaySampling sampling);
RaySampling parseRaySampling(const std::string& text);

/// Options of the utility map and the candidate poses.
struct ViewpointOptions {
  int rays = 512;  ///< cones (equal-area) or linear rays (random) per ROI voxel
  /// Sub-rays per cone edge: each cone is walked by s² rays of the s²-times finer equal-area partition, so that the
  /// cone, not only its axis, reaches the voxels it spans (at 1.5 m a cone is ~0.26 m wide, its axis one voxel).
  int cone_subdivision = 3;
  RaySampling sampling = RaySampling::kEqualArea;
  std::size_t max_voxels = 500;                  ///< best-counted free voxels that get poses
  /// Skip voxels closer than this (m) to an already chosen voxel, so the candidates spread out.
  double min_separation = 0.1;
  int orientations = 24;                         ///< camera poses drawn per voxel
  std::uint64_t seed = 1;
  bool isValid(std::string* why = nullptr) const;
};

/// Candidates aimed at the ROI voxels the count-ranked rounds left unseen (after the last round). Voxels seen only
/// from a narrow spot (low inside a drawer, from 0.25–0.35 m) get few cone hits, so ranked candidates rarely stand
/// there. For each unseen voxel (skipping those an earlier aimed pose sees): `rays` equal-area rays from it (finer
/// than the utility map's cones) find the free voxels at camera heights with a clear line to it, within a
/// camera's reach of the walkable floor; `positions` of them, spread evenly over their distances (nearest first),
/// get cameras yawed to look straight at it from at most `orientations` IRM bins at that height (one per pitch
/// bin, the axis nearest the voxel first; a position counts only when one such camera has its feet on walkable
/// floor, and at most 8 × `positions` are looked at); the first whole-body-valid pose whose camera sees the voxel
/// is kept as a candidate for the set cover.
struct AimOptions {
  bool enabled = true;
  int rays = 2048;       ///< rays cast from each unseen voxel
  int positions = 16;    ///< free voxels tried per unseen voxel
  int orientations = 4;  ///< IRM bins (distinct pitches) tried per position
  bool isValid(std::string* why = nullptr) const;
};

/// n unit directions, one per cell of an equal-area partition of the sphere: b latitude bands of equal height
/// in z (so equal area, Archimedes) with n/b cells each, b the largest divisor of n with b² ≤ n/2 (512: 16 × 32).
std::vector<Eigen::Vector3d> equalAreaDirections(int n);
/// The cell of equalAreaDirections(n) that direction d (unit) falls in.
int equalAreaCell(const Eigen::Vector3d& d, int n);

/// The utility map: from each ROI voxel centre, its cones (or random rays) walked out to camera.max_range, each
/// ray stopping at the first occupied voxel (other than its start); a free voxel whose centre lies in
/// [min_height, max_height] above the floor and at least camera.min_range away counts each ROI voxel that reaches
/// it once — the number of ROI voxels visible from there. Indexed like the map's voxels.
/// `sources` (voxel indices) replaces the ROI as the rays' origins when given. Rays along which a camera would
/// have to look up or down beyond [min_elevation, max_elevation] (rad, of the line of sight) are not cast.
std::vector<std::uint32_t> rayCounts(const VoxelMap& map, const CameraModel& camera, const ViewpointOptions& options,
                                     double min_height, double max_height,
                                     const std::vector<std::size_t>* sources = nullptr,
                                     double min_elevation = -M_PI / 2, double max_elevation = M_PI / 2);

/// The free voxels that the rays of `options` from the single voxel `source` reach, under the rules of rayCounts
/// (height band, camera range, viewing elevations), each once, in the order first reached.
std::vector<std::size_t> reachedFreeVoxels(const VoxelMap& map, const CameraModel& camera,
                                           const ViewpointOptions& options, std::size_t source, double min_height,
                                           double max_height, double min_elevation = -M_PI / 2,
                                           double max_elevation = M_PI / 2);

/// IRM bins whose camera height (bin centre, m above the floor) lies in [height − res/2, height + res/2): the
/// orientations a camera standing in a voxel layer centred `height` above the floor can take.
std::vector<InverseReachabilityMap::Bin> binsInLayer(const InverseReachabilityMap& irm, double height, double res);

/// Elevation range (rad) of the lines of sight an IRM's cameras can see: the optical axes' elevations over all
/// bins, widened by half the vertical field of view.
std::pair<double, double> viewingElevations(const InverseReachabilityMap& irm, const CameraModel& camera);

/// ROI voxels (linear indices, ascending) that a camera at `camera` (world pose of the optical frame) sees: inside
/// the frustum and range, with no other occupied voxel on the line to the voxel's centre.
std::vector<std::uint32_t> visibleRoi(const VoxelMap& map, const std::vector<std::size_t>& roi,
                                      const Eigen::Isometry3d& camera, const CameraModel& model);

/// A camera orientation: ZYX Euler angles (rad) composed as Rz(yaw)·Ry(pitch)·Rx(roll), as the IRM bins them.
Eigen::Matrix3d cameraRotation(double roll, double pitch, double yaw);

/// One candidate camera pose with what it sees.
struct ViewCandidate {
  Eigen::Isometry3d camera = Eigen::Isometry3d::Identity();  ///< world pose of the optical frame
  InverseReachabilityMap::Bin bin{};                          ///< the IRM bin it was drawn from
  std::size_t voxel = 0;                                      ///< the free voxel it stands in
  std::uint32_t ray_count = 0;                                ///< that voxel's utility-map count
  std::vector<std::uint32_t> visible;                         ///< ROI voxels seen
};

/// Candidate poses: the free voxels with the highest counts (ties: lower index) — or `voxels` in the given order
/// — at most options.max_voxels of them at least min_separation apart, each with options.orientations poses (yaw
/// uniform, stratified from a seeded offset; a pitch drawn uniformly among the IRM's pitch bins whose height lies
/// inside the voxel, then one of its roll bins), with their visible ROI voxels; poses that see nothing are dropped.
std::vector<ViewCandidate> sampleCandidates(const VoxelMap& map, const std::vector<std::uint32_t>& counts,
                                            const InverseReachabilityMap& irm, const CameraModel& camera,
                                            const ViewpointOptions& options,
                                            const std::vector<std::size_t>* voxels = nullptr);

}  // namespace hnav::coverage
