// The exhaustive observability check the coverage targets are measured against, and the coverage point cloud.
#include "hnav/core/io.hpp"
#include "hnav/core/error.hpp"
#include "hnav/coverage/planner.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace hnav::coverage {

std::vector<std::uint8_t> observableRoi(const SceneMap& map, const RobotModel& model,
                                        const InverseReachabilityMap& irm, const CoveragePlannerOptions& options,
                                        int stride) {
  requireValid(options, "coverage planner options");
  if (stride < 1) throw InputError("stride", "must be at least 1");
  const VoxelMap& v = map.voxels;
  const WholeBodyChecker checker(map, model, irm, options.body);
  const std::vector<std::size_t> roi = v.roiVoxels();
  // Per height bin and pitch bin: the bin with the most entries.
  std::map<std::pair<int, int>, InverseReachabilityMap::Bin> fullest;
  for (const auto& [bin, entries] : irm.bins()) {
    const auto key = std::make_pair(bin[2], bin[1]);
    const auto it = fullest.find(key);
    if (it == fullest.end() || irm.query(it->second).size() < entries.size()) fullest[key] = bin;
  }
  const double z_bin = irm.binWidths()[2], res = v.resolution();
  std::vector<std::uint8_t> seen(v.voxelCount(), 0);
  constexpr int kYaws = 16;
  for (int z = 1; z < v.size().z(); ++z) {
    const double h = z * res;  // layer centre above the floor
    std::vector<InverseReachabilityMap::Bin> bins;
    for (const auto& [key, bin] : fullest) {
      const double bz = (key.first + 0.5) * z_bin;
      if (bz >= h - res / 2 && bz < h + res / 2) bins.push_back(bin);
    }
    if (bins.empty()) continue;
    for (int y = 0; y < v.size().y(); y += stride) {
      for (int x = 0; x < v.size().x(); x += stride) {
        const std::size_t voxel = v.index({x, y, z});
        if (!v.free(voxel)) continue;
        const Eigen::Vector3d c = v.voxelToWorld({x, y, z});
        // Unseen ROI voxels in range with a clear line from here; nothing to gain when there are none.
        std::vector<std::size_t> open;
        for (std::size_t r : roi) {
          if (seen[r] != 0) continue;
          const double d = (v.centreOf(r) - c).norm();
          if (d <= options.camera.max_range + res && d >= options.camera.min_range - res && v.lineOfSight(c, v.centreOf(r), r)) {
            open.push_back(r);
          }
        }
        if (open.empty()) continue;
        for (const auto& bin : bins) {
          const auto [roll, pitch, bz] = irm.binCentre(bin);
          for (int k = 0; k < kYaws; ++k) {
            Eigen::Isometry3d camera = Eigen::Isometry3d::Identity();
            camera.linear() = cameraRotation(roll, pitch, 2 * M_PI * k / kYaws);
            camera.translation() = Eigen::Vector3d(c.x(), c.y(), v.floorZ() + bz);
            const Eigen::Isometry3d to_camera = camera.inverse();
            const bool gains = std::any_of(open.begin(), open.end(), [&](std::size_t r) {
              return seen[r] == 0 && options.camera.sees(to_camera * v.centreOf(r));
            });
            if (!gains) continue;
            const std::optional<BodyPose> body = checker.check(camera, bin, nullptr);
            if (!body) continue;
            for (std::uint32_t r : visibleRoi(v, open, body->camera, options.camera)) seen[r] = 1;
          }
        }
      }
    }
  }
  return seen;
}

void writeCoveragePly(const SceneMap& map, const CoveragePlan& plan, const std::filesystem::path& path) {
  const std::vector<std::size_t> roi = map.voxels.roiVoxels();
  std::ostringstream body;
  for (std::size_t r : roi) {
    const Eigen::Vector3d c = map.voxels.centreOf(r);
    const bool covered = r < plan.covered_flags.size() && plan.covered_flags[r] != 0;
    body << c.x() << ' ' << c.y() << ' ' << c.z() << (covered ? " 0 200 0\n" : " 220 0 0\n");
  }
  for (const PlannedPose& p : plan.poses) {
    const Eigen::Vector3d c = p.camera.translation();
    body << c.x() << ' ' << c.y() << ' ' << c.z() << " 0 0 255\n";
  }
  std::ostringstream out;
  out << "ply\nformat ascii 1.0\ncomment hnav coverage: ROI voxel centres, green seen, red not; blue cameras\n"
      << "element vertex " << roi.size() + plan.poses.size() << "\nproperty float x\nproperty float y\n"
      << "property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n"
      << body.str();
  writeFileAtomic(path, out.str());
}

}  // namespace hnav::coverage
