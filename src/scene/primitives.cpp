// Primitive triangle meshes.

#include "primitives.hpp"

#include <cmath>

namespace hnav::scene::detail {
namespace {

std::uint32_t addVertex(Mesh& mesh, const Eigen::Affine3d& pose, const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
  mesh.positions.push_back((pose * p).cast<float>());
  mesh.normals.push_back((pose.linear().inverse().transpose() * n).normalized().cast<float>());
  return static_cast<std::uint32_t>(mesh.positions.size() - 1);
}

}  // namespace

void appendBox(Mesh& mesh, const Eigen::Affine3d& pose, const Eigen::Vector3d& half, const BoxUv& uv) {
  const bool with_uv = uv.fit || uv.metres_per_repeat > 0.0;
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = -1; side <= 1; side += 2) {
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[axis] = side;
      const int u = (axis + 1) % 3;
      const int v = (axis + 2) % 3;
      std::uint32_t corner[4];
      const double su[4] = {-1, 1, 1, -1};
      const double sv[4] = {-1, -1, 1, 1};
      for (int k = 0; k < 4; ++k) {
        Eigen::Vector3d p;
        p[axis] = side * half[axis];
        p[u] = su[k] * half[u];
        p[v] = sv[k] * half[v];
        corner[k] = addVertex(mesh, pose, p, n);
        if (with_uv) {
          // Mirrored on the negative side so a texture reads the same way from outside on both faces; repeating
          // coordinates follow the mesh frame, so neighbouring boxes continue each other's pattern.
          const double a = side * su[k];
          mesh.uvs.push_back(uv.fit ? Eigen::Vector2f(static_cast<float>(0.5 * (a + 1.0)), static_cast<float>(0.5 * (sv[k] + 1.0)))
                                    : Eigen::Vector2f(side * mesh.positions.back()[u], mesh.positions.back()[v]) /
                                          static_cast<float>(uv.metres_per_repeat));
        }
      }
      // counter-clockwise seen from outside
      if (side > 0) {
        mesh.triangles.push_back({corner[0], corner[1], corner[2]});
        mesh.triangles.push_back({corner[0], corner[2], corner[3]});
      } else {
        mesh.triangles.push_back({corner[0], corner[2], corner[1]});
        mesh.triangles.push_back({corner[0], corner[3], corner[2]});
      }
    }
  }
}

void appendCylinder(Mesh& mesh, const Eigen::Affine3d& pose, double radius, double length, int segments) {
  const double h = 0.5 * length;
  for (int i = 0; i < segments; ++i) {
    const double a0 = 2.0 * M_PI * i / segments;
    const double a1 = 2.0 * M_PI * (i + 1) / segments;
    const Eigen::Vector3d n0(std::cos(a0), std::sin(a0), 0.0);
    const Eigen::Vector3d n1(std::cos(a1), std::sin(a1), 0.0);
    const auto b0 = addVertex(mesh, pose, radius * n0 + Eigen::Vector3d(0, 0, -h), n0);
    const auto b1 = addVertex(mesh, pose, radius * n1 + Eigen::Vector3d(0, 0, -h), n1);
    const auto t0 = addVertex(mesh, pose, radius * n0 + Eigen::Vector3d(0, 0, h), n0);
    const auto t1 = addVertex(mesh, pose, radius * n1 + Eigen::Vector3d(0, 0, h), n1);
    mesh.triangles.push_back({b0, b1, t1});
    mesh.triangles.push_back({b0, t1, t0});
    for (int cap = -1; cap <= 1; cap += 2) {
      const Eigen::Vector3d n(0, 0, cap);
      const auto c = addVertex(mesh, pose, Eigen::Vector3d(0, 0, cap * h), n);
      const auto p0 = addVertex(mesh, pose, radius * n0 + Eigen::Vector3d(0, 0, cap * h), n);
      const auto p1 = addVertex(mesh, pose, radius * n1 + Eigen::Vector3d(0, 0, cap * h), n);
      if (cap > 0) {
        mesh.triangles.push_back({c, p0, p1});
      } else {
        mesh.triangles.push_back({c, p1, p0});
      }
    }
  }
}

void appendSphere(Mesh& mesh, const Eigen::Affine3d& pose, double radius, int segments) {
  const int rings = segments / 2;
  const auto first = static_cast<std::uint32_t>(mesh.positions.size());
  for (int r = 0; r <= rings; ++r) {
    const double theta = M_PI * r / rings;
    for (int s = 0; s <= segments; ++s) {
      const double phi = 2.0 * M_PI * s / segments;
      const Eigen::Vector3d n(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
      addVertex(mesh, pose, radius * n, n);
    }
  }
  const auto row = static_cast<std::uint32_t>(segments + 1);
  for (int r = 0; r < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const std::uint32_t a = first + static_cast<std::uint32_t>(r) * row + static_cast<std::uint32_t>(s);
      mesh.triangles.push_back({a, a + row, a + row + 1});
      mesh.triangles.push_back({a, a + row + 1, a + 1});
    }
  }
}

void appendStick(Mesh& mesh, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius) {
  const Eigen::Vector3d d = b - a;
  const double length = d.norm();
  Eigen::Affine3d pose = Eigen::Affine3d::Identity();
  pose.translation() = 0.5 * (a + b);
  if (length > 1e-9) pose.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d).toRotationMatrix();
  appendBox(mesh, pose, Eigen::Vector3d(radius, radius, 0.5 * length + radius));
}

}  // namespace hnav::scene::detail
