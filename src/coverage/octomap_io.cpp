// OctoMap files in and out: .bt / .ot read as stored into the dense voxel map, the map written back as .bt.
#include "hnav/core/error.hpp"
#include "hnav/core/io.hpp"
#include "hnav/coverage/scene_map.hpp"

#include <octomap/OcTree.h>

#include <cmath>
#include <fstream>
#include <cstdio>

#include <fcntl.h>
#include <unistd.h>
#include <memory>
#include <sstream>

namespace hnav::coverage {
namespace {

/// Holds back what the OctoMap library prints on stderr while it reads or writes (" done." through stdio, which
/// no stream redirection reaches), so that the CLI's stderr stays one error line or nothing: file descriptor 2
/// points at /dev/null for the object's lifetime.
class QuietStderr {
 public:
  QuietStderr() {
    std::fflush(stderr);
    saved_ = ::dup(2);
    const int null = ::open("/dev/null", O_WRONLY);
    if (saved_ >= 0 && null >= 0) ::dup2(null, 2);
    if (null >= 0) ::close(null);
  }
  ~QuietStderr() {
    std::fflush(stderr);
    if (saved_ >= 0) {
      ::dup2(saved_, 2);
      ::close(saved_);
    }
  }
  QuietStderr(const QuietStderr&) = delete;
  QuietStderr& operator=(const QuietStderr&) = delete;

 private:
  int saved_ = -1;
};

/// Reads the tree, checking the header first so that a file that is not an OctoMap gets one clear error.
std::unique_ptr<octomap::OcTree> readTree(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "cannot open the file");
  std::string first;
  std::getline(in, first);
  const bool binary = first.rfind("# Octomap OcTree binary file", 0) == 0;
  const bool full = first.rfind("# Octomap OcTree file", 0) == 0;
  if (!binary && !full) throw InputError(path.string(), "not an OctoMap file (.bt or .ot header missing)");
  in.seekg(0);
  const QuietStderr quiet;
  std::unique_ptr<octomap::OcTree> tree;
  if (binary) {
    tree = std::make_unique<octomap::OcTree>(0.1);
    if (!tree->readBinary(in)) throw InputError(path.string(), "a malformed or truncated binary OctoMap");
  } else {
    std::unique_ptr<octomap::AbstractOcTree> any(octomap::AbstractOcTree::read(in));
    auto* occupancy = dynamic_cast<octomap::OcTree*>(any.get());
    if (occupancy == nullptr) throw InputError(path.string(), "a malformed, truncated or non-occupancy OctoMap");
    any.release();
    tree.reset(occupancy);
  }
  if (!(tree->getResolution() > 0) || !std::isfinite(tree->getResolution())) {
    throw InputError(path.string(), "the OctoMap's resolution is not positive");
  }
  return tree;
}

}  // namespace

SceneMap loadOctomap(const std::filesystem::path& path, const RoiSelection& roi, const SceneMapOptions& options,
                     const std::optional<Eigen::Vector2d>& start) {
  requireValid(options, "scene map options");
  if (!roi.nodes.empty() || !roi.materials.empty()) {
    throw InputError("--roi", "an OctoMap has no nodes or materials: select the region with box:");
  }
  const std::unique_ptr<octomap::OcTree> tree = readTree(path);
  const double res = tree->getResolution();
  const Eigen::Matrix3d turn = upAxisRotation(options.up_axis);
  // Every occupied voxel at the finest level (pruned leaves expanded), turned z-up.
  std::vector<Eigen::Vector3d> centres;
  for (auto it = tree->begin_leafs(), end = tree->end_leafs(); it != end; ++it) {
    if (!tree->isNodeOccupied(*it)) continue;
    const int cells = static_cast<int>(std::lround(it.getSize() / res));
    const octomap::point3d c = it.getCoordinate();
    const Eigen::Vector3d lo = Eigen::Vector3d(c.x(), c.y(), c.z()) - Eigen::Vector3d::Constant(it.getSize() / 2);
    for (int k = 0; k < cells; ++k) {
      for (int j = 0; j < cells; ++j) {
        for (int i = 0; i < cells; ++i) centres.push_back(turn * (lo + res * Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5)));
      }
    }
    if (centres.size() > 50'000'000) throw InputError(path.string(), "too many occupied voxels");
  }
  if (centres.empty()) throw InputError(path.string(), "the OctoMap has no occupied voxels");
  Eigen::AlignedBox3d bounds;
  for (const Eigen::Vector3d& c : centres) bounds.extend(c);
  const Eigen::Vector3d origin(bounds.min().x() - 1.5 * res, bounds.min().y() - 1.5 * res, bounds.min().z() - res / 2);
  const Eigen::Vector3d top(bounds.max().x() + 1.5 * res, bounds.max().y() + 1.5 * res,
                            bounds.max().z() + res / 2 + options.headroom);
  const Eigen::Vector3d extent = ((top - origin) / res).array().round();
  if (extent.prod() > 4e8) throw InputError(path.string(), "the OctoMap spans too many voxels");
  SceneMap out;
  out.source = path.string();
  out.voxels = VoxelMap(origin, res, extent.cast<int>().cwiseMax(Eigen::Vector3i::Constant(2)));
  for (const Eigen::Vector3d& c : centres) {
    const Eigen::Vector3i v = out.voxels.worldToVoxel(c);
    if (!out.voxels.inside(v)) continue;
    const std::size_t i = out.voxels.index(v);
    out.voxels.setState(i, VoxelState::kOccupied);
    bool in_roi = roi.boxes.empty();
    for (const Eigen::AlignedBox3d& box : roi.boxes) in_roi = in_roi || box.contains(c);
    if (v.z() > 0) out.voxels.setRoi(i, in_roi);  // the floor layer is filtered out
  }
  if (out.voxels.counts().roi == 0) throw InputError(path.string(), "the region of interest holds no voxels");
  finishSceneMap(out, options, start);
  return out;
}

Eigen::Vector3d saveOctomap(const VoxelMap& map, const std::filesystem::path& path) {
  const double res = map.resolution();
  octomap::OcTree tree(res);
  const Eigen::Vector3d origin = map.origin();
  const Eigen::Vector3d shift = origin - (origin / res).array().round().matrix() * res;
  for (std::size_t i = 0; i < map.voxelCount(); ++i) {
    if (map.state(i) == VoxelState::kUnknown) continue;
    const Eigen::Vector3d c = map.centreOf(i) - shift;
    tree.updateNode(octomap::point3d(static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(c.z())),
                    map.occupied(i), true);
  }
  tree.updateInnerOccupancy();
  std::ostringstream bytes;
  const QuietStderr quiet;
  if (!tree.writeBinary(bytes)) throw InputError(path.string(), "cannot encode the OctoMap");
  writeFileAtomic(path, bytes.str());
  return shift;
}

}  // namespace hnav::coverage
