#pragma once
// Shared pieces of the nbv tests: the cupboard scene and cameras looking into it.

#include <cmath>
#include <filesystem>

#include "hnav/scene/camera.hpp"
#include "hnav/nbv/texel_grid.hpp"
#include "hnav/scene/load.hpp"

namespace hnav::nbv::testing {

/// A pinhole camera at `eye` looking at `target` (world z up), OpenCV axes, `width` × `height` pixels, 60° wide.
inline scene::CameraModel lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, int width, int height) {
  scene::CameraModel camera;
  const Eigen::Vector3d z = (target - eye).normalized();
  Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ());
  if (x.norm() < 1e-9) x = Eigen::Vector3d::UnitX();
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);
  camera.pose.linear().col(0) = x;
  camera.pose.linear().col(1) = y;
  camera.pose.linear().col(2) = z;
  camera.pose.translation() = eye;
  camera.width = width;
  camera.height = height;
  camera.fx = camera.fy = 0.5 * width / std::tan(0.5 * 60.0 * M_PI / 180.0);
  camera.cx = 0.5 * width - 0.5;
  camera.cy = 0.5 * height - 0.5;
  return camera;
}

/// The cupboard posed with every articulation at p, and its texel grids of `grid_size` texels per side.
struct PosedCupboard {
  scene::Scene scene;
  scene::ArticulationState state;
  scene::PosedGeometry geometry;
  RoiTexels roi;
};

inline PosedCupboard poseCupboard(const std::filesystem::path& path, double p, int grid_size) {
  PosedCupboard c;
  c.scene = scene::loadScene(path);
  c.state = scene::ArticulationState::uniform(c.scene, p);
  c.geometry = scene::poseScene(c.scene, c.state);
  TexelGridOptions grid;
  grid.size = grid_size;
  c.roi = buildRoiTexels(c.scene, c.geometry, grid);
  return c;
}

}  // namespace hnav::nbv::testing
