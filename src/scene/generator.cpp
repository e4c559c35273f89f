// Procedural kitchens and apartments with hinged doors and drawers as keyframed articulations.

#include "hnav/scene/generator.hpp"

#include <cmath>
#include <optional>
#include <random>

#include "hnav/core/error.hpp"
#include "primitives.hpp"

namespace hnav::scene {
namespace {

constexpr double kPanel = 0.02;  // board thickness, metres
constexpr double kGap = 0.002;   // gap between a front and its carcass, metres

Eigen::Affine3d translation(double x, double y, double z) {
  return Eigen::Affine3d(Eigen::Translation3d(x, y, z));
}

class Builder {
 public:
  Builder(const GeneratorOptions& options) : options_(options), rng_(options.seed) {
    scene_.nodes.push_back(Node{"Scene", -1, {}, Eigen::Affine3d::Identity(), {}, 0});
  }

  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }

  // The material named `name` (created on first use). With textures on, a pattern gives it a seeded texture
  // (tinted by `colour` for wood, tiles and fabric; white diffuse, so the texture carries the colour) and the
  // way boxes of it get texture coordinates.
  int material(const std::string& name, const Eigen::Vector3f& colour,
               std::optional<TexturePattern> pattern = std::nullopt, detail::BoxUv uv = {}) {
    for (std::size_t i = 0; i < scene_.materials.size(); ++i) {
      if (scene_.materials[i].name == name) return static_cast<int>(i);
    }
    Material m{name, colour, -1};
    if (options_.textures && pattern) {
      const std::uint64_t texture_seed = options_.seed * 1000003ull + scene_.textures.size();
      scene_.textures.push_back(proceduralTexture(*pattern, texture_seed, options_.texture_size, colour / colour.maxCoeff()));
      scene_.textures.back().name = name;
      m.texture = static_cast<int>(scene_.textures.size()) - 1;
      m.diffuse = Eigen::Vector3f::Ones();
    } else {
      uv = {};
    }
    scene_.materials.push_back(m);
    uv_.push_back(uv.fit || uv.metres_per_repeat > 0.0 ? uv : detail::BoxUv{1.0, false});
    return static_cast<int>(scene_.materials.size() - 1);
  }

  int node(const std::string& name, int parent, const Eigen::Affine3d& local) {
    const int index = static_cast<int>(scene_.nodes.size());
    scene_.nodes.push_back(Node{name, parent, {}, local, {}, 0});
    scene_.nodes[static_cast<std::size_t>(parent)].children.push_back(index);
    return index;
  }

  // Adds an axis-aligned box [lo, hi] (node frame) to the node's mesh, creating the mesh with `material`.
  void box(int node_index, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, int material_index) {
    Node& n = scene_.nodes[static_cast<std::size_t>(node_index)];
    if (n.meshes.empty()) {
      n.meshes.push_back(static_cast<int>(scene_.meshes.size()));
      scene_.meshes.push_back(Mesh{n.name, {}, {}, {}, material_index, {}, {}});
    }
    Mesh& mesh = scene_.meshes[static_cast<std::size_t>(n.meshes.front())];
    // Every box gets texture coordinates (those of the mesh's material), so a mesh has them for all vertices.
    detail::appendBox(mesh, translation(0.5 * (lo.x() + hi.x()), 0.5 * (lo.y() + hi.y()), 0.5 * (lo.z() + hi.z())),
                      0.5 * (hi - lo), uv_[static_cast<std::size_t>(mesh.material)]);
  }

  void animate(const std::string& name, int node_index, const KeyframeChannel& channel) {
    Articulation a;
    a.name = name;
    a.type = ArticulationType::kNodeAnimation;
    a.lower = 0.0;
    a.upper = 1.0;
    a.channels.push_back(channel);
    a.channels.back().node = node_index;
    scene_.articulations.push_back(a);
  }

  // A hinged door of size w × h whose hinge is the vertical line at the node origin; it opens outward (−y).
  void hingedDoor(const std::string& name, int parent, const Eigen::Vector3d& hinge, double w, double h,
                  bool hinge_left, int material_index) {
    const int door = node(name, parent, translation(hinge.x(), hinge.y(), hinge.z()));
    const double x0 = hinge_left ? 0.0 : -w;
    box(door, {x0, -kPanel, 0.0}, {x0 + w, 0.0, h}, material_index);
    const double angle = options_.door_angle_deg * M_PI / 180.0 * (hinge_left ? -1.0 : 1.0);
    KeyframeChannel channel;
    channel.rotations.emplace_back(0.0, Eigen::Quaterniond::Identity());
    channel.rotations.emplace_back(0.5, Eigen::Quaterniond(Eigen::AngleAxisd(0.5 * angle, Eigen::Vector3d::UnitZ())));
    channel.rotations.emplace_back(1.0, Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ())));
    animate(name, door, channel);
  }

  // A cupboard with its open front at y = 0 (local), x ∈ [0, w], depth d, height h; closed by a hinged door
  // or a drawer, with a region of interest inside.
  void cupboard(int index, int parent, const Eigen::Affine3d& pose, double w, double d, double h) {
    const std::string id = std::to_string(index);
    const int wood = material("wood", {0.62f, 0.45f, 0.30f}, TexturePattern::kWood, {0.6, false});
    const int front = material("front", {0.85f, 0.82f, 0.74f}, TexturePattern::kWood, {0.8, false});
    const int red = material("target", {0.9f, 0.1f, 0.1f});
    const int carcass = node("cupboard_" + id, parent, pose);
    box(carcass, {0, 0, 0}, {w, d, kPanel}, wood);
    box(carcass, {0, 0, h - kPanel}, {w, d, h}, wood);
    box(carcass, {0, 0, kPanel}, {kPanel, d, h - kPanel}, wood);
    box(carcass, {w - kPanel, 0, kPanel}, {w, d, h - kPanel}, wood);
    box(carcass, {kPanel, d - kPanel, kPanel}, {w - kPanel, d, h - kPanel}, wood);
    const double s = std::min({0.12, 0.4 * w, 0.4 * h});
    if (integer(0, 2) < 2) {  // two thirds: a hinged door
      const bool left = integer(0, 1) == 0;
      hingedDoor("door_" + id, carcass, {left ? 0.0 : w, -kGap, 0.0}, w, h, left, front);
      const int target = node("target_" + id, carcass, Eigen::Affine3d::Identity());
      const double cx = uniform(kPanel + 0.5 * s, w - kPanel - 0.5 * s);
      box(target, {cx - 0.5 * s, 0.5 * d - 0.5 * s, kPanel}, {cx + 0.5 * s, 0.5 * d + 0.5 * s, kPanel + s}, red);
    } else {  // a drawer sliding out by 80 % of the depth, its region of interest riding along
      const int drawer = node("drawer_" + id, carcass, Eigen::Affine3d::Identity());
      const double x0 = kPanel + kGap;
      const double x1 = w - kPanel - kGap;
      const double z0 = kPanel + kGap;
      const double z1 = h - kPanel - kGap;
      const double inner = d - 2.0 * kPanel;
      box(drawer, {x0 - kPanel, -kPanel - kGap, 0.0}, {x1 + kPanel, -kGap, h}, front);  // front panel
      box(drawer, {x0, 0.0, z0}, {x1, inner, z0 + kPanel}, wood);                     // bottom
      box(drawer, {x0, 0.0, z0 + kPanel}, {x0 + kPanel, inner, 0.5 * z1}, wood);      // left side
      box(drawer, {x1 - kPanel, 0.0, z0 + kPanel}, {x1, inner, 0.5 * z1}, wood);      // right side
      box(drawer, {x0 + kPanel, inner - kPanel, z0 + kPanel}, {x1 - kPanel, inner, 0.5 * z1}, wood);  // back
      const int target = node("target_" + id, drawer, Eigen::Affine3d::Identity());
      const double zs = std::min(s, 0.5 * z1 - z0 - kPanel - 0.01);
      box(target, {0.5 * w - 0.5 * s, 0.5 * inner - 0.5 * s, z0 + kPanel}, {0.5 * w + 0.5 * s, 0.5 * inner + 0.5 * s, z0 + kPanel + zs}, red);
      KeyframeChannel channel;
      channel.positions.emplace_back(0.0, Eigen::Vector3d::Zero());
      channel.positions.emplace_back(1.0, Eigen::Vector3d(0.0, -0.8 * d, 0.0));
      animate("drawer_" + id, drawer, channel);
    }
  }

  // Floor box (top at z = 0), the FloorProjection camera surface 1 mm above it, and walls on three sides.
  void room(double x0, double x1, double depth, double wall_height) {
    const int grey = material("floor", {0.7f, 0.7f, 0.7f}, TexturePattern::kTiles, {1.2, false});
    const int plaster = material("wall", {0.92f, 0.92f, 0.88f}, TexturePattern::kWallpaper, {1.0, false});
    // The camera surface lies 1 mm above the floor, so it is the floor one sees: tiled like it.
    const int surface = material("floorProjection", {0.64f, 0.64f, 0.64f}, TexturePattern::kTiles, {1.2, false});
    const int floor = node("floor", 0, Eigen::Affine3d::Identity());
    box(floor, {x0, 0.0, -0.02}, {x1, depth, 0.0}, grey);
    const int projection = node("FloorProjection", 0, Eigen::Affine3d::Identity());
    box(projection, {x0 + 0.05, 0.05, 0.001}, {x1 - 0.05, depth - 0.05, 0.0015}, surface);
    const int walls = node("walls", 0, Eigen::Affine3d::Identity());
    box(walls, {x0 - 0.1, depth, 0.0}, {x1 + 0.1, depth + 0.1, wall_height}, plaster);
    box(walls, {x0 - 0.1, 0.0, 0.0}, {x0, depth, wall_height}, plaster);
    box(walls, {x1, 0.0, 0.0}, {x1 + 0.1, depth, wall_height}, plaster);
  }

  void camera(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
    const Eigen::Vector3d forward = (target - eye).normalized();
    const Eigen::Vector3d z = -forward;  // Assimp cameras look along −z of their node
    const Eigen::Vector3d x = Eigen::Vector3d::UnitZ().cross(z).normalized();
    Eigen::Affine3d local = Eigen::Affine3d::Identity();
    local.linear().col(0) = x;
    local.linear().col(1) = z.cross(x);
    local.linear().col(2) = z;
    local.translation() = eye;
    const int n = node("Camera", 0, local);
    Camera c;
    c.name = "Camera";
    c.node = n;
    c.horizontal_fov = 70.0 * M_PI / 180.0;
    c.aspect = 4.0 / 3.0;
    c.near = 0.05;
    c.far = 50.0;
    scene_.cameras.push_back(c);
  }

  void kitchen() {
    const int count = integer(options_.min_cupboards, options_.max_cupboards);
    std::vector<double> widths;
    double length = 0.0;
    for (int i = 0; i < count; ++i) {
      widths.push_back(uniform(0.4, 0.65));
      length += widths.back();
    }
    const double depth = 3.0;
    const double x_end = length + uniform(0.8, 1.5);
    room(0.0, x_end, depth, 2.4);
    const double counter_depth = 0.58;
    double x = 0.0;
    for (int i = 0; i < count; ++i) {
      cupboard(i, 0, translation(x, depth - counter_depth, 0.0), widths[static_cast<std::size_t>(i)], counter_depth, 0.8);
      x += widths[static_cast<std::size_t>(i)];
    }
    // Wall cupboards above the counter on a seeded share of the slots.
    for (int i = 0; i < count; ++i) {
      if (integer(0, 1) == 0) continue;
      double wx = 0.0;
      for (int k = 0; k < i; ++k) wx += widths[static_cast<std::size_t>(k)];
      cupboard(count + i, 0, translation(wx, depth - 0.35, 1.45), widths[static_cast<std::size_t>(i)], 0.35, 0.6);
    }
    table(0.5 * x_end, 1.2);
    camera({0.5 * x_end, 0.2, 1.6}, {0.5 * x_end, depth - 0.3, 0.5});
  }

  void table(double x, double y) {
    const int wood = material("wood", {0.62f, 0.45f, 0.30f}, TexturePattern::kWood, {0.6, false});
    const int t = node("table", 0, translation(x, y, 0.0));
    const double a = uniform(0.35, 0.5);
    const double b = uniform(0.3, 0.45);
    box(t, {-a, -b, 0.72}, {a, b, 0.75}, wood);
    for (int sx = -1; sx <= 1; sx += 2) {
      for (int sy = -1; sy <= 1; sy += 2) {
        box(t, {sx * (a - 0.05) - 0.025, sy * (b - 0.05) - 0.025, 0.0}, {sx * (a - 0.05) + 0.025, sy * (b - 0.05) + 0.025, 0.72}, wood);
      }
    }
  }

  // Posters and low bookcases along a wall's interior face at coordinate `face` of axis 1 − `along` (items stand
  // 1 cm proud of it, towards `inward` = ±1), seeded sizes and gaps, within [a, b] along axis `along`.
  void wallItems(int along, double face, double inward, double a, double b) {
    double at = a + uniform(0.1, 0.4);
    while (true) {
      const bool books = integer(0, 2) == 0;
      const double width = books ? uniform(0.6, 1.0) : uniform(0.35, 0.7);
      if (at + width > b) break;
      const double bottom = books ? 0.0 : uniform(0.15, 0.45);
      const double height = books ? uniform(0.6, 0.9) : uniform(0.35, 0.6);
      const std::string name = (books ? "books_" : "poster_") + std::to_string(items_++);
      const int m = material(name, {1.0f, 1.0f, 1.0f}, books ? TexturePattern::kBooks : TexturePattern::kPoster,
                             {0.0, true});
      const int item = node(name, 0, Eigen::Affine3d::Identity());
      const double n0 = inward > 0.0 ? face : face - 0.01;
      Eigen::Vector3d lo(at, at, bottom);
      Eigen::Vector3d hi(at + width, at + width, bottom + height);
      lo[1 - along] = n0;
      hi[1 - along] = n0 + 0.01;
      box(item, lo, hi, m);
      at += width + uniform(0.15, 0.6);
    }
  }

  void apartment() {
    const int rooms = options_.rooms;
    const double depth = 3.5;
    std::vector<double> edges{0.0};
    for (int r = 0; r < rooms; ++r) edges.push_back(edges.back() + uniform(2.8, 4.0));
    room(0.0, edges.back(), depth, 2.4);
    const int plaster = material("wall", {0.92f, 0.92f, 0.88f}, TexturePattern::kWallpaper, {1.0, false});
    const int front = material("front", {0.85f, 0.82f, 0.74f}, TexturePattern::kWood, {0.8, false});
    int index = 0;
    door_y_.assign(1, depth);  // the first room's left wall is the outer wall: no door
    for (int r = 0; r < rooms; ++r) {
      const double x0 = edges[static_cast<std::size_t>(r)];
      const double x1 = edges[static_cast<std::size_t>(r) + 1];
      if (r > 0) {  // internal wall at x0 with a hinged room door
        const int wall = node("wall_" + std::to_string(r), 0, translation(x0, 0.0, 0.0));
        const double door_y = uniform(0.6, depth - 1.6);
        door_y_.push_back(door_y);
        box(wall, {-0.05, 0.0, 0.0}, {0.05, door_y, 2.4}, plaster);
        box(wall, {-0.05, door_y + 0.9, 0.0}, {0.05, depth, 2.4}, plaster);
        box(wall, {-0.05, door_y, 2.05}, {0.05, door_y + 0.9, 2.4}, plaster);
        // The door leaf lies in the wall plane (a rotation of the frame maps the builder's −y opening to +x).
        Eigen::Affine3d frame = translation(x0 - 0.05, door_y + 0.9 - kGap, 0.0);
        frame.rotate(Eigen::AngleAxisd(-0.5 * M_PI, Eigen::Vector3d::UnitZ()));
        const int mount = node("doorframe_" + std::to_string(r), 0, frame);
        hingedDoor("roomdoor_" + std::to_string(r), mount, {0.0, 0.0, 0.0}, 0.9 - 2.0 * kGap, 2.0, true, front);
      }
      const double w = uniform(0.5, 0.8);
      cupboard_x_.push_back(x0 + uniform(0.2, x1 - x0 - w - 0.2));
      cupboard(index++, 0, translation(cupboard_x_.back(), depth - 0.5, 0.0), w, 0.5, uniform(0.7, 1.8));
      Eigen::Affine3d side = translation(x1 - 0.1, uniform(0.5, 1.2), 0.0);
      side.rotate(Eigen::AngleAxisd(0.5 * M_PI, Eigen::Vector3d::UnitZ()));  // against the right wall, front facing −x
      cupboard(index++, 0, side, uniform(0.45, 0.7), 0.45, uniform(0.6, 1.0));
    }
    table(0.5 * (edges[0] + edges[1]), 1.5);
    if (options_.closed) {  // the front wall, with posters and bookcases on every wall
      const int walls = scene_.findNode("walls");
      box(walls, {edges.front() - 0.1, -0.1, 0.0}, {edges.back() + 0.1, 0.0, 2.4}, plaster);
      for (int r = 0; r < rooms; ++r) {
        const double x0 = edges[static_cast<std::size_t>(r)];
        const double x1 = edges[static_cast<std::size_t>(r) + 1];
        wallItems(0, 0.0, 1.0, x0 + 0.1, x1 - 0.1);
        wallItems(0, depth, -1.0, x0 + 0.1, cupboard_x_[static_cast<std::size_t>(r)] - 0.05);
        wallItems(1, x0 + (r == 0 ? 0.0 : 0.05), 1.0, 0.1, door_y_[static_cast<std::size_t>(r)] - 0.05);
      }
      const int rug = material("rug", {0.8f, 0.5f, 0.4f}, TexturePattern::kFabric, {0.5, false});
      const int carpet = node("rug", 0, Eigen::Affine3d::Identity());
      const double cx = 0.5 * (edges.front() + edges.back());
      box(carpet, {cx - 0.8, 0.8, 0.0}, {cx + 0.8, depth - 1.2, 0.004}, rug);
    }
    camera({0.5 * edges.back(), -1.5, 3.0}, {0.5 * edges.back(), 0.5 * depth, 0.3});
  }

  Scene finish() {
    scene_.classify();
    scene_.validate();
    return std::move(scene_);
  }

 private:
  GeneratorOptions options_;
  std::mt19937_64 rng_;
  Scene scene_;
  std::vector<detail::BoxUv> uv_;     // texture coordinates of boxes, per material
  int items_ = 0;                     // posters and bookcases so far
  std::vector<double> cupboard_x_;    // apartment: left edge of each room's back-wall cupboard
  std::vector<double> door_y_;        // apartment: y of the door in each room's left wall (depth: none)
};

}  // namespace

bool GeneratorOptions::isValid(std::string* why) const {
  std::string reason;
  if (min_cupboards < 1 || max_cupboards < min_cupboards || max_cupboards > 20) {
    reason = "need 1 <= min_cupboards <= max_cupboards <= 20";
  } else if (rooms < 1 || rooms > 10) {
    reason = "rooms must lie in 1..10";
  } else if (!(door_angle_deg > 0.0 && door_angle_deg < 180.0)) {
    reason = "door_angle_deg must lie in (0, 180)";
  } else if (texture_size < 16 || texture_size > 4096) {
    reason = "texture_size must lie in 16..4096 pixels";
  }
  if (why != nullptr) *why = reason;
  return reason.empty();
}

SceneKind GeneratorOptions::parseKind(const std::string& text) {
  if (text == "kitchen") return SceneKind::kKitchen;
  if (text == "apartment") return SceneKind::kApartment;
  throw InputError("--kind", "must be kitchen or apartment, not '" + text + "'");
}

Scene generateScene(const GeneratorOptions& options) {
  std::string why;
  if (!options.isValid(&why)) throw InputError("generator options", why);
  Builder builder(options);
  if (options.kind == SceneKind::kKitchen) {
    builder.kitchen();
  } else {
    builder.apartment();
  }
  return builder.finish();
}

}  // namespace hnav::scene
