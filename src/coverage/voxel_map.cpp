// The dense voxel grid: indexing, ROI flags, the free-space flood fill and line-of-sight tests.
#include "hnav/coverage/voxel_map.hpp"

#include <cstdint>
#include <stdexcept>

namespace hnav::coverage {

VoxelMap::VoxelMap(const Eigen::Vector3d& origin, double resolution, const Eigen::Vector3i& size)
    : origin_(origin), resolution_(resolution), size_(size) {
  if (!(resolution > 0) || size.minCoeff() < 1) throw std::logic_error("VoxelMap: empty grid");
  const std::size_t n = static_cast<std::size_t>(size.x()) * static_cast<std::size_t>(size.y()) *
                        static_cast<std::size_t>(size.z());
  state_.assign(n, static_cast<std::uint8_t>(VoxelState::kUnknown));
  roi_.assign(n, 0);
}

Eigen::Vector3i VoxelMap::voxelOf(std::size_t index) const {
  const auto sx = static_cast<std::size_t>(size_.x()), sy = static_cast<std::size_t>(size_.y());
  return {static_cast<int>(index % sx), static_cast<int>((index / sx) % sy), static_cast<int>(index / (sx * sy))};
}

void VoxelMap::setRoi(std::size_t index, bool roi) { roi_[index] = roi && occupied(index) ? 1 : 0; }

std::vector<std::size_t> VoxelMap::roiVoxels() const {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < roi_.size(); ++i) {
    if (roi_[i] != 0) out.push_back(i);
  }
  return out;
}

void VoxelMap::setOccluder(std::size_t index, const Eigen::Vector3d& towards) {
  if (roi_[index] != 0 && towards.allFinite() && towards.norm() > 1e-9) occluders_[index] = towards.cast<float>();
}

bool VoxelMap::hiddenFrom(std::size_t index, const Eigen::Vector3d& eye) const {
  const auto it = occluders_.find(index);
  return it != occluders_.end() && (eye - centreOf(index)).dot(it->second.cast<double>()) > 0;
}

VoxelMap::Counts VoxelMap::counts() const {
  Counts c;
  for (std::size_t i = 0; i < state_.size(); ++i) {
    switch (state(i)) {
      case VoxelState::kFree: ++c.free; break;
      case VoxelState::kOccupied: ++c.occupied; break;
      case VoxelState::kUnknown: ++c.unknown; break;
    }
    c.roi += roi_[i];
  }
  return c;
}

std::size_t VoxelMap::floodFillFree(std::size_t seed) {
  for (std::uint8_t& s : state_) {
    if (s == static_cast<std::uint8_t>(VoxelState::kFree)) s = static_cast<std::uint8_t>(VoxelState::kUnknown);
  }
  if (seed >= state_.size() || occupied(seed)) return 0;
  std::vector<std::size_t> stack{seed};
  setState(seed, VoxelState::kFree);
  std::size_t count = 0;
  const Eigen::Vector3i offsets[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  while (!stack.empty()) {
    const std::size_t i = stack.back();
    stack.pop_back();
    ++count;
    const Eigen::Vector3i v = voxelOf(i);
    for (const Eigen::Vector3i& o : offsets) {
      const Eigen::Vector3i n = v + o;
      if (!inside(n)) continue;
      const std::size_t j = index(n);
      if (state(j) != VoxelState::kUnknown) continue;
      setState(j, VoxelState::kFree);
      stack.push_back(j);
    }
  }
  return count;
}

bool VoxelMap::lineOfSight(const Eigen::Vector3d& a, const Eigen::Vector3d& b, std::size_t target) const {
  if (target != SIZE_MAX && target < state_.size() && hiddenFrom(target, a)) return false;
  const Eigen::Vector3i start = worldToVoxel(a);
  const std::size_t skip = inside(start) ? index(start) : SIZE_MAX;
  return traverse(a, b, [&](std::size_t i) { return i == target || i == skip || !occupied(i); });
}

}  // namespace hnav::coverage
