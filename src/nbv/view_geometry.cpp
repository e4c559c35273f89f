// Private helpers of the view kernels: triangle subsets, GL vertex buffers, facing and texel coordinates.

#include "view_geometry.hpp"

#include <algorithm>
#include <cstddef>

#include "hnav/gl/context.hpp"
#include "hnav/scene/render.hpp"

namespace hnav::nbv::detail {

std::vector<std::uint8_t> cameraSurfaceTriangles(const scene::Scene& scene, const scene::PosedGeometry& geometry) {
  std::vector<std::uint32_t> ids;
  for (int node : scene.semantic.camera_surfaces) {
    const std::uint32_t id = scene.nodes[static_cast<std::size_t>(node)].object_id;
    if (id != 0) ids.push_back(id);
  }
  std::vector<std::uint8_t> out(geometry.triangles.size(), 0);
  for (std::size_t t = 0; t < out.size(); ++t) {
    const std::uint32_t id = geometry.object_ids[geometry.triangles[t][0]];
    out[t] = std::find(ids.begin(), ids.end(), id) != ids.end() ? 1 : 0;
  }
  return out;
}

scene::PosedGeometry selectTriangles(const scene::PosedGeometry& geometry, const std::vector<std::uint8_t>& keep,
                                     std::uint8_t wanted, std::vector<std::uint32_t>* source) {
  scene::PosedGeometry out = geometry;
  out.triangles.clear();
  if (source != nullptr) source->clear();
  for (std::size_t t = 0; t < geometry.triangles.size(); ++t) {
    if (keep[t] != wanted) continue;
    out.triangles.push_back(geometry.triangles[t]);
    if (source != nullptr) source->push_back(static_cast<std::uint32_t>(t));
  }
  return out;
}

Eigen::Matrix4f viewProjection(const scene::CameraModel& camera) {
  return scene::projectionMatrix(camera) * camera.pose.inverse().matrix().cast<float>();
}

std::vector<RoiVertex> labelledVertices(const scene::PosedGeometry& geometry, const RoiTexels& roi,
                                        const std::vector<std::uint8_t>& keep, std::uint8_t wanted, bool surfaces,
                                        float lift) {
  std::vector<RoiVertex> out;
  for (std::size_t t = 0; t < geometry.triangles.size(); ++t) {
    if (keep[t] != wanted) continue;
    const std::int32_t r = surfaces ? kSurfaceLayer : roi.triangle_roi[t];
    for (std::size_t k = 0; k < 3; ++k) {
      RoiVertex v{};
      const Eigen::Vector3f& p = geometry.positions[geometry.triangles[t][k]];
      v.position[0] = p.x();
      v.position[1] = p.y();
      v.position[2] = p.z() + lift;
      v.layer = r;
      if (r >= 0) {
        v.uv[0] = roi.triangle_uv[t][k].x();
        v.uv[1] = roi.triangle_uv[t][k].y();
        v.size = roi.grids[static_cast<std::size_t>(r)].size;
      }
      out.push_back(v);
    }
  }
  return out;
}

std::vector<RoiVertex> roiVertices(const scene::PosedGeometry& geometry, const RoiTexels& roi) {
  return labelledVertices(geometry, roi, roiTriangles(roi), 1, false, 0.0f);
}

std::vector<float> trianglePositions(const scene::PosedGeometry& geometry, const std::vector<std::uint8_t>& keep,
                                     std::uint8_t wanted, float lift) {
  std::vector<float> out;
  for (std::size_t t = 0; t < geometry.triangles.size(); ++t) {
    if (keep[t] != wanted) continue;
    for (std::size_t k = 0; k < 3; ++k) {
      const Eigen::Vector3f& p = geometry.positions[geometry.triangles[t][k]];
      out.insert(out.end(), {p.x(), p.y(), p.z() + lift});
    }
  }
  return out;
}

void uploadRoiVertices(const gl::VertexArray& vao, gl::Buffer& buffer, const std::vector<RoiVertex>& vertices) {
  vao.bind();
  buffer.data(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(std::max<std::size_t>(1, vertices.size()) * sizeof(RoiVertex)),
              vertices.empty() ? nullptr : vertices.data());
  const auto stride = static_cast<GLsizei>(sizeof(RoiVertex));
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(RoiVertex, position)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(RoiVertex, uv)));
  glEnableVertexAttribArray(2);
  glVertexAttribIPointer(2, 2, GL_INT, stride, reinterpret_cast<const void*>(offsetof(RoiVertex, layer)));
  gl::checkError("uploadRoiVertices");
}

void uploadPositions(const gl::VertexArray& vao, gl::Buffer& buffer, const std::vector<float>& positions) {
  vao.bind();
  buffer.data(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(std::max<std::size_t>(1, positions.size()) * sizeof(float)),
              positions.empty() ? nullptr : positions.data());
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
  gl::checkError("uploadPositions");
}

std::vector<std::uint8_t> roiTriangles(const RoiTexels& roi) {
  std::vector<std::uint8_t> out(roi.triangle_roi.size());
  for (std::size_t t = 0; t < out.size(); ++t) out[t] = roi.triangle_roi[t] >= 0 ? 1 : 0;
  return out;
}

bool frontFacing(const scene::PosedGeometry& geometry, std::uint32_t triangle, const Eigen::Vector3d& d) {
  const auto& t = geometry.triangles[triangle];
  const Eigen::Vector3d a = geometry.positions[t[0]].cast<double>();
  const Eigen::Vector3d n = (geometry.positions[t[1]].cast<double>() - a).cross(geometry.positions[t[2]].cast<double>() - a);
  return n.dot(d) < 0.0;
}

Eigen::Vector2f hitUv(const RoiTexels& roi, std::uint32_t triangle, float b1, float b2) {
  const auto& uv = roi.triangle_uv[triangle];
  return (1.0f - b1 - b2) * uv[0] + b1 * uv[1] + b2 * uv[2];
}

}  // namespace hnav::nbv::detail
