// Articulation states, node poses and world-space triangles (CPU skinning for bones).

#include "hnav/scene/pose.hpp"

#include <algorithm>
#include <cmath>

#include "hnav/core/error.hpp"

namespace hnav::scene {
namespace {

// Index of the last key at or before t (0 when t precedes all keys) and the blend towards the next key.
template <typename Key>
std::pair<std::size_t, double> bracket(const std::vector<Key>& keys, double t) {
  if (keys.size() == 1 || t <= keys.front().first) return {0, 0.0};
  if (t >= keys.back().first) return {keys.size() - 1, 0.0};
  const auto it = std::upper_bound(keys.begin(), keys.end(), t,
                                   [](double value, const Key& key) { return value < key.first; });
  const auto i = static_cast<std::size_t>(it - keys.begin()) - 1;
  const double span = keys[i + 1].first - keys[i].first;
  return {i, span > 0.0 ? (t - keys[i].first) / span : 0.0};
}

Eigen::Vector3d sample(const std::vector<std::pair<double, Eigen::Vector3d>>& keys, double t) {
  const auto [i, s] = bracket(keys, t);
  if (s == 0.0) return keys[i].second;
  return (1.0 - s) * keys[i].second + s * keys[i + 1].second;
}

Eigen::Quaterniond sample(const std::vector<std::pair<double, Eigen::Quaterniond>>& keys, double t) {
  const auto [i, s] = bracket(keys, t);
  if (s == 0.0) return keys[i].second;
  return keys[i].second.slerp(s, keys[i + 1].second);
}

}  // namespace

Eigen::Affine3d evaluateChannel(const KeyframeChannel& channel, double t, const Eigen::Affine3d& rest) {
  Eigen::Matrix3d rotation;
  Eigen::Matrix3d scaling;
  rest.computeRotationScaling(&rotation, &scaling);
  const Eigen::Vector3d position = channel.positions.empty() ? Eigen::Vector3d(rest.translation())
                                                             : sample(channel.positions, t);
  const Eigen::Quaterniond orientation =
      channel.rotations.empty() ? Eigen::Quaterniond(rotation) : sample(channel.rotations, t).normalized();
  const Eigen::Vector3d scale = channel.scalings.empty() ? Eigen::Vector3d(scaling.diagonal())
                                                         : sample(channel.scalings, t);
  Eigen::Affine3d result = Eigen::Affine3d::Identity();
  result.translate(position);
  result.rotate(orientation);
  result.scale(scale);
  return result;
}

namespace {

Eigen::Affine3d jointMotion(const Articulation& a, double q) {
  Eigen::Affine3d motion = Eigen::Affine3d::Identity();
  if (a.type == ArticulationType::kPrismatic) {
    motion.translate(q * a.axis);
  } else {
    motion.rotate(Eigen::AngleAxisd(q, a.axis));
  }
  return a.origin * motion;
}

}  // namespace

ArticulationState ArticulationState::uniform(const Scene& scene, double value) {
  ArticulationState state;
  state.p.assign(scene.articulations.size(), std::clamp(value, 0.0, 1.0));
  return state;
}

void ArticulationState::set(const Scene& scene, const std::string& name, double value, const std::string& source) {
  const int index = scene.findArticulation(name);
  if (index < 0) {
    std::string known;
    for (const auto& a : scene.articulations) known += (known.empty() ? "" : ", ") + a.name;
    throw InputError(source, "no articulation '" + name + "' (known: " + (known.empty() ? "none" : known) + ")");
  }
  if (!(value >= 0.0 && value <= 1.0)) throw InputError(source, "p of '" + name + "' must lie in [0, 1]");
  if (p.size() != scene.articulations.size()) p.resize(scene.articulations.size(), 0.0);
  p[static_cast<std::size_t>(index)] = value;
}

void ArticulationState::parseAndSet(const Scene& scene, const std::string& assignment) {
  const auto eq = assignment.rfind('=');
  if (eq == std::string::npos || eq == 0) throw InputError("--articulate", "expected NAME=P, got '" + assignment + "'");
  double value = 0.0;
  bool whole = false;
  try {
    std::size_t used = 0;
    value = std::stod(assignment.substr(eq + 1), &used);
    whole = used == assignment.size() - eq - 1;
  } catch (const std::exception&) {
    whole = false;
  }
  if (!whole) throw InputError("--articulate", "expected a number after '=' in '" + assignment + "'");
  set(scene, assignment.substr(0, eq), value);
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> PosedGeometry::bounds() const {
  if (positions.empty()) return {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  Eigen::Vector3f lo = positions.front();
  Eigen::Vector3f hi = positions.front();
  for (const auto& p : positions) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return {lo.cast<double>(), hi.cast<double>()};
}

std::vector<Eigen::Affine3d> nodeWorldTransforms(const Scene& scene, const ArticulationState& state) {
  if (state.p.size() != scene.articulations.size()) {
    throw InputError("articulation state", "has " + std::to_string(state.p.size()) + " values for " +
                                               std::to_string(scene.articulations.size()) + " articulations");
  }
  std::vector<Eigen::Affine3d> local(scene.nodes.size());
  for (std::size_t i = 0; i < scene.nodes.size(); ++i) local[i] = scene.nodes[i].local;
  for (std::size_t k = 0; k < scene.articulations.size(); ++k) {
    const Articulation& a = scene.articulations[k];
    const double value = a.valueAt(state.p[k]);
    for (const KeyframeChannel& channel : a.channels) {
      const auto n = static_cast<std::size_t>(channel.node);
      local[n] = evaluateChannel(channel, value, scene.nodes[n].local);
    }
    if (a.node >= 0 && a.channels.empty()) local[static_cast<std::size_t>(a.node)] = jointMotion(a, value);
  }
  std::vector<Eigen::Affine3d> world(scene.nodes.size());
  for (std::size_t i = 0; i < scene.nodes.size(); ++i) {
    const int parent = scene.nodes[i].parent;
    world[i] = parent < 0 ? local[i] : world[static_cast<std::size_t>(parent)] * local[i];
  }
  return world;
}

PosedGeometry poseScene(const Scene& scene, const ArticulationState& state) {
  const std::vector<Eigen::Affine3d> world = nodeWorldTransforms(scene, state);
  PosedGeometry out;
  out.textures = scene.textures;
  for (std::size_t n = 0; n < scene.nodes.size(); ++n) {
    const Node& node = scene.nodes[n];
    for (int m : node.meshes) {
      const Mesh& mesh = scene.meshes[static_cast<std::size_t>(m)];
      const auto base = static_cast<std::uint32_t>(out.positions.size());
      const Material material = mesh.material >= 0 ? scene.materials[static_cast<std::size_t>(mesh.material)] : Material{};
      const Eigen::Vector3f colour = material.diffuse;
      const bool textured = material.texture >= 0 && mesh.uvs.size() == mesh.positions.size();
      // Per-vertex blend of bone transforms (world ← mesh); vertices without weights follow the mesh's node.
      std::vector<Eigen::Matrix4d> blend;
      std::vector<double> weight_sum;
      if (!mesh.bones.empty()) {
        blend.assign(mesh.positions.size(), Eigen::Matrix4d::Zero());
        weight_sum.assign(mesh.positions.size(), 0.0);
        for (const Bone& bone : mesh.bones) {
          const Eigen::Matrix4d skin = world[static_cast<std::size_t>(bone.node)].matrix() * bone.offset;
          for (const auto& [v, w] : bone.weights) {
            blend[v] += static_cast<double>(w) * skin;
            weight_sum[v] += static_cast<double>(w);
          }
        }
      }
      for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
        Eigen::Matrix4d transform = world[n].matrix();
        if (!blend.empty() && weight_sum[v] > 1e-9) transform = blend[v] / weight_sum[v];
        const Eigen::Matrix3d linear = transform.topLeftCorner<3, 3>();
        const Eigen::Vector3d p = linear * mesh.positions[v].cast<double>() + transform.topRightCorner<3, 1>();
        Eigen::Vector3d normal = linear.inverse().transpose() * mesh.normals[v].cast<double>();
        if (normal.norm() > 0.0) normal.normalize();
        out.positions.push_back(p.cast<float>());
        out.normals.push_back(normal.cast<float>());
        out.colours.push_back(colour);
        out.object_ids.push_back(node.object_id);
        out.uvs.push_back(mesh.uvs.size() == mesh.positions.size() ? mesh.uvs[v] : Eigen::Vector2f::Zero());
        out.texture_ids.push_back(textured ? material.texture : -1);
      }
      for (const auto& t : mesh.triangles) out.triangles.push_back({base + t[0], base + t[1], base + t[2]});
    }
  }
  return out;
}

}  // namespace hnav::scene
