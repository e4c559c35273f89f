// Pictures of a coverage plan: voxel cubes, covered / uncovered ROI, robot boxes and camera frusta at each pose.
#include "hnav/coverage/plan_render.hpp"

#include "hnav/core/error.hpp"
#include "hnav/core/io.hpp"
#include "hnav/scene/render.hpp"

#include <algorithm>
#include <cmath>

namespace hnav::coverage {
namespace {

const Eigen::Vector3f kCovered(0.1f, 0.8f, 0.15f), kUncovered(0.9f, 0.1f, 0.1f), kRobot(0.35f, 0.6f, 1.0f),
    kFrustum(1.0f, 0.85f, 0.1f);

/// Appends a box: `frame` places it (centre and axes, world), `half` its half edges (m).
void appendBox(scene::PosedGeometry& g, const Eigen::Isometry3d& frame, const Eigen::Vector3d& half,
               const Eigen::Vector3f& colour, std::uint32_t id) {
  for (int axis = 0; axis < 3; ++axis) {
    for (const double side : {-1.0, 1.0}) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[axis] = side;
      const auto base = static_cast<std::uint32_t>(g.positions.size());
      for (const auto& [su, sv] : {std::pair{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}}) {
        Eigen::Vector3d p = n.cwiseProduct(half);
        p[u] = su * half[u];
        p[v] = sv * half[v];
        g.positions.push_back((frame * p).cast<float>());
        g.normals.push_back((frame.linear() * n).cast<float>());
        g.colours.push_back(colour);
        g.object_ids.push_back(id);
        g.uvs.emplace_back(0.0f, 0.0f);
        g.texture_ids.push_back(-1);
      }
      // Counter-clockwise seen from outside.
      if (side > 0) {
        g.triangles.push_back({base, base + 1, base + 2});
        g.triangles.push_back({base, base + 2, base + 3});
      } else {
        g.triangles.push_back({base, base + 2, base + 1});
        g.triangles.push_back({base, base + 3, base + 2});
      }
    }
  }
}

/// A thin box along the segment a → b.
void appendSegment(scene::PosedGeometry& g, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double thickness,
                   const Eigen::Vector3f& colour, std::uint32_t id) {
  const Eigen::Vector3d d = b - a;
  if (d.norm() < 1e-9) return;
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  frame.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitX(), d.normalized()).toRotationMatrix();
  frame.translation() = (a + b) / 2;
  appendBox(g, frame, Eigen::Vector3d(d.norm() / 2, thickness / 2, thickness / 2), colour, id);
}

/// One collision shape as the box around it, in the world.
void appendShape(scene::PosedGeometry& g, const CollisionShape& shape, const Eigen::Isometry3d& link) {
  Eigen::Isometry3d frame = link * shape.origin;
  Eigen::Vector3d half = Eigen::Vector3d::Constant(shape.radius);
  switch (shape.kind) {
    case CollisionShape::Kind::Capsule: {
      const Eigen::Vector3d d = shape.b - shape.a;
      frame = Eigen::Isometry3d::Identity();
      frame.translation() = link * ((shape.a + shape.b) / 2);
      if (d.norm() > 1e-9) {
        frame.linear() = link.linear() * Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitX(), d.normalized()).toRotationMatrix();
      } else {
        frame.linear() = link.linear();
      }
      half.x() += d.norm() / 2;
      break;
    }
    case CollisionShape::Kind::Box: half = shape.size / 2; break;
    case CollisionShape::Kind::Sphere: break;
    case CollisionShape::Kind::Cylinder: half.z() = shape.size.z() / 2; break;
  }
  appendBox(g, frame, half, kRobot, 4);
}

/// A pinhole camera at `eye` looking at `target`, world z up (OpenCV axes: x right, y down, z forward).
scene::CameraModel lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const PlanRenderOptions& o) {
  scene::CameraModel c;
  const Eigen::Vector3d f = (target - eye).normalized();
  Eigen::Vector3d r = f.cross(Eigen::Vector3d::UnitZ());
  if (r.norm() < 1e-6) r = Eigen::Vector3d::UnitX();
  r.normalize();
  c.pose.linear().col(0) = r;
  c.pose.linear().col(1) = f.cross(r);
  c.pose.linear().col(2) = f;
  c.pose.translation() = eye;
  c.width = o.width;
  c.height = o.height;
  c.fx = c.fy = o.width / (2 * std::tan(o.fov / 2));
  c.cx = (o.width - 1) / 2.0;
  c.cy = (o.height - 1) / 2.0;
  c.near = 0.01;
  c.far = 1000;
  return c;
}

}  // namespace

bool PlanRenderOptions::isValid(std::string* why) const {
  if (width < 16 || width > 8192 || height < 16 || height > 8192) {
    if (why != nullptr) *why = "width and height must be in [16, 8192]";
    return false;
  }
  return checkRange(fov, 0.1, 3.0, "fov", why) && checkRange(cut_height, 0.0, 100.0, "cut_height", why) &&
         checkRange(frustum_depth, 0.0, 10.0, "frustum_depth", why) && camera.isValid(why);
}

nlohmann::json PlanRenderSummary::toJson() const {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& f : files) list.push_back(f.filename().string());
  return {{"renderer", renderer}, {"fallback_reason", fallback_reason}, {"files", list}};
}

scene::PosedGeometry planGeometry(const SceneMap& map, const CoveragePlan& plan, const RobotModel& model,
                                  const PlanRenderOptions& options, double max_height,
                                  const Eigen::Vector2d& open_towards) {
  requireValid(options, "plan render options");
  const VoxelMap& v = map.voxels;
  const double res = v.resolution();
  scene::PosedGeometry g;
  const Eigen::Vector3d half = Eigen::Vector3d::Constant(res / 2);
  const double top = std::max(res, (v.size().z() - 1) * res);
  // The occupied region above the floor layer (voxel indices), whose outer faces towards open_towards are opened.
  Eigen::Vector3i lo = v.size(), hi = Eigen::Vector3i::Constant(-1);
  const bool open_any = open_towards.x() != 0.0 || open_towards.y() != 0.0;
  for (std::size_t i = 0; open_any && i < v.voxelCount(); ++i) {
    if (!v.occupied(i) || v.voxelOf(i).z() == 0) continue;
    lo = lo.cwiseMin(v.voxelOf(i));
    hi = hi.cwiseMax(v.voxelOf(i));
  }
  const int band = std::max(1, static_cast<int>(std::ceil(0.2 / res - 1e-9)));
  const auto opened = [&](const Eigen::Vector3i& c) {
    for (int axis = 0; axis < 2; ++axis) {
      if (open_towards[axis] < 0 && c[axis] < lo[axis] + band) return true;
      if (open_towards[axis] > 0 && c[axis] > hi[axis] - band) return true;
    }
    return false;
  };
  for (std::size_t i = 0; i < v.voxelCount(); ++i) {
    if (!v.occupied(i)) continue;
    const Eigen::Vector3i c = v.voxelOf(i);
    if (c.z() * res > max_height) continue;
    if (open_any && !v.isRoi(i) && c.z() > 0 && opened(c)) continue;
    // Voxels with every neighbour occupied cannot be seen.
    bool buried = true;
    for (int axis = 0; axis < 3 && buried; ++axis) {
      for (const int step : {-1, 1}) {
        Eigen::Vector3i n = c;
        n[axis] += step;
        if (!v.inside(n) || !v.occupied(v.index(n))) buried = false;
      }
    }
    if (buried) continue;
    Eigen::Vector3f colour;
    std::uint32_t id = 1;
    if (v.isRoi(i)) {
      const bool covered = i < plan.covered_flags.size() && plan.covered_flags[i] != 0;
      colour = covered ? kCovered : kUncovered;
      id = covered ? 2 : 3;
    } else {
      const auto shade = static_cast<float>(0.5 + 0.4 * std::min(1.0, c.z() * res / top));
      colour = Eigen::Vector3f::Constant(shade);
    }
    appendBox(g, Eigen::Isometry3d(Eigen::Translation3d(v.centreOf(i))), half, colour, id);
  }
  const int camera_link = model.linkIndex(options.camera_link);
  if (camera_link < 0) throw InputError("--camera-link", "the robot has no link '" + options.camera_link + "'");
  const double tx = std::tan(options.camera.horizontal_fov / 2), ty = std::tan(options.camera.vertical_fov / 2);
  for (const PlannedPose& p : plan.poses) {
    const std::vector<Eigen::Isometry3d> in_root = model.linkPoses(p.q);
    const Eigen::Isometry3d root = p.camera * in_root[static_cast<std::size_t>(camera_link)].inverse();
    const std::vector<Eigen::Isometry3d> links = model.linkPoses(p.q, root);
    for (const CollisionShape& shape : model.collisionShapes()) {
      appendShape(g, shape, links[static_cast<std::size_t>(shape.link)]);
    }
    const double d = options.frustum_depth, thick = std::max(0.004, res / 8);
    const Eigen::Vector3d eye = p.camera.translation();
    Eigen::Vector3d corner[4];
    int k = 0;
    for (const auto& [sx, sy] : {std::pair{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}}) {
      corner[k++] = p.camera * Eigen::Vector3d(sx * tx * d, sy * ty * d, d);
    }
    for (k = 0; k < 4; ++k) {
      appendSegment(g, eye, corner[k], thick, kFrustum, 5);
      appendSegment(g, corner[k], corner[(k + 1) % 4], thick, kFrustum, 5);
    }
  }
  return g;
}

PlanRenderSummary renderPlan(const SceneMap& map, const CoveragePlan& plan, const RobotModel& model,
                             const PlanRenderOptions& options, const std::filesystem::path& dir) {
  requireValid(options, "plan render options");
  const VoxelMap& v = map.voxels;
  // The camera frames the occupied voxels above the floor layer up to `max_height` (the whole map when none).
  const auto frame = [&](const Eigen::Vector3d& direction, double max_height) {
    Eigen::AlignedBox3d box;
    for (std::size_t i = 0; i < v.voxelCount(); ++i) {
      const int z = v.voxelOf(i).z();
      if (v.occupied(i) && z > 0 && z * v.resolution() <= max_height) box.extend(v.centreOf(i));
    }
    if (box.isEmpty()) box.extend(v.origin()), box.extend(v.origin() + v.resolution() * v.size().cast<double>());
    const double radius = std::max(0.5, 0.5 * box.diagonal().norm());
    const double half_fov = options.fov / 2 * std::min(1.0, static_cast<double>(options.height) / options.width);
    return lookAt(box.center() + 1.1 * radius / std::sin(half_fov) * direction, box.center(), options);
  };
  scene::AutoRenderer renderer(options.renderer);
  PlanRenderSummary summary;
  summary.renderer = renderer.name();
  summary.fallback_reason = renderer.fallbackReason();
  scene::RenderSelection colour_only;
  colour_only.depth = false;
  struct View {
    const char* file;
    Eigen::Vector3d direction;  ///< from the centre towards the eye
    double max_height;
  };
  const View views[] = {{"overview.png", Eigen::Vector3d(-0.45, -0.8, 0.75).normalized(), std::numeric_limits<double>::infinity()},
                        {"cutaway.png", Eigen::Vector3d(0.0, -0.35, 1.0).normalized(), options.cut_height}};
  ensureDirectory(dir);
  for (const View& view : views) {
    const Eigen::Vector2d open_towards =
        std::isinf(view.max_height) ? Eigen::Vector2d(view.direction.head<2>()) : Eigen::Vector2d::Zero();
    renderer.setGeometry(planGeometry(map, plan, model, options, view.max_height, open_towards));
    const scene::RenderImages image = renderer.render(frame(view.direction, view.max_height), colour_only);
    writeFileAtomic(dir / view.file, scene::encodeColourPng(image));
    summary.files.push_back(dir / view.file);
  }
  return summary;
}

}  // namespace hnav::coverage
