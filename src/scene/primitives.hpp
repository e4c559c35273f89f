#pragma once
// Primitive triangle meshes (boxes, cylinders, spheres) shared by the URDF loader and the scene generator.

#include <Eigen/Geometry>

#include "hnav/scene/scene.hpp"

namespace hnav::scene::detail {

/// Texture coordinates of a box's faces: planar per face, in metres of the box frame / `metres_per_repeat`
/// (a texture repeating every so many metres), or, with `fit`, the whole texture once across each face.
struct BoxUv {
  double metres_per_repeat = 0.0;  ///< > 0: repeat; 0 with fit = false: no coordinates
  bool fit = false;
};

/// Appends a box with half extents `half`, placed by `pose`, to `mesh` (24 vertices with face normals); with
/// `uv` set, texture coordinates too (the mesh must then have coordinates for all its earlier vertices).
void appendBox(Mesh& mesh, const Eigen::Affine3d& pose, const Eigen::Vector3d& half, const BoxUv& uv = {});

/// Appends a closed cylinder along the local z axis (centred), placed by `pose`.
void appendCylinder(Mesh& mesh, const Eigen::Affine3d& pose, double radius, double length, int segments = 24);

/// Appends a UV sphere placed by `pose`.
void appendSphere(Mesh& mesh, const Eigen::Affine3d& pose, double radius, int segments = 16);

/// Appends a thin box of half-thickness `radius` from point a to point b (a "stick" standing in for a link).
void appendStick(Mesh& mesh, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius);

}  // namespace hnav::scene::detail
