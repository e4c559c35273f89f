// Voxelising a mesh scene into the planner's map: surface sampling, ROI by node / material / box, the floor
// layer, the 2D floor map, the start and the free-space flood fill.
#include "hnav/coverage/scene_map.hpp"

#include "hnav/core/distance_transform.hpp"
#include "hnav/core/error.hpp"
#include "hnav/scene/load.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <unordered_map>

namespace hnav::coverage {
namespace {

constexpr double kMaxVoxels = 4e8;

std::vector<double> parseNumbers(const std::string& text, const std::string& source) {
  std::vector<double> out;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    std::size_t used = 0;
    double value = 0;
    try {
      value = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || !std::isfinite(value)) {
      throw InputError(source, "'" + item + "' is not a finite number");
    }
    out.push_back(value);
  }
  return out;
}

/// Node indices of `roots` and every node below them.
std::vector<bool> withDescendants(const scene::Scene& scene, const std::vector<int>& roots) {
  std::vector<bool> in(scene.nodes.size(), false);
  for (int r : roots) in[static_cast<std::size_t>(r)] = true;
  for (std::size_t i = 0; i < scene.nodes.size(); ++i) {  // parents come before children
    const int p = scene.nodes[i].parent;
    if (p >= 0 && in[static_cast<std::size_t>(p)]) in[i] = true;
  }
  return in;
}

/// Per triangle of poseScene()'s output: the node and the material index, in poseScene()'s order.
void triangleOwners(const scene::Scene& scene, std::vector<int>& node, std::vector<int>& material) {
  for (std::size_t n = 0; n < scene.nodes.size(); ++n) {
    for (int m : scene.nodes[n].meshes) {
      const scene::Mesh& mesh = scene.meshes[static_cast<std::size_t>(m)];
      node.insert(node.end(), mesh.triangles.size(), static_cast<int>(n));
      material.insert(material.end(), mesh.triangles.size(), mesh.material);
    }
  }
}

/// Which triangles are ROI (true) by the selection's node and material rules, or the scene's own ROI nodes.
std::vector<bool> roiTriangles(const scene::Scene& scene, const RoiSelection& roi, const std::vector<int>& node,
                               const std::vector<int>& material) {
  std::vector<int> roots;
  if (roi.empty()) roots = scene.semantic.regions_of_interest;
  for (const std::string& name : roi.nodes) {
    const int i = scene.findNode(name);
    if (i < 0) throw InputError("--roi", "the scene has no node '" + name + "'");
    roots.push_back(i);
  }
  std::set<int> materials;
  for (const std::string& name : roi.materials) {
    bool found = false;
    for (std::size_t m = 0; m < scene.materials.size(); ++m) {
      if (scene.materials[m].name == name) {
        materials.insert(static_cast<int>(m));
        found = true;
      }
    }
    if (!found) throw InputError("--roi", "the scene has no material '" + name + "'");
  }
  const std::vector<bool> by_node = withDescendants(scene, roots);
  std::vector<bool> out(node.size(), false);
  for (std::size_t t = 0; t < node.size(); ++t) {
    out[t] = by_node[static_cast<std::size_t>(node[t])] || materials.count(material[t]) != 0;
  }
  return out;
}

/// Marks the voxels of triangle (a, b, c) occupied, sampling it at `step` metres; sample(index, point) per sample.
template <class Sample>
void sampleTriangle(VoxelMap& map, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                    double step, Sample&& sample) {
  const double longest = std::max({(b - a).norm(), (c - a).norm(), (c - b).norm()});
  const int n = std::max(1, static_cast<int>(std::ceil(longest / step)));
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n - i; ++j) {
      const Eigen::Vector3d p = a + (b - a) * (static_cast<double>(i) / n) + (c - a) * (static_cast<double>(j) / n);
      Eigen::Vector3i v = map.worldToVoxel(p);
      v = v.cwiseMax(Eigen::Vector3i::Zero()).cwiseMin(map.size() - Eigen::Vector3i::Ones());
      const std::size_t index = map.index(v);
      map.setState(index, VoxelState::kOccupied);
      sample(index, p);
    }
  }
}

}  // namespace

void RoiSelection::add(const std::string& rule) {
  const auto colon = rule.find(':');
  const std::string kind = rule.substr(0, colon), value = colon == std::string::npos ? "" : rule.substr(colon + 1);
  if (colon == std::string::npos || value.empty()) {
    throw InputError("--roi", "expected node:NAME, material:NAME or box:x0,y0,z0,x1,y1,z1, got '" + rule + "'");
  }
  if (kind == "node") {
    nodes.push_back(value);
  } else if (kind == "material") {
    materials.push_back(value);
  } else if (kind == "box") {
    const std::vector<double> v = parseNumbers(value, "--roi");
    if (v.size() != 6) throw InputError("--roi", "a box needs 6 numbers x0,y0,z0,x1,y1,z1");
    const Eigen::Vector3d lo(v[0], v[1], v[2]), hi(v[3], v[4], v[5]);
    if ((hi - lo).minCoeff() <= 0) throw InputError("--roi", "a box needs x0 < x1, y0 < y1, z0 < z1");
    boxes.emplace_back(lo, hi);
  } else {
    throw InputError("--roi", "unknown rule '" + kind + "' (node, material or box)");
  }
}

bool SceneMapOptions::isValid(std::string* why) const {
  if (up_axis != "x" && up_axis != "y" && up_axis != "z" && up_axis != "-x" && up_axis != "-y" && up_axis != "-z") {
    if (why != nullptr) *why = "up_axis must be x, y, z, -x, -y or -z";
    return false;
  }
  return checkRange(resolution, 0.005, 1.0, "resolution", why) && checkRange(headroom, 0.0, 10.0, "headroom", why) &&
         checkRange(robot_height, 0.0, 5.0, "robot_height", why, true);
}

Eigen::Matrix3d upAxisRotation(const std::string& up_axis) {
  using Eigen::AngleAxisd;
  using Eigen::Vector3d;
  if (up_axis == "z") return Eigen::Matrix3d::Identity();
  if (up_axis == "-z") return AngleAxisd(M_PI, Vector3d::UnitX()).toRotationMatrix();
  if (up_axis == "y") return AngleAxisd(M_PI / 2, Vector3d::UnitX()).toRotationMatrix();
  if (up_axis == "-y") return AngleAxisd(-M_PI / 2, Vector3d::UnitX()).toRotationMatrix();
  if (up_axis == "x") return AngleAxisd(-M_PI / 2, Vector3d::UnitY()).toRotationMatrix();
  if (up_axis == "-x") return AngleAxisd(M_PI / 2, Vector3d::UnitY()).toRotationMatrix();
  throw InputError("--up-axis", "expected x, y, z, -x, -y or -z, got '" + up_axis + "'");
}

SceneMap voxeliseScene(const scene::Scene& scene, const scene::ArticulationState& state, const RoiSelection& roi,
                       const SceneMapOptions& options, const std::optional<Eigen::Vector2d>& start) {
  requireValid(options, "scene map options");
  const Eigen::Matrix3d turn = upAxisRotation(options.up_axis);
  const scene::PosedGeometry posed = scene::poseScene(scene, state);
  if (posed.triangles.empty()) throw InputError(scene.source, "the scene has no triangles");
  std::vector<int> node, material;
  triangleOwners(scene, node, material);
  const std::vector<bool> is_roi = roiTriangles(scene, roi, node, material);
  const std::vector<bool> is_floor = withDescendants(scene, scene.semantic.floor);
  std::vector<Eigen::Vector3d> points(posed.positions.size());
  Eigen::AlignedBox3d bounds, floor_bounds;
  for (std::size_t i = 0; i < points.size(); ++i) {
    points[i] = turn * posed.positions[i].cast<double>();
    if (!points[i].allFinite()) throw InputError(scene.source, "a vertex is not finite");
    bounds.extend(points[i]);
  }
  for (std::size_t t = 0; t < posed.triangles.size(); ++t) {
    if (!is_floor[static_cast<std::size_t>(node[t])]) continue;
    for (std::uint32_t v : posed.triangles[t]) floor_bounds.extend(points[v]);
  }
  const double res = options.resolution;
  const double floor_z = floor_bounds.isEmpty() ? bounds.min().z() : floor_bounds.max().z();  // what the feet stand on
  const Eigen::Vector3d origin(bounds.min().x() - res, bounds.min().y() - res, floor_z - res / 2);
  const Eigen::Vector3d top(bounds.max().x() + res, bounds.max().y() + res, bounds.max().z() + options.headroom);
  const Eigen::Vector3d extent = ((top - origin) / res).array().ceil();
  if (extent.prod() > kMaxVoxels) throw InputError(scene.source, "too many voxels at this resolution");
  SceneMap out;
  out.source = scene.source;
  out.voxels = VoxelMap(origin, res, extent.cast<int>().cwiseMax(Eigen::Vector3i::Constant(2)));
  // ROI triangles first, then the others; per ROI voxel the mean of each kind's samples, so that a voxel whose
  // ROI surface shares it with another surface (a door just in front of a target) knows which side is covered.
  struct Samples {
    Eigen::Vector3d roi = Eigen::Vector3d::Zero(), other = Eigen::Vector3d::Zero();
    int roi_count = 0, other_count = 0;
  };
  std::unordered_map<std::size_t, Samples> samples;
  for (const bool roi_pass : {true, false}) {
    for (std::size_t t = 0; t < posed.triangles.size(); ++t) {
      const auto& tri = posed.triangles[t];
      const bool roi_here = is_roi[t] && !is_floor[static_cast<std::size_t>(node[t])];
      if (roi_here != roi_pass) continue;
      sampleTriangle(out.voxels, points[tri[0]], points[tri[1]], points[tri[2]], res / 3,
                     [&](std::size_t index, const Eigen::Vector3d& p) {
                       if (roi_pass) {
                         Samples& s = samples[index];
                         s.roi += p;
                         ++s.roi_count;
                       } else if (const auto it = samples.find(index); it != samples.end()) {
                         it->second.other += p;
                         ++it->second.other_count;
                       }
                     });
    }
  }
  for (const auto& [i, s] : samples) {
    if (out.voxels.voxelOf(i).z() == 0) continue;  // the floor layer is filtered out
    out.voxels.setRoi(i, true);
    const Eigen::Vector3d towards = s.other / std::max(1, s.other_count) - s.roi / s.roi_count;
    if (s.other_count > 0 && towards.norm() > res / 10) out.voxels.setOccluder(i, towards);
  }
  for (std::size_t i = 0; i < out.voxels.voxelCount(); ++i) {
    if (!out.voxels.occupied(i) || out.voxels.voxelOf(i).z() == 0) continue;
    for (const Eigen::AlignedBox3d& box : roi.boxes) {
      if (box.contains(out.voxels.centreOf(i))) out.voxels.setRoi(i, true);
    }
  }
  if (out.voxels.counts().roi == 0) throw InputError(scene.source, "the region of interest holds no voxels");
  finishSceneMap(out, options, start);
  return out;
}

SceneMap loadSceneMap(const std::filesystem::path& path, const std::vector<std::string>& articulations,
                      const RoiSelection& roi, const SceneMapOptions& options,
                      const std::optional<Eigen::Vector2d>& start) {
  const std::string ext = path.extension().string();
  if (ext == ".bt" || ext == ".ot") {
    if (!articulations.empty()) throw InputError("--articulate", "an OctoMap has no articulations");
    return loadOctomap(path, roi, options, start);
  }
  const scene::Scene s = scene::loadScene(path);
  scene::ArticulationState state = scene::ArticulationState::uniform(s);
  for (const std::string& a : articulations) {
    if (a.rfind("*=", 0) != 0) {
      state.parseAndSet(s, a);
      continue;
    }
    // "*=P": the value is checked as for the first articulation, then given to all.
    if (s.articulations.empty()) throw InputError("--articulate", "the scene has no articulations");
    scene::ArticulationState first = state;
    first.parseAndSet(s, s.articulations.front().name + a.substr(1));
    state = scene::ArticulationState::uniform(s, first.p.front());
  }
  return voxeliseScene(s, state, roi, options, start);
}

void finishSceneMap(SceneMap& map, const SceneMapOptions& options, const std::optional<Eigen::Vector2d>& start) {
  VoxelMap& v = map.voxels;
  const double res = v.resolution();
  MapMetadata meta;
  meta.resolution = res;
  meta.origin = Pose2{v.origin().x(), v.origin().y(), 0.0};
  map.floor = OccupancyGrid(v.size().x(), v.size().y(), meta, OccupancyGrid::kUnknown);
  const int top = std::min(v.size().z() - 1, static_cast<int>(std::ceil(options.robot_height / res)));
  for (int y = 0; y < v.size().y(); ++y) {
    for (int x = 0; x < v.size().x(); ++x) {
      std::int8_t cell = v.occupied(v.index({x, y, 0})) ? OccupancyGrid::kFree : OccupancyGrid::kUnknown;
      for (int z = 1; z <= top; ++z) {
        if (v.occupied(v.index({x, y, z}))) cell = OccupancyGrid::kOccupied;
      }
      map.floor.cells()(x, y) = cell;
    }
  }
  Cell start_cell{-1, -1};
  if (start) {
    if (!start->allFinite()) throw InputError("--start", "not a finite position");
    const auto c = map.floor.worldToCell(*start);
    if (!c) throw InputError("--start", "outside the scene's floor");
    if (!map.floor.isFree(*c)) throw InputError("--start", "not on free floor (an obstacle or no floor there)");
    start_cell = *c;
    map.start = *start;
  } else {
    const Grid2D<float> clearance = euclideanDistanceTransform(map.floor.obstacleMask());
    float best = -1;
    for (int y = 0; y < map.floor.height(); ++y) {
      for (int x = 0; x < map.floor.width(); ++x) {
        if (map.floor.isFree({x, y}) && clearance(x, y) > best) {
          best = clearance(x, y);
          start_cell = {x, y};
        }
      }
    }
    if (best < 0) throw InputError(map.source, "the scene has no free floor");
    map.start = map.floor.cellToWorld(start_cell);
  }
  v.floodFillFree(v.index({start_cell.x, start_cell.y, 1}));
}

}  // namespace hnav::coverage
