// URDF robots through urdfdom: links become nodes, movable joints articulations, primitives stand in for meshes.

#include <urdf_parser/urdf_parser.h>

#include <cmath>

#include <console_bridge/console.h>

#include "hnav/core/error.hpp"
#include "hnav/core/io.hpp"
#include "hnav/scene/load.hpp"
#include "primitives.hpp"

namespace hnav::scene {
namespace {

Eigen::Affine3d toEigen(const urdf::Pose& pose) {
  Eigen::Affine3d out = Eigen::Affine3d::Identity();
  out.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  out.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                     .normalized()
                     .toRotationMatrix();
  return out;
}

// Adds the link's primitive visual (or collision) shapes; returns false when it has none usable.
bool addPrimitives(const urdf::Link& link, Mesh& mesh) {
  bool any = false;
  auto add = [&](const urdf::GeometrySharedPtr& geometry, const urdf::Pose& origin) {
    if (!geometry) return;
    const Eigen::Affine3d pose = toEigen(origin);
    switch (geometry->type) {
      case urdf::Geometry::BOX: {
        const auto& box = static_cast<const urdf::Box&>(*geometry);
        detail::appendBox(mesh, pose, 0.5 * Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z));
        any = true;
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& cylinder = static_cast<const urdf::Cylinder&>(*geometry);
        detail::appendCylinder(mesh, pose, cylinder.radius, cylinder.length);
        any = true;
        break;
      }
      case urdf::Geometry::SPHERE: {
        detail::appendSphere(mesh, pose, static_cast<const urdf::Sphere&>(*geometry).radius);
        any = true;
        break;
      }
      default: break;  // meshes: their files are not shipped
    }
  };
  for (const auto& visual : link.visual_array) add(visual->geometry, visual->origin);
  if (!any) {
    for (const auto& collision : link.collision_array) add(collision->geometry, collision->origin);
  }
  return any;
}

struct UrdfBuilder {
  const urdf::ModelInterface& model;
  const LoadOptions& options;
  Scene& scene;

  void addLink(const urdf::LinkConstSharedPtr& link, int parent, const urdf::JointConstSharedPtr& joint) {
    const int index = static_cast<int>(scene.nodes.size());
    Node node;
    node.name = link->name;
    node.parent = parent;
    if (joint) node.local = toEigen(joint->parent_to_joint_origin_transform);
    scene.nodes.push_back(node);
    if (parent >= 0) scene.nodes[static_cast<std::size_t>(parent)].children.push_back(index);
    if (joint && (joint->type == urdf::Joint::REVOLUTE || joint->type == urdf::Joint::CONTINUOUS ||
                  joint->type == urdf::Joint::PRISMATIC)) {
      Articulation a;
      a.name = joint->name;
      a.node = index;
      a.origin = node.local;
      a.axis = Eigen::Vector3d(joint->axis.x, joint->axis.y, joint->axis.z);
      if (a.axis.norm() < 1e-12) throw InputError(scene.source, "joint '" + joint->name + "' has a zero axis");
      a.axis.normalize();
      if (joint->type == urdf::Joint::CONTINUOUS) {
        a.type = ArticulationType::kContinuous;
        a.lower = -M_PI;
        a.upper = M_PI;
      } else {
        a.type = joint->type == urdf::Joint::REVOLUTE ? ArticulationType::kRevolute : ArticulationType::kPrismatic;
        if (!joint->limits || !(joint->limits->lower <= joint->limits->upper)) {
          throw InputError(scene.source, "joint '" + joint->name + "' needs limits with lower <= upper");
        }
        a.lower = joint->limits->lower;
        a.upper = joint->limits->upper;
      }
      scene.articulations.push_back(a);
    }
    Mesh mesh;
    mesh.name = link->name;
    if (!addPrimitives(*link, mesh)) {
      // A stick to every child joint, or a small cube for a leaf link.
      for (const auto& child : link->child_joints) {
        const Eigen::Vector3d end = toEigen(child->parent_to_joint_origin_transform).translation();
        if (end.norm() > 1e-3) detail::appendStick(mesh, Eigen::Vector3d::Zero(), end, options.urdf_link_radius);
      }
      if (mesh.triangles.empty() && !link->visual_array.empty()) {
        detail::appendBox(mesh, Eigen::Affine3d::Identity(), Eigen::Vector3d::Constant(2.0 * options.urdf_link_radius));
      }
    }
    if (!mesh.triangles.empty()) {
      if (link->visual && link->visual->material) {
        const auto& c = link->visual->material->color;
        Material material;
        material.name = link->visual->material->name;
        material.diffuse = Eigen::Vector3f(c.r, c.g, c.b);
        mesh.material = static_cast<int>(scene.materials.size());
        scene.materials.push_back(material);
      }
      scene.nodes[static_cast<std::size_t>(index)].meshes.push_back(static_cast<int>(scene.meshes.size()));
      scene.meshes.push_back(std::move(mesh));
    }
    for (const auto& child_joint : link->child_joints) {
      urdf::LinkConstSharedPtr child = model.getLink(child_joint->child_link_name);
      if (child) addLink(child, index, child_joint);
    }
  }
};

}  // namespace

Scene loadUrdf(const std::filesystem::path& path, const LoadOptions& options) {
  std::string why;
  if (!options.isValid(&why)) throw InputError("load options", why);
  const std::string xml = readFile(path, std::uintmax_t{1} << 28);
  if (xml.empty()) throw InputError(path.string(), "file is empty");
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);  // errors are reported below
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  if (!model || !model->getRoot()) throw InputError(path.string(), "not a valid URDF robot (urdfdom rejected it)");
  Scene scene;
  scene.source = path.string();
  UrdfBuilder builder{*model, options, scene};
  builder.addLink(model->getRoot(), -1, nullptr);
  scene.classify(options.semantic);
  scene.validate();
  return scene;
}

}  // namespace hnav::scene
