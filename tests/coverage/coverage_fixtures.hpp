#pragma once
// A small test room built in code: a 3 m × 3 m floor, a block on the floor, a shelf (the ROI, "target_shelf",
// red material) and a plate at torso height ("plate").

#include "hnav/scene/scene.hpp"
#include "primitives.hpp"

namespace hnav::coverage::testing {

inline void addBoxNode(scene::Scene& s, const std::string& name, const Eigen::Vector3d& centre,
                       const Eigen::Vector3d& half, int material = -1) {
  scene::Mesh mesh;
  mesh.name = name;
  mesh.material = material;
  scene::detail::appendBox(mesh, Eigen::Affine3d(Eigen::Translation3d(centre)), half);
  scene::Node node;
  node.name = name;
  node.parent = 0;
  node.meshes.push_back(static_cast<int>(s.meshes.size()));
  s.meshes.push_back(std::move(mesh));
  s.nodes[0].children.push_back(static_cast<int>(s.nodes.size()));
  s.nodes.push_back(std::move(node));
}

/// The room; `turn` is applied to every vertex (to test the up-axis option).
inline scene::Scene testRoom(const Eigen::Matrix3d& turn = Eigen::Matrix3d::Identity()) {
  scene::Scene s;
  s.source = "test-room";
  s.nodes.push_back(scene::Node{"root", -1, {}, Eigen::Affine3d::Identity(), {}, 0});
  s.materials.push_back(scene::Material{"red", Eigen::Vector3f(1, 0, 0), -1});
  addBoxNode(s, "floor", {0, 0, -0.01}, {1.5, 1.5, 0.01});
  addBoxNode(s, "block", {0.8, 0.0, 0.2}, {0.15, 0.3, 0.2});
  addBoxNode(s, "target_shelf", {-1.0, 0.9, 0.3}, {0.2, 0.1, 0.3}, 0);
  addBoxNode(s, "plate", {0.0, 0.9, 0.31}, {0.25, 0.25, 0.01});
  for (scene::Mesh& m : s.meshes) {
    for (Eigen::Vector3f& p : m.positions) p = (turn * p.cast<double>()).cast<float>();
    for (Eigen::Vector3f& n : m.normals) n = (turn * n.cast<double>()).cast<float>();
  }
  s.classify();
  s.validate();
  return s;
}

/// A 3 m × 3 m floor with an open-topped drawer (0.4 × 0.3 m, walls 0.2 m high) whose bottom holds a flat target
/// ("target_plate"): seen only from close by, looking steeply down over the drawer's walls.
inline scene::Scene drawerRoom() {
  scene::Scene s;
  s.source = "drawer-room";
  s.nodes.push_back(scene::Node{"root", -1, {}, Eigen::Affine3d::Identity(), {}, 0});
  addBoxNode(s, "floor", {0, 0, -0.01}, {1.5, 1.5, 0.01});
  const Eigen::Vector3d c(0.0, 0.8, 0.0);
  addBoxNode(s, "drawer_bottom", c + Eigen::Vector3d(0, 0, 0.01), {0.2, 0.15, 0.01});
  addBoxNode(s, "drawer_front", c + Eigen::Vector3d(0, -0.15, 0.1), {0.2, 0.01, 0.1});
  addBoxNode(s, "drawer_back", c + Eigen::Vector3d(0, 0.15, 0.1), {0.2, 0.01, 0.1});
  addBoxNode(s, "drawer_left", c + Eigen::Vector3d(-0.2, 0, 0.1), {0.01, 0.15, 0.1});
  addBoxNode(s, "drawer_right", c + Eigen::Vector3d(0.2, 0, 0.1), {0.01, 0.15, 0.1});
  addBoxNode(s, "target_plate", c + Eigen::Vector3d(0, 0, 0.06), {0.16, 0.11, 0.01});
  s.classify();
  s.validate();
  return s;
}

/// A box target behind a thin panel 2 cm in front of its face ("door"), closer than a 5 cm voxel: the panel and
/// the target's face share voxels. `with_panel` false leaves the panel out.
inline scene::Scene panelRoom(bool with_panel) {
  scene::Scene s;
  s.source = "panel-room";
  s.nodes.push_back(scene::Node{"root", -1, {}, Eigen::Affine3d::Identity(), {}, 0});
  addBoxNode(s, "floor", {0, 0, -0.01}, {1.5, 1.5, 0.01});
  // Voxel faces lie at y = -1.55 + 0.05 k: the box's face (y = 0.725) and the panel (0.701–0.709) share [0.70, 0.75).
  addBoxNode(s, "target_box", {0.0, 0.825, 0.2}, {0.2, 0.1, 0.2});
  if (with_panel) addBoxNode(s, "door", {0.0, 0.705, 0.25}, {0.3, 0.004, 0.25});
  s.classify();
  s.validate();
  return s;
}

}  // namespace hnav::coverage::testing
