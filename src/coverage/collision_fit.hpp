#pragma once
// Internal: collision shapes from URDF (or fitted from joint frames) and FCL self-collision checks.

#include "hnav/coverage/robot_model.hpp"

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace urdf {
class ModelInterface;
}
namespace fcl {
template <typename S>
class CollisionGeometry;
}

namespace hnav::coverage::detail {

/// Collision shapes per link: URDF boxes, spheres and cylinders as given; a link whose geometry is a mesh (meshes
/// are not loaded) or absent, but which has mass or child joints, gets a fitted shape around its origin, the
/// origins of its child joints and its centre of mass: a capsule of `radius` when these points lie within
/// `radius` of one segment, otherwise their bounding box (link frame), at least 2·radius thick along each axis.
/// Massless leaves get none.
std::vector<CollisionShape> collisionShapes(const urdf::ModelInterface& urdf, const std::vector<LinkInfo>& links,
                                            const std::map<std::string, int>& link_index, double radius,
                                            const std::string& source);

/// FCL objects for a fixed list of shapes, posed per query from link poses.
class SelfCollision {
 public:
  explicit SelfCollision(const std::vector<CollisionShape>& shapes);
  ~SelfCollision();
  /// Pairs of links that carry shapes, less parent–child pairs and pairs in contact at the `reference` poses.
  std::vector<std::pair<int, int>> checkedPairs(const std::vector<LinkInfo>& links,
                                                const std::vector<Eigen::Isometry3d>& reference) const;
  /// True when a shape of one link of a pair intersects a shape of the other at `poses`.
  bool collides(const std::vector<std::pair<int, int>>& pairs, const std::vector<Eigen::Isometry3d>& poses,
                std::pair<int, int>* hit) const;
  /// True when any shape at `poses` intersects `other` (placed at identity, world frame); its link goes to *hit.
  bool collidesWith(const fcl::CollisionGeometry<double>& other, const std::vector<Eigen::Isometry3d>& poses,
                    int* hit) const;

 private:
  bool linksCollide(int a, int b, const std::vector<Eigen::Isometry3d>& poses) const;
  struct Objects;
  std::unique_ptr<Objects> objects_;
};

}  // namespace hnav::coverage::detail
