// The utility map (ray counts from the ROI) and candidate camera poses with their visible ROI voxels.
#include "hnav/coverage/viewpoints.hpp"

#include "hnav/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>

namespace hnav::coverage {
namespace {

int bandsFor(int n) {
  int bands = 1;
  for (int b = 1; 2 * b * b <= n; ++b) {
    if (n % b == 0) bands = b;
  }
  return bands;
}

Eigen::Vector3d randomDirection(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), phi(0.0, 2 * M_PI);
  const double z = u(rng), a = phi(rng), r = std::sqrt(std::max(0.0, 1 - z * z));
  return {r * std::cos(a), r * std::sin(a), z};
}

}  // namespace

bool CameraModel::isValid(std::string* why) const {
  return checkRange(horizontal_fov, 0.0, M_PI, "horizontal_fov", why, true) &&
         checkRange(vertical_fov, 0.0, M_PI, "vertical_fov", why, true) &&
         checkRange(min_range, 0.0, 100.0, "min_range", why) &&
         checkRange(max_range, min_range, 100.0, "max_range", why, true);
}

bool CameraModel::sees(const Eigen::Vector3d& p) const {
  const double d = p.norm();
  if (p.z() <= 0 || d < min_range || d > max_range) return false;
  return std::abs(p.x()) <= p.z() * std::tan(horizontal_fov / 2) && std::abs(p.y()) <= p.z() * std::tan(vertical_fov / 2);
}

std::string toString(RaySampling sampling) { return sampling == RaySampling::kEqualArea ? "equal-area" : "random"; }

RaySampling parseRaySampling(const std::string& text) {
  if (text == "equal-area") return RaySampling::kEqualArea;
  if (text == "random") return RaySampling::kRandom;
  throw InputError("--ray-sampling", "expected equal-area or random, got '" + text + "'");
}

bool ViewpointOptions::isValid(std::string* why) const {
  if (rays < 1 || rays > 100000 || orientations < 1 || orientations > 10000 || max_voxels < 1 ||
      cone_subdivision < 1 || cone_subdivision > 8) {
    if (why != nullptr) {
      *why = "rays must be in [1, 100000], orientations in [1, 10000], cone_subdivision in [1, 8], max_voxels ≥ 1";
    }
    return false;
  }
  return checkRange(min_separation, 0.0, 100.0, "min_separation", why);
}

bool AimOptions::isValid(std::string* why) const {
  if (rays < 1 || rays > 100000 || positions < 1 || positions > 10000 || orientations < 1 || orientations > 1000) {
    if (why != nullptr) *why = "aim: rays must be in [1, 100000], positions in [1, 10000], orientations in [1, 1000]";
    return false;
  }
  return true;
}

std::vector<Eigen::Vector3d> equalAreaDirections(int n) {
  if (n < 1) throw std::logic_error("equalAreaDirections: n < 1");
  const int bands = bandsFor(n), sectors = n / bands;
  std::vector<Eigen::Vector3d> out;
  out.reserve(static_cast<std::size_t>(n));
  for (int b = 0; b < bands; ++b) {
    const double z = -1 + (b + 0.5) * 2.0 / bands, r = std::sqrt(1 - z * z);
    const double shift = (b % 2 == 0) ? 0.0 : 0.5;  // stagger neighbouring bands
    for (int s = 0; s < sectors; ++s) {
      const double a = (s + 0.5 + shift) * 2 * M_PI / sectors;
      out.emplace_back(r * std::cos(a), r * std::sin(a), z);
    }
  }
  return out;
}

int equalAreaCell(const Eigen::Vector3d& d, int n) {
  const int bands = bandsFor(n), sectors = n / bands;
  const int b = std::clamp(static_cast<int>(std::floor((d.z() + 1) / 2 * bands)), 0, bands - 1);
  const double shift = (b % 2 == 0) ? 0.0 : 0.5;
  double a = std::atan2(d.y(), d.x());
  if (a < 0) a += 2 * M_PI;
  const int s = static_cast<int>(std::floor(a / (2 * M_PI) * sectors - shift + sectors)) % sectors;
  return b * sectors + s;
}

namespace {

/// Walks the cones (or random rays) of every source and calls reach(k, i) once per source k for each free voxel i
/// in the height band and range that one of its rays reaches before an occupied voxel.
template <class Reach>
void walkRays(const VoxelMap& map, const CameraModel& camera, const ViewpointOptions& options, double min_height,
              double max_height, const std::vector<std::size_t>& sources, double min_elevation, double max_elevation,
              Reach&& reach) {
  requireValid(camera, "camera options");
  requireValid(options, "viewpoint options");
  // Equal-area cones, each sampled by s² sub-rays of the finer equal-area partition; random: single linear rays.
  const bool cones = options.sampling == RaySampling::kEqualArea;
  const int s = options.cone_subdivision;
  std::vector<Eigen::Vector3d> dirs =
      cones ? equalAreaDirections(options.rays * s * s) : std::vector<Eigen::Vector3d>(options.rays);
  std::mt19937_64 rng(options.seed);
  std::vector<std::uint32_t> stamp(map.voxelCount(), UINT32_MAX);  // the last source that reached a voxel
  const double lo = map.floorZ() + min_height, hi = map.floorZ() + max_height;
  for (std::size_t k = 0; k < sources.size(); ++k) {
    const std::size_t roi = sources[k];
    const Eigen::Vector3d from = map.centreOf(roi);
    if (!cones) {
      for (Eigen::Vector3d& d : dirs) d = randomDirection(rng);
    }
    for (const Eigen::Vector3d& d : dirs) {
      const double elevation = std::asin(std::clamp(-d.z(), -1.0, 1.0));  // of the camera looking back along d
      if (elevation < min_elevation || elevation > max_elevation) continue;
      if (map.hiddenFrom(roi, from + d)) continue;  // leaves through the surface that shares the voxel
      map.traverse(from, from + camera.max_range * d, [&](std::size_t i) {
        if (i == roi) return true;
        if (map.occupied(i)) return false;
        if (!map.free(i) || stamp[i] == k) return true;
        const Eigen::Vector3d c = map.centreOf(i);
        if (c.z() >= lo && c.z() <= hi && (c - from).norm() >= camera.min_range) {
          stamp[i] = static_cast<std::uint32_t>(k);
          reach(k, i);
        }
        return true;
      });
    }
  }
}

}  // namespace

std::vector<std::uint32_t> rayCounts(const VoxelMap& map, const CameraModel& camera, const ViewpointOptions& options,
                                     double min_height, double max_height, const std::vector<std::size_t>* sources,
                                     double min_elevation, double max_elevation) {
  std::vector<std::uint32_t> counts(map.voxelCount(), 0);
  const std::vector<std::size_t> all = sources == nullptr ? map.roiVoxels() : std::vector<std::size_t>{};
  walkRays(map, camera, options, min_height, max_height, sources == nullptr ? all : *sources, min_elevation,
           max_elevation, [&](std::size_t, std::size_t i) { ++counts[i]; });
  return counts;
}

std::vector<std::size_t> reachedFreeVoxels(const VoxelMap& map, const CameraModel& camera,
                                           const ViewpointOptions& options, std::size_t source, double min_height,
                                           double max_height, double min_elevation, double max_elevation) {
  std::vector<std::size_t> out;
  walkRays(map, camera, options, min_height, max_height, {source}, min_elevation, max_elevation,
           [&](std::size_t, std::size_t i) { out.push_back(i); });
  return out;
}

std::vector<InverseReachabilityMap::Bin> binsInLayer(const InverseReachabilityMap& irm, double height, double res) {
  const double z_bin = irm.binWidths()[2];
  std::vector<InverseReachabilityMap::Bin> out;
  for (const auto& [bin, entries] : irm.bins()) {
    const double z = (bin[2] + 0.5) * z_bin;
    if (z >= height - res / 2 && z < height + res / 2) out.push_back(bin);
  }
  return out;
}

std::vector<std::uint32_t> visibleRoi(const VoxelMap& map, const std::vector<std::size_t>& roi,
                                      const Eigen::Isometry3d& camera, const CameraModel& model) {
  const Eigen::Isometry3d to_camera = camera.inverse();
  const Eigen::Vector3d eye = camera.translation();
  std::vector<std::uint32_t> out;
  for (std::size_t i : roi) {
    const Eigen::Vector3d c = map.centreOf(i);
    if (!model.sees(to_camera * c)) continue;
    if (map.lineOfSight(eye, c, i)) out.push_back(static_cast<std::uint32_t>(i));
  }
  return out;
}

std::pair<double, double> viewingElevations(const InverseReachabilityMap& irm, const CameraModel& camera) {
  double lo = M_PI / 2, hi = -M_PI / 2;
  for (const auto& [bin, entries] : irm.bins()) {
    const auto [roll, pitch, z] = irm.binCentre(bin);
    const double e = std::asin(std::clamp((cameraRotation(roll, pitch, 0) * Eigen::Vector3d::UnitZ()).z(), -1.0, 1.0));
    lo = std::min(lo, e);
    hi = std::max(hi, e);
  }
  return {std::max(-M_PI / 2, lo - camera.vertical_fov / 2), std::min(M_PI / 2, hi + camera.vertical_fov / 2)};
}

Eigen::Matrix3d cameraRotation(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

std::vector<ViewCandidate> sampleCandidates(const VoxelMap& map, const std::vector<std::uint32_t>& counts,
                                            const InverseReachabilityMap& irm, const CameraModel& camera,
                                            const ViewpointOptions& options, const std::vector<std::size_t>* voxels) {
  requireValid(options, "viewpoint options");
  // IRM bins by height bin.
  std::map<int, std::vector<InverseReachabilityMap::Bin>> by_height;
  for (const auto& [bin, entries] : irm.bins()) by_height[bin[2]].push_back(bin);
  const double z_bin = irm.binWidths()[2], res = map.resolution();
  std::vector<std::size_t> order;
  if (voxels != nullptr) {
    order = *voxels;
  } else {
    for (std::size_t i = 0; i < counts.size(); ++i) {
      if (counts[i] > 0) order.push_back(i);
    }
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return counts[a] > counts[b]; });
  }
  const std::vector<std::size_t> roi = map.roiVoxels();
  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<double> yaw(0.0, 2 * M_PI);
  std::vector<Eigen::Vector3d> chosen;
  std::vector<ViewCandidate> out;
  for (std::size_t i : order) {
    if (chosen.size() >= options.max_voxels) break;
    const Eigen::Vector3d c = map.centreOf(i);
    const bool crowded = std::any_of(chosen.begin(), chosen.end(), [&](const Eigen::Vector3d& p) {
      return (p - c).norm() < options.min_separation;
    });
    if (crowded) continue;
    // IRM bins whose height centre falls inside this voxel's layer.
    const double h = c.z() - map.floorZ();
    std::vector<InverseReachabilityMap::Bin> bins;
    for (auto it = by_height.lower_bound(static_cast<int>(std::floor((h - res / 2) / z_bin)) - 1);
         it != by_height.end(); ++it) {
      const double z = (it->first + 0.5) * z_bin;
      if (z >= h + res / 2) break;
      if (z >= h - res / 2) bins.insert(bins.end(), it->second.begin(), it->second.end());
    }
    if (bins.empty()) continue;
    chosen.push_back(c);
    // Pitch values at this height, each with its bins: a pitch is drawn uniformly, then one of its bins, so that
    // looking down into a box is drawn as often as looking ahead however many bins each holds.
    std::map<int, std::vector<InverseReachabilityMap::Bin>> by_pitch;
    for (const auto& b : bins) by_pitch[b[1]].push_back(b);
    std::vector<const std::vector<InverseReachabilityMap::Bin>*> pitches;
    for (const auto& [pitch, list] : by_pitch) pitches.push_back(&list);
    std::uniform_int_distribution<std::size_t> pick_pitch(0, pitches.size() - 1);
    const double yaw0 = yaw(rng);
    for (int k = 0; k < options.orientations; ++k) {
      ViewCandidate v;
      const std::vector<InverseReachabilityMap::Bin>& list = *pitches[pick_pitch(rng)];
      v.bin = list[std::uniform_int_distribution<std::size_t>(0, list.size() - 1)(rng)];
      // Yaw: uniform, stratified over the orientations of this voxel.
      const double yaw_k = yaw0 + 2 * M_PI * k / options.orientations;
      const auto [roll, pitch, z] = irm.binCentre(v.bin);
      v.camera.linear() = cameraRotation(roll, pitch, yaw_k);
      v.camera.translation() = Eigen::Vector3d(c.x(), c.y(), map.floorZ() + z);
      v.voxel = i;
      v.ray_count = counts[i];
      v.visible = visibleRoi(map, roi, v.camera, camera);
      if (!v.visible.empty()) out.push_back(std::move(v));
    }
  }
  return out;
}

}  // namespace hnav::coverage
