// Collision shapes and self-collision (FCL narrow phase on primitive pairs; the robot has few enough shapes).
#include "coverage/collision_fit.hpp"

#include "hnav/core/error.hpp"

#include <fcl/narrowphase/collision.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <urdf_model/model.h>

#include <algorithm>
#include <cmath>

namespace hnav::coverage::detail {

namespace {

Eigen::Isometry3d toEigen(const urdf::Pose& pose) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  double x = 0, y = 0, z = 0, w = 1;
  pose.rotation.getQuaternion(x, y, z, w);
  out.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  out.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return out;
}

/// A shape the URDF states directly, or false for meshes (not loaded) and unknown kinds.
bool primitiveShape(const urdf::Collision& collision, int link, CollisionShape& shape) {
  if (!collision.geometry) return false;
  shape.link = link;
  shape.origin = toEigen(collision.origin);
  switch (collision.geometry->type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(*collision.geometry);
      shape.kind = CollisionShape::Kind::Box;
      shape.size = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
      return true;
    }
    case urdf::Geometry::SPHERE:
      shape.kind = CollisionShape::Kind::Sphere;
      shape.radius = static_cast<const urdf::Sphere&>(*collision.geometry).radius;
      return true;
    case urdf::Geometry::CYLINDER: {
      const auto& cylinder = static_cast<const urdf::Cylinder&>(*collision.geometry);
      shape.kind = CollisionShape::Kind::Cylinder;
      shape.radius = cylinder.radius;
      shape.size = Eigen::Vector3d(0, 0, cylinder.length);
      return true;
    }
    default:
      return false;
  }
}

/// Capsule along the two points farthest apart, or their bounding box (at least 2·radius thick along each axis)
/// when the points do not lie along it.
CollisionShape fitShape(int link, const std::vector<Eigen::Vector3d>& points, double radius) {
  CollisionShape shape;
  shape.link = link;
  shape.fitted = true;
  shape.radius = radius;
  std::size_t ia = 0, ib = 0;
  double longest = -1;
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (std::size_t j = i; j < points.size(); ++j) {
      const double d = (points[i] - points[j]).norm();
      if (d > longest) longest = d, ia = i, ib = j;
    }
  }
  const Eigen::Vector3d a = points[ia], b = points[ib];
  bool along = true;
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d ab = b - a;
    const double t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    if ((a + t * ab - p).norm() > radius) along = false;
  }
  if (along) {
    shape.kind = CollisionShape::Kind::Capsule;
    shape.a = a;
    shape.b = b;
    return shape;
  }
  Eigen::Vector3d lo = points[0], hi = points[0];
  for (const Eigen::Vector3d& p : points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  shape.kind = CollisionShape::Kind::Box;
  shape.origin.translation() = (lo + hi) / 2;
  shape.size = (hi - lo).cwiseMax(Eigen::Vector3d::Constant(2 * radius));
  return shape;
}

}  // namespace

std::vector<CollisionShape> collisionShapes(const urdf::ModelInterface& urdf, const std::vector<LinkInfo>& links,
                                            const std::map<std::string, int>& link_index, double radius,
                                            const std::string& source) {
  std::vector<CollisionShape> shapes;
  for (std::size_t i = 0; i < links.size(); ++i) {
    const urdf::LinkConstSharedPtr link = urdf.getLink(links[i].name);
    const int index = static_cast<int>(i);
    bool stated = false;
    for (const urdf::CollisionSharedPtr& collision : link->collision_array) {
      CollisionShape shape;
      if (!collision || !primitiveShape(*collision, index, shape)) continue;
      if (!shape.size.allFinite() || (shape.size.array() < 0).any() || !(shape.radius >= 0)) {
        throw InputError(source, "link '" + links[i].name + "' has a collision shape with negative size");
      }
      shapes.push_back(shape);
      stated = true;
    }
    if (stated || (links[i].mass <= 0 && link->child_joints.empty())) continue;
    std::vector<Eigen::Vector3d> points{Eigen::Vector3d::Zero()};
    if (links[i].mass > 0) points.push_back(links[i].com);
    for (const urdf::JointSharedPtr& joint : link->child_joints) {
      const urdf::Vector3& p = joint->parent_to_joint_origin_transform.position;
      if (link_index.count(joint->child_link_name) != 0) points.emplace_back(p.x, p.y, p.z);
    }
    shapes.push_back(fitShape(index, points, radius));
  }
  return shapes;
}

struct SelfCollision::Objects {
  std::vector<int> link;                                          ///< per object
  std::vector<Eigen::Isometry3d> offset;                          ///< shape pose in its link frame
  std::vector<std::shared_ptr<fcl::CollisionGeometryd>> geometry;  ///< per object
};

SelfCollision::SelfCollision(const std::vector<CollisionShape>& shapes) : objects_(std::make_unique<Objects>()) {
  for (const CollisionShape& s : shapes) {
    Eigen::Isometry3d offset = s.origin;
    std::shared_ptr<fcl::CollisionGeometryd> geometry;
    switch (s.kind) {
      case CollisionShape::Kind::Box:
        geometry = std::make_shared<fcl::Boxd>(s.size);
        break;
      case CollisionShape::Kind::Sphere:
        geometry = std::make_shared<fcl::Sphered>(s.radius);
        break;
      case CollisionShape::Kind::Cylinder:
        geometry = std::make_shared<fcl::Cylinderd>(s.radius, s.size.z());
        break;
      case CollisionShape::Kind::Capsule: {
        const Eigen::Vector3d axis = s.b - s.a;
        offset = Eigen::Isometry3d::Identity();
        offset.translation() = (s.a + s.b) / 2;
        if (axis.norm() > 1e-9) {
          offset.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix();
          geometry = std::make_shared<fcl::Capsuled>(s.radius, axis.norm());
        } else {
          geometry = std::make_shared<fcl::Sphered>(s.radius);
        }
        break;
      }
    }
    objects_->link.push_back(s.link);
    objects_->offset.push_back(offset);
    objects_->geometry.push_back(std::move(geometry));
  }
}

SelfCollision::~SelfCollision() = default;

bool SelfCollision::linksCollide(int a, int b, const std::vector<Eigen::Isometry3d>& poses) const {
  const Objects& o = *objects_;
  for (std::size_t i = 0; i < o.link.size(); ++i) {
    if (o.link[i] != a) continue;
    const fcl::Transform3d ti(poses[static_cast<std::size_t>(a)] * o.offset[i]);
    for (std::size_t j = 0; j < o.link.size(); ++j) {
      if (o.link[j] != b) continue;
      const fcl::Transform3d tj(poses[static_cast<std::size_t>(b)] * o.offset[j]);
      fcl::CollisionRequestd request;
      fcl::CollisionResultd result;
      fcl::collide(o.geometry[i].get(), ti, o.geometry[j].get(), tj, request, result);
      if (result.isCollision()) return true;
    }
  }
  return false;
}

std::vector<std::pair<int, int>> SelfCollision::checkedPairs(const std::vector<LinkInfo>& links,
                                                             const std::vector<Eigen::Isometry3d>& reference) const {
  std::vector<int> with_shapes = objects_->link;
  std::sort(with_shapes.begin(), with_shapes.end());
  with_shapes.erase(std::unique(with_shapes.begin(), with_shapes.end()), with_shapes.end());
  std::vector<std::pair<int, int>> pairs;
  for (std::size_t i = 0; i < with_shapes.size(); ++i) {
    for (std::size_t j = i + 1; j < with_shapes.size(); ++j) {
      const int a = with_shapes[i], b = with_shapes[j];
      if (links[static_cast<std::size_t>(a)].parent == b || links[static_cast<std::size_t>(b)].parent == a) continue;
      if (linksCollide(a, b, reference)) continue;
      pairs.emplace_back(a, b);
    }
  }
  return pairs;
}

bool SelfCollision::collides(const std::vector<std::pair<int, int>>& pairs,
                             const std::vector<Eigen::Isometry3d>& poses, std::pair<int, int>* hit) const {
  for (const auto& [a, b] : pairs) {
    if (linksCollide(a, b, poses)) {
      if (hit != nullptr) *hit = {a, b};
      return true;
    }
  }
  return false;
}

bool SelfCollision::collidesWith(const fcl::CollisionGeometry<double>& other,
                                 const std::vector<Eigen::Isometry3d>& poses, int* hit) const {
  const Objects& o = *objects_;
  const fcl::Transform3d identity = fcl::Transform3d::Identity();
  for (std::size_t i = 0; i < o.link.size(); ++i) {
    const fcl::Transform3d ti(poses[static_cast<std::size_t>(o.link[i])] * o.offset[i]);
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    fcl::collide(o.geometry[i].get(), ti, &other, identity, request, result);
    if (result.isCollision()) {
      if (hit != nullptr) *hit = o.link[i];
      return true;
    }
  }
  return false;
}

}  // namespace hnav::coverage::detail
