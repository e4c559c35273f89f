// Candidates aimed at single unseen ROI voxels: free voxels with a clear line to the voxel, cameras yawed at it.
#include "coverage/aimed_views.hpp"

#include "hnav/core/distance_transform.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace hnav::coverage::detail {
namespace {

/// One orientation from an IRM bin, yawed so the optical axis points at the target as nearly as the bin allows.
struct Aimed {
  InverseReachabilityMap::Bin bin{};
  Eigen::Isometry3d camera = Eigen::Isometry3d::Identity();
  double angle = 0;  ///< rad between the optical axis and the target
};

/// The bins of `layer` aimed at `target` from (x, y) whose frustum holds the target, nearest axis first, one per
/// pitch bin, at most `limit`.
std::vector<Aimed> aimFrom(const std::vector<InverseReachabilityMap::Bin>& layer, const InverseReachabilityMap& irm,
                           const CameraModel& camera, const Eigen::Vector2d& xy, double floor_z,
                           const Eigen::Vector3d& target, int limit) {
  std::vector<Aimed> all;
  for (const auto& bin : layer) {
    const auto [roll, pitch, z] = irm.binCentre(bin);
    Aimed a;
    a.bin = bin;
    a.camera.translation() = Eigen::Vector3d(xy.x(), xy.y(), floor_z + z);
    const Eigen::Vector3d to = target - a.camera.translation();
    const Eigen::Vector3d axis0 = cameraRotation(roll, pitch, 0) * Eigen::Vector3d::UnitZ();
    const double yaw = std::atan2(to.y(), to.x()) - std::atan2(axis0.y(), axis0.x());
    a.camera.linear() = cameraRotation(roll, pitch, yaw);
    if (!camera.sees(a.camera.inverse() * target)) continue;
    a.angle = std::acos(std::clamp(a.camera.linear().col(2).dot(to.normalized()), -1.0, 1.0));
    all.push_back(a);
  }
  std::stable_sort(all.begin(), all.end(), [](const Aimed& a, const Aimed& b) { return a.angle < b.angle; });
  std::vector<Aimed> out;
  std::set<int> pitches;
  for (const Aimed& a : all) {
    if (static_cast<int>(out.size()) >= limit) break;
    if (pitches.insert(a.bin[1]).second) out.push_back(a);
  }
  return out;
}

/// `items` reordered as items[0], items[s], items[2s], …, then items[1], items[1 + s], … with s = ⌈n / k⌉, so that
/// any first k of them sample the whole list evenly.
std::vector<std::size_t> spread(const std::vector<std::size_t>& items, std::size_t k) {
  const std::size_t stride = std::max<std::size_t>(1, (items.size() + k - 1) / std::max<std::size_t>(1, k));
  std::vector<std::size_t> out;
  out.reserve(items.size());
  for (std::size_t offset = 0; offset < stride; ++offset) {
    for (std::size_t j = offset; j < items.size(); j += stride) out.push_back(items[j]);
  }
  return out;
}

}  // namespace

std::vector<PlannedPose> aimedPoses(const SceneMap& map, const WholeBodyChecker& checker,
                                    const InverseReachabilityMap& irm, const CoveragePlannerOptions& options,
                                    const std::vector<std::size_t>& unseen, const std::vector<std::uint32_t>& counts,
                                    const ViewLimits& limits, BodyCheckStats* stats, std::size_t* tried) {
  const VoxelMap& v = map.voxels;
  const double res = v.resolution();
  const AimOptions& aim = options.aim;
  ViewpointOptions rays = options.viewpoints;
  rays.rays = aim.rays;
  rays.cone_subdivision = 1;
  rays.sampling = RaySampling::kEqualArea;
  const std::vector<std::size_t> roi = v.roiVoxels();
  std::map<int, std::vector<InverseReachabilityMap::Bin>> layers;  // voxel layer → its IRM bins
  // A camera stands at most `reach` (m) ahead of its feet: positions farther from the walkable region are skipped.
  double reach = 0;
  for (const auto& [bin, entries] : irm.bins()) {
    for (const IrmEntry& e : entries) reach = std::max(reach, e.base_in_camera.inverse().translation().head<2>().norm());
  }
  const auto standable = [&](const Aimed& a) {
    const std::vector<IrmEntry>& entries = irm.query(a.bin);
    const std::size_t n = std::min(entries.size(), static_cast<std::size_t>(options.body.max_entries));
    for (std::size_t k = 0; k < n; ++k) {
      const Eigen::Isometry3d base = flattenOnFloor(a.camera * entries[k].base_in_camera, v.floorZ());
      const auto cell = map.floor.worldToCell(base.translation().head<2>());
      if (cell && checker.reachable()[*cell] != 0) return true;
    }
    return false;
  };
  const Grid2D<float> to_walkable = euclideanDistanceTransform(checker.reachable());
  const auto near_walkable = [&](const Eigen::Vector3d& c) {
    const auto cell = map.floor.worldToCell(c.head<2>());
    return cell && to_walkable(cell->x, cell->y) * map.floor.resolution() <= reach + res;
  };
  std::vector<std::uint8_t> seen(v.voxelCount(), 0);
  std::vector<PlannedPose> out;
  for (std::size_t u : unseen) {
    if (seen[u] != 0) continue;
    const Eigen::Vector3d target = v.centreOf(u);
    std::vector<std::size_t> free = reachedFreeVoxels(v, options.camera, rays, u, limits.min_height,
                                                      limits.max_height, limits.min_elevation, limits.max_elevation);
    std::erase_if(free, [&](std::size_t i) { return !near_walkable(v.centreOf(i)); });
    // Nearest first, then taken with a stride so that the positions tried spread over every distance.
    std::stable_sort(free.begin(), free.end(), [&](std::size_t a, std::size_t b) {
      return (v.centreOf(a) - target).squaredNorm() < (v.centreOf(b) - target).squaredNorm();
    });
    free = spread(free, static_cast<std::size_t>(aim.positions));
    bool found = false;
    int positions = 0, examined = 0;
    for (std::size_t i : free) {
      // Positions count when a camera there can stand; at most 8 × positions are looked at.
      if (positions >= aim.positions || ++examined > 8 * aim.positions) break;
      const Eigen::Vector3i voxel = v.voxelOf(i);
      auto layer = layers.find(voxel.z());
      if (layer == layers.end()) layer = layers.emplace(voxel.z(), binsInLayer(irm, voxel.z() * res, res)).first;
      const Eigen::Vector3d c = v.centreOf(i);
      std::vector<Aimed> aims = aimFrom(layer->second, irm, options.camera, c.head<2>(), v.floorZ(), target,
                                        aim.orientations);
      // Only positions where some aimed entry's feet land on the walkable region count against the budget.
      std::erase_if(aims, [&](const Aimed& a) { return !standable(a); });
      if (aims.empty()) continue;
      ++positions;
      for (const Aimed& a : aims) {
        if (!v.lineOfSight(a.camera.translation(), target, u)) continue;
        if (tried != nullptr) ++*tried;
        const std::optional<BodyPose> body = checker.check(a.camera, a.bin, stats);
        if (!body) continue;
        std::vector<std::uint32_t> visible = visibleRoi(v, roi, body->camera, options.camera);
        if (!std::binary_search(visible.begin(), visible.end(), static_cast<std::uint32_t>(u))) continue;
        PlannedPose p;
        p.camera = body->camera;
        p.base = body->base;
        p.q = body->entry->q;
        p.cost = body->entry->cost;
        p.ray_count = counts[i];
        for (std::uint32_t s : visible) seen[s] = 1;
        p.visible = std::move(visible);
        out.push_back(std::move(p));
        found = true;
        break;
      }
      if (found) break;
    }
  }
  return out;
}

}  // namespace hnav::coverage::detail
