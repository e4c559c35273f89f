// Whole-body checks of IRM entries against the scene: reachability on the floor map, feet, FCL body collisions.
#include "hnav/coverage/whole_body.hpp"

#include "coverage/collision_fit.hpp"
#include "hnav/core/distance_transform.hpp"
#include "hnav/core/error.hpp"

#include <fcl/geometry/octree/octree.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <vector>

namespace hnav::coverage {

struct WholeBodyChecker::Collision {
  std::unique_ptr<detail::SelfCollision> robot;
  std::unique_ptr<fcl::OcTreed> scene;
};

bool BodyCheckOptions::isValid(std::string* why) const {
  if (max_entries < 1) {
    if (why != nullptr) *why = "max_entries must be at least 1";
    return false;
  }
  return checkRange(robot_radius, 0.0, 10.0, "robot_radius", why) &&
         checkRange(foot_margin, 0.0, 1.0, "foot_margin", why) && spec.isValid(why);
}

Eigen::Isometry3d flattenOnFloor(const Eigen::Isometry3d& base, double floor_z) {
  const Eigen::Vector3d x = base.linear().col(0);
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = Eigen::AngleAxisd(std::atan2(x.y(), x.x()), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  out.translation() = Eigen::Vector3d(base.translation().x(), base.translation().y(), floor_z);
  return out;
}

WholeBodyChecker::WholeBodyChecker(const SceneMap& map, const RobotModel& model, const InverseReachabilityMap& irm,
                                   const BodyCheckOptions& options)
    : map_(map), model_(model), irm_(irm), options_(options), collision_(std::make_unique<Collision>()) {
  requireValid(options, "body check options");
  camera_link_ = model.linkIndex(irm.cameraLink());
  if (camera_link_ < 0) throw InputError("--camera-link", "the robot has no link '" + irm.cameraLink() + "'");
  // (1) Region growing from the start over the floor map with obstacles grown by the robot's radius.
  const GridMask inflated = inflateObstacles(map.floor.obstacleMask(), options.robot_radius / map.floor.resolution());
  cspace_ = GridMask(inflated.width(), inflated.height(), 0);
  for (std::size_t i = 0; i < inflated.size(); ++i) cspace_[i] = inflated[i] == 0 ? 1 : 0;
  reachable_ = GridMask(cspace_.width(), cspace_.height(), 0);
  if (const auto start = map.floor.worldToCell(map.start)) {
    std::vector<Cell> stack{*start};
    reachable_[*start] = 1;
    while (!stack.empty()) {
      const Cell c = stack.back();
      stack.pop_back();
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const Cell n{c.x + dx, c.y + dy};
          if (!cspace_.inBounds(n) || cspace_[n] == 0 || reachable_[n] != 0) continue;
          reachable_[n] = 1;
          stack.push_back(n);
        }
      }
    }
  }
  // (3) The scene above the floor layer as an OctoMap for FCL; the robot's shapes as FCL objects.
  auto tree = std::make_shared<octomap::OcTree>(map.voxels.resolution());
  const VoxelMap& v = map.voxels;
  for (std::size_t i = 0; i < v.voxelCount(); ++i) {
    if (!v.occupied(i) || v.voxelOf(i).z() == 0) continue;
    const Eigen::Vector3d c = v.centreOf(i);
    tree->updateNode(octomap::point3d(static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(c.z())),
                     true, true);
  }
  tree->updateInnerOccupancy();
  collision_->scene = std::make_unique<fcl::OcTreed>(std::shared_ptr<const octomap::OcTree>(tree));
  collision_->robot = std::make_unique<detail::SelfCollision>(model.collisionShapes());
}

WholeBodyChecker::~WholeBodyChecker() = default;

std::vector<Eigen::Isometry3d> WholeBodyChecker::linkPoses(const IrmEntry& entry, const Eigen::Isometry3d& base) const {
  const std::vector<Eigen::Isometry3d> in_root = model_.linkPoses(entry.q);
  const Eigen::Isometry3d root =
      base * entry.base_in_camera.inverse() * in_root[static_cast<std::size_t>(camera_link_)].inverse();
  return model_.linkPoses(entry.q, root);
}

bool WholeBodyChecker::feetOnFreeFloor(const Eigen::Isometry3d& base) const {
  const HumanoidSpec& s = options_.spec;
  const double m = options_.foot_margin, step = map_.floor.resolution() / 2;
  for (const double side : {1.0, -1.0}) {
    for (double x = -s.heel - m; x <= s.toe + m + 1e-9; x += step) {
      for (double y = -s.half_width - m; y <= s.half_width + m + 1e-9; y += step) {
        const Eigen::Vector3d p = base * Eigen::Vector3d(x, side * s.foot_separation / 2 + y, 0);
        const auto cell = map_.floor.worldToCell(p.head<2>());
        if (!cell || !map_.floor.isFree(*cell)) return false;
      }
    }
  }
  return true;
}

bool WholeBodyChecker::bodyCollides(const std::vector<Eigen::Isometry3d>& link_poses) const {
  return collision_->robot->collidesWith(*collision_->scene, link_poses, nullptr);
}

std::optional<BodyPose> WholeBodyChecker::check(const Eigen::Isometry3d& camera, BodyCheckStats* stats) const {
  Eigen::Isometry3d on_floor = camera;
  on_floor.translation().z() -= map_.voxels.floorZ();
  return check(camera, irm_.binOf(on_floor), stats);
}

std::optional<BodyPose> WholeBodyChecker::check(const Eigen::Isometry3d& camera, const InverseReachabilityMap::Bin& bin,
                                                BodyCheckStats* stats) const {
  BodyCheckStats local;
  BodyCheckStats& s = stats != nullptr ? *stats : local;
  ++s.queries;
  const std::vector<IrmEntry>& entries = irm_.query(bin);
  if (entries.empty()) ++s.no_entries;
  const std::size_t tries = std::min(entries.size(), static_cast<std::size_t>(options_.max_entries));
  for (std::size_t k = 0; k < tries; ++k) {
    const IrmEntry& entry = entries[k];
    const Eigen::Isometry3d base = flattenOnFloor(camera * entry.base_in_camera, map_.voxels.floorZ());
    const auto cell = map_.floor.worldToCell(base.translation().head<2>());
    if (!cell || reachable_[*cell] == 0) {
      ++s.unreachable;
      continue;
    }
    if (!feetOnFreeFloor(base)) {
      ++s.feet;
      continue;
    }
    const std::vector<Eigen::Isometry3d> poses = linkPoses(entry, base);
    if (bodyCollides(poses)) {
      ++s.body;
      continue;
    }
    ++s.valid;
    return BodyPose{&entry, base, poses[static_cast<std::size_t>(camera_link_)]};
  }
  return std::nullopt;
}

}  // namespace hnav::coverage
