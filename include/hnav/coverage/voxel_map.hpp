#pragma once
/// @file
/// The known scene as voxels (ch. 5.6.1): a dense, axis-aligned grid of cubes in a z-up world whose lowest layer
/// holds the floor, each voxel unknown, free (reachable from the room's interior) or occupied, and a flag per
/// voxel for the region of interest (ROI) the camera must see. The grid is what the planner's ray casts walk;
/// it is made from an OctoMap or a voxelised mesh (scene_map.hpp) and written back as an OctoMap.

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace hnav::coverage {

/// What a voxel holds.
enum class VoxelState : std::uint8_t { kUnknown = 0, kFree = 1, kOccupied = 2 };

/// A dense voxel grid. Voxel (i, j, k) spans origin + resolution·[i, i+1) × [j, j+1) × [k, k+1) (metres); layer
/// k = 0 is the floor layer, its centre at floorZ().
class VoxelMap {
 public:
  VoxelMap() = default;
  /// size.x × size.y × size.z voxels, all unknown, none in the ROI. `origin` is the grid's lower corner (m).
  VoxelMap(const Eigen::Vector3d& origin, double resolution, const Eigen::Vector3i& size);

  double resolution() const { return resolution_; }
  const Eigen::Vector3d& origin() const { return origin_; }
  const Eigen::Vector3i& size() const { return size_; }
  std::size_t voxelCount() const { return state_.size(); }
  /// Height (m) of the floor: the centre of layer 0.
  double floorZ() const { return origin_.z() + 0.5 * resolution_; }

  bool inside(const Eigen::Vector3i& v) const {
    return v.x() >= 0 && v.y() >= 0 && v.z() >= 0 && v.x() < size_.x() && v.y() < size_.y() && v.z() < size_.z();
  }
  /// The voxel containing a world point (may lie outside the grid).
  Eigen::Vector3i worldToVoxel(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d g = (p - origin_) / resolution_;
    return {static_cast<int>(std::floor(g.x())), static_cast<int>(std::floor(g.y())),
            static_cast<int>(std::floor(g.z()))};
  }
  /// Centre (m) of a voxel.
  Eigen::Vector3d voxelToWorld(const Eigen::Vector3i& v) const {
    return origin_ + resolution_ * (v.cast<double>() + Eigen::Vector3d::Constant(0.5));
  }
  /// Linear index of an inside voxel (x fastest).
  std::size_t index(const Eigen::Vector3i& v) const {
    return (static_cast<std::size_t>(v.z()) * static_cast<std::size_t>(size_.y()) + static_cast<std::size_t>(v.y())) *
               static_cast<std::size_t>(size_.x()) + static_cast<std::size_t>(v.x());
  }
  /// The voxel of a linear index.
  Eigen::Vector3i voxelOf(std::size_t index) const;
  Eigen::Vector3d centreOf(std::size_t index) const { return voxelToWorld(voxelOf(index)); }

  VoxelState state(std::size_t index) const { return static_cast<VoxelState>(state_[index]); }
  void setState(std::size_t index, VoxelState s) { state_[index] = static_cast<std::uint8_t>(s); }
  bool occupied(std::size_t index) const { return state_[index] == static_cast<std::uint8_t>(VoxelState::kOccupied); }
  bool free(std::size_t index) const { return state_[index] == static_cast<std::uint8_t>(VoxelState::kFree); }

  /// Marks an occupied voxel as part of the region of interest (ignored for voxels that are not occupied).
  void setRoi(std::size_t index, bool roi);
  bool isRoi(std::size_t index) const { return roi_[index] != 0; }
  /// Linear indices of the ROI voxels, ascending.
  std::vector<std::size_t> roiVoxels() const;

  /// Records that ROI voxel `index` also holds a surface outside the ROI, offset by `towards` (m: from the ROI
  /// surface's samples to the other surface's, within the voxel) — a door panel 2 cm in front of a target's face
  /// shares its 5 cm voxel. Such a voxel is hidden from eyes on the other surface's side (hiddenFrom).
  void setOccluder(std::size_t index, const Eigen::Vector3d& towards);
  /// True when `index` has an occluder (setOccluder) and `eye` lies on its side: (eye − centre) · towards > 0.
  bool hiddenFrom(std::size_t index, const Eigen::Vector3d& eye) const;
  /// Number of ROI voxels with an occluder.
  std::size_t occluderCount() const { return occluders_.size(); }

  /// Numbers of free, occupied and ROI voxels.
  struct Counts {
    std::size_t free = 0, occupied = 0, unknown = 0, roi = 0;
  };
  Counts counts() const;

  /// Marks free every voxel that is not occupied and is 6-connected to `seed` (its index) without crossing an
  /// occupied voxel; every other non-occupied voxel becomes unknown. Returns the number of free voxels.
  std::size_t floodFillFree(std::size_t seed);

  /// Walks the voxels that the segment a → b passes through, in order (3D DDA, Amanatides & Woo), calling
  /// visit(index) for each inside voxel, a's voxel first; stops early when visit returns false or the segment
  /// leaves the grid for good. Returns false when a visit stopped it.
  template <class Visit>
  bool traverse(const Eigen::Vector3d& a, const Eigen::Vector3d& b, Visit&& visit) const;

  /// True when no occupied voxel other than `target` (a linear index, or SIZE_MAX for none) and the voxel holding
  /// `a` lies on the segment a → b, and `target` is not hidden from `a` by a surface sharing its voxel.
  bool lineOfSight(const Eigen::Vector3d& a, const Eigen::Vector3d& b, std::size_t target) const;

 private:
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  double resolution_ = 0.05;
  Eigen::Vector3i size_ = Eigen::Vector3i::Zero();
  std::vector<std::uint8_t> state_, roi_;
  std::unordered_map<std::size_t, Eigen::Vector3f> occluders_;  ///< ROI voxel → offset towards its other surface
};

template <class Visit>
bool VoxelMap::traverse(const Eigen::Vector3d& a, const Eigen::Vector3d& b, Visit&& visit) const {
  const Eigen::Vector3d d = b - a;
  Eigen::Vector3i v = worldToVoxel(a);
  const Eigen::Vector3i last = worldToVoxel(b);
  Eigen::Vector3i step;
  Eigen::Vector3d t_max, t_delta;
  for (int i = 0; i < 3; ++i) {
    step[i] = d[i] > 0 ? 1 : (d[i] < 0 ? -1 : 0);
    if (step[i] == 0) {
      t_max[i] = t_delta[i] = INFINITY;
      continue;
    }
    const double boundary = origin_[i] + resolution_ * (v[i] + (step[i] > 0 ? 1 : 0));
    t_max[i] = (boundary - a[i]) / d[i];
    t_delta[i] = resolution_ / std::abs(d[i]);
  }
  const int max_steps = std::abs(last.x() - v.x()) + std::abs(last.y() - v.y()) + std::abs(last.z() - v.z());
  for (int n = 0; n <= max_steps; ++n) {
    if (inside(v)) {
      if (!visit(index(v))) return false;
    } else {
      // Outside: stop once the walk moves away from the grid along an axis it has already left.
      for (int i = 0; i < 3; ++i) {
        if ((v[i] < 0 && step[i] <= 0) || (v[i] >= size_[i] && step[i] >= 0)) return true;
      }
    }
    if (n == max_steps) break;
    int axis = 0;
    if (t_max[1] < t_max[axis]) axis = 1;
    if (t_max[2] < t_max[axis]) axis = 2;
    if (t_max[axis] > 1.0) break;  // b's voxel reached (guards rounding on the step count)
    v[axis] += step[axis];
    t_max[axis] += t_delta[axis];
  }
  return true;
}

}  // namespace hnav::coverage
