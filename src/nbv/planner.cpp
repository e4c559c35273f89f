// The greedy next-best-view loop of thesis ch. 6.4.6: utility maps per articulation candidate, the best cells
// checked with sampled orientations, the best view committed, until no view gains.

#include "hnav/nbv/planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "hnav/core/error.hpp"
#include "hnav/core/progress.hpp"
#include "planner_state.hpp"

namespace hnav::nbv {

NbvOptions::NbvOptions() {
  candidates.positions = {0.0, 1.0};
  // Gains are texels × gain_factor (1 cm texels × 1e-4: 0.1–1 for a good view); opening a door must cost less
  // than what it uncovers, so c(p_prev, p) is 0.05 + 0.1 · |Δp| metres of path here.
  candidates.articulation.fixed = 0.05;
  candidates.articulation.per_unit = 0.1;
  candidates.obstacles.cells = 128;
  texels.texel_size = 0.01;
  panorama.face_size = 256;
  panorama.width = 512;
  panorama.camera_height = 0.55;
}

bool NbvOptions::isValid(std::string* why) const {
  if (!checkRange(camera_height_min, -100.0, 100.0, "camera_height_min", why)) return false;
  if (!checkRange(camera_height_max, camera_height_min, 100.0, "camera_height_max (≥ camera_height_min)", why)) {
    return false;
  }
  if (!checkRange(camera_heights, 1, 16, "camera_heights", why)) return false;
  if (!checkRange(camera_width, 8, 4096, "camera_width", why)) return false;
  if (!checkRange(camera_aspect, 0.1, 10.0, "camera_aspect", why)) return false;
  if (!checkRange(orientations, 0, 4096, "orientations", why)) return false;
  if (!checkRange(max_elevation, 0.0, 0.5 * M_PI, "max_elevation", why)) return false;
  if (!checkRange(checked_cells, 1, 1024, "checked_cells", why)) return false;
  if (!checkRange(static_cast<double>(min_gain), 1.0, 1e12, "min_gain", why)) return false;
  if (!checkRange(max_steps, 1, 100000, "max_steps", why)) return false;
  if (start && (!checkRange(start->x(), -1e6, 1e6, "start x", why) || !checkRange(start->y(), -1e6, 1e6, "start y", why))) {
    return false;
  }
  return candidates.isValid(why) && texels.isValid(why) && panorama.isValid(why) && utility.isValid(why);
}

scene::CameraModel NbvOptions::camera(const Eigen::Isometry3d& pose) const {
  scene::CameraModel c;
  c.pose = pose;
  c.width = camera_width;
  c.height = std::max(1, static_cast<int>(std::lround(camera_width / camera_aspect)));
  c.fx = c.fy = 0.5 * camera_width / std::tan(0.5 * utility.horizontal_fov);
  c.cx = 0.5 * c.width - 0.5;
  c.cy = 0.5 * c.height - 0.5;
  c.near = 0.01;
  c.far = panorama.far;
  return c;
}

nlohmann::json NbvStep::toJson() const {
  const Eigen::Vector3d t = camera.pose.translation();
  const Eigen::Quaterniond q(camera.pose.linear());
  return {{"articulation", articulation},
          {"p", p},
          {"state", state.p},
          {"position_m", {t.x(), t.y(), t.z()}},
          {"orientation_xyzw", {q.x(), q.y(), q.z(), q.w()}},
          {"gain_texels", gain},
          {"estimated_gain_pixels", estimated_gain},
          {"path_cost_m", path_cost},
          {"articulation_cost", articulation_cost},
          {"utility", utility},
          {"observed_texels", observed},
          {"seconds", seconds}};
}

std::vector<Eigen::Vector3d> sampleDirections(int count, double max_elevation) {
  std::vector<Eigen::Vector3d> out;
  const double band = std::sin(max_elevation);
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < count; ++i) {
    const double z = band * (1.0 - 2.0 * (i + 0.5) / count);
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    out.emplace_back(r * std::cos(golden * i), r * std::sin(golden * i), z);
  }
  return out;
}

Eigen::Isometry3d lookAlong(const Eigen::Vector3d& eye, const Eigen::Vector3d& direction) {
  const Eigen::Vector3d z = direction.normalized();
  Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ());
  if (x.norm() < 1e-9) x = Eigen::Vector3d::UnitX();
  x.normalize();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear().col(0) = x;
  pose.linear().col(1) = z.cross(x);
  pose.linear().col(2) = z;
  pose.translation() = eye;
  return pose;
}

// Metres between the cells checked per candidate (so that they are not all next to one maximum).
constexpr double kCheckSpacing = 0.25;

struct NbvPlanner::Impl {
  scene::Scene scene;
  NbvOptions options;
  std::vector<detail::MovingPart> parts;
  std::map<std::vector<double>, std::unique_ptr<detail::StateData>> states;
  std::unique_ptr<detail::ViewBackend> backend;
  RoiTexels roi;
  MapFrame frame;
  scene::ArticulationState current;
  Eigen::Vector2d robot = Eigen::Vector2d::Zero();
  std::vector<CandidateUtility> last;
  std::string implementation = "cpu";
  std::string note;
  int steps = 0;
  Eigen::Vector2d start = Eigen::Vector2d::Zero();

  // Geometry, grids and maps of a state; the cost map needs the back end (absent only for the first state).
  detail::StateData& stateData(const scene::ArticulationState& state) {
    auto it = states.find(state.p);
    if (it != states.end()) return *it->second;
    auto d = std::make_unique<detail::StateData>();
    d->state = state;
    d->geometry = scene::poseScene(scene, state);
    d->roi = buildRoiTexels(scene, d->geometry, options.texels);
    if (!roi.grids.empty()) {
      for (std::size_t r = 0; r < roi.grids.size(); ++r) {
        if (d->roi.grids[r].size != roi.grids[r].size) {
          throw InputError("scene", "region '" + roi.grids[r].name + "' changes its texel grid with the articulation");
        }
      }
    }
    d->floor = obstacleMap(scene, state, options.candidates.obstacles);
    if (backend) d->cost_map = backend->costMap(d->floor, options.candidates.cost);
    d->surface_z = detail::cameraSurfaceHeights(scene, d->geometry, d->floor);
    d->centres = detail::panoramaCentres(*d, parts);
    return *states.emplace(state.p, std::move(d)).first->second;
  }

  // Cost of eq. 6.1 per cell for a candidate: dist from the robot + articulation cost, +inf off camera surfaces.
  Grid2D<float> candidateCost(detail::StateData& d, double articulation_cost) {
    const Grid2D<float> dist = backend->distances(d, detail::nearestFreeCell(d.cost_map, d.floor, robot));
    Grid2D<float> cost(dist.width(), dist.height(), std::numeric_limits<float>::infinity());
    for (std::size_t i = 0; i < cost.size(); ++i) {
      if (std::isfinite(dist[i]) && !std::isnan(d.surface_z[i])) cost[i] = dist[i] + static_cast<float>(articulation_cost);
    }
    return cost;
  }

  // The cells Alg. 6.4 checks, each at least kCheckSpacing from the ones taken before: the best `checked_cells` by
  // estimated gain (far cells the cost would rank low), by U among cells with a gain, and by U among all (the
  // cheapest views).
  std::vector<std::size_t> checkedCells(const UtilityMap& map) const {
    std::vector<std::size_t> by_utility;
    for (std::size_t i = 0; i < map.utility.size(); ++i) {
      if (std::isfinite(map.utility[i])) by_utility.push_back(i);
    }
    std::vector<std::size_t> by_gain = by_utility;
    std::sort(by_utility.begin(), by_utility.end(), [&](std::size_t i, std::size_t j) {
      return map.utility[i] != map.utility[j] ? map.utility[i] > map.utility[j] : i < j;
    });
    std::sort(by_gain.begin(), by_gain.end(), [&](std::size_t i, std::size_t j) {
      return map.gain[i] != map.gain[j] ? map.gain[i] > map.gain[j] : i < j;
    });
    const auto w = static_cast<std::size_t>(frame.width);
    const double spacing = kCheckSpacing / frame.resolution;
    std::vector<std::size_t> taken;
    const auto take = [&](const std::vector<std::size_t>& order, bool gaining) {
      int added = 0;
      for (std::size_t i : order) {
        if (added >= options.checked_cells) break;
        if (gaining && map.gain[i] == 0) continue;
        bool near = false;
        for (std::size_t j : taken) {
          const double dx = static_cast<double>(i % w) - static_cast<double>(j % w);
          const double dy = static_cast<double>(i / w) - static_cast<double>(j / w);
          near = near || std::hypot(dx, dy) < spacing;
        }
        if (near) continue;
        taken.push_back(i);
        ++added;
      }
    };
    take(by_gain, true);
    take(by_utility, true);
    take(by_utility, false);
    return taken;
  }

  // The cameras checked at a cell: each height × (towards each panorama centre, then the sampled directions).
  std::vector<scene::CameraModel> cellCameras(const detail::StateData& d, Cell cell) const {
    std::vector<scene::CameraModel> out;
    const Eigen::Vector2d xy = d.floor.cellCentre(cell);
    const std::vector<Eigen::Vector3d> sampled = sampleDirections(options.orientations, options.max_elevation);
    for (int k = 0; k < options.camera_heights; ++k) {
      const double f = options.camera_heights == 1 ? 0.5 : static_cast<double>(k) / (options.camera_heights - 1);
      const double h = options.camera_height_min + f * (options.camera_height_max - options.camera_height_min);
      const Eigen::Vector3d eye(xy.x(), xy.y(), d.surface_z(cell.x, cell.y) + h);
      for (const Eigen::Vector3d& c : d.centres) {
        if ((c - eye).norm() > 1e-6) out.push_back(options.camera(lookAlong(eye, c - eye)));
      }
      for (const Eigen::Vector3d& dir : sampled) out.push_back(options.camera(lookAlong(eye, dir)));
    }
    return out;
  }
};

NbvPlanner::NbvPlanner(const scene::Scene& scene, const NbvOptions& options, gl::Context* context)
    : impl_(std::make_unique<Impl>()) {
  requireValid(options, "nbv options");
  if (scene.semantic.regions_of_interest.empty()) throw InputError("scene", "has no region of interest (target*/roi*)");
  if (scene.semantic.camera_surfaces.empty()) throw InputError("scene", "has no camera surface (FloorProjection*)");
  Impl& m = *impl_;
  m.scene = scene;
  m.options = options;
  m.options.panorama.camera_height = 0.5 * (options.camera_height_min + options.camera_height_max);
  m.parts = detail::movingParts(m.scene);
  m.current = scene::ArticulationState::uniform(m.scene, 0.0);
  detail::StateData& first = m.stateData(m.current);
  m.roi = first.roi;
  if (m.roi.texelCount() == 0) throw InputError("scene", "its regions of interest have no texels");
  m.frame.origin = first.floor.origin;
  m.frame.resolution = first.floor.resolution;
  m.frame.width = first.floor.obstacles.width();
  m.frame.height = first.floor.obstacles.height();
  if (context != nullptr) {
    try {
      m.backend = detail::makeGlBackend(*context, m.scene, m.options, m.frame, first);
      m.implementation = "gl";
    } catch (const gl::GlUnavailable& e) {
      m.note = std::string("CPU references instead of the GL kernels: ") + e.what();
    }
  }
  if (!m.backend) m.backend = detail::makeCpuBackend(m.scene, m.options, m.frame, m.roi);
  first.cost_map = m.backend->costMap(first.floor, m.options.candidates.cost);
  if (options.start) {
    m.robot = *options.start;
  } else {
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    int n = 0;
    for (int y = 0; y < m.frame.height; ++y) {
      for (int x = 0; x < m.frame.width; ++x) {
        if (!std::isnan(first.surface_z(x, y)) && std::isfinite(first.cost_map.cost(x, y))) {
          sum += first.floor.cellCentre({x, y});
          ++n;
        }
      }
    }
    if (n == 0) throw InputError("scene", "no free floor cell lies on a camera surface");
    m.robot = first.floor.cellCentre(detail::nearestFreeCell(first.cost_map, first.floor, sum / n));
  }
  m.start = m.robot;
}

NbvPlanner::~NbvPlanner() = default;

std::optional<NbvStep> NbvPlanner::step() {
  Impl& m = *impl_;
  Stopwatch watch;
  std::vector<std::pair<int, double>> moves{{-1, 0.0}};
  for (std::size_t a = 0; a < m.current.p.size(); ++a) {
    for (double p : m.options.candidates.positions) {
      if (p != m.current.p[a]) moves.emplace_back(static_cast<int>(a), p);
    }
  }
  // (candidateStates() lists the same states in the same order)
  std::optional<NbvStep> best;
  scene::ArticulationState best_state;
  Cell best_cell;
  m.last.clear();
  const auto factor = m.options.utility.gain_factor;
  for (const auto& [a, p] : moves) {
    scene::ArticulationState state = m.current;
    if (a >= 0) state.p[static_cast<std::size_t>(a)] = p;
    detail::StateData& d = m.stateData(state);
    const double art = articulationCost(m.current, state, m.options.candidates.articulation);
    CandidateUtility cu{a, a >= 0 ? p : 0.0, state, {}, d.centres, m.candidateCost(d, art)};
    cu.map = m.backend->utility(d, cu.cost);
    const std::vector<std::size_t> checked = m.checkedCells(cu.map);
    for (std::size_t index : checked) {
      const Cell cell{static_cast<int>(index % static_cast<std::size_t>(m.frame.width)),
                      static_cast<int>(index / static_cast<std::size_t>(m.frame.width))};
      const std::vector<scene::CameraModel> cameras = m.cellCameras(d, cell);
      const std::vector<std::size_t> gains = m.backend->gains(d, cameras);
      for (std::size_t c = 0; c < cameras.size(); ++c) {
        if (gains[c] < m.options.min_gain) continue;
        const double cost = cu.cost[index];
        const double u = factor * static_cast<double>(gains[c]) - cost;
        if (best && u <= best->utility) continue;
        best = NbvStep{};
        best->articulation = a;
        best->p = cu.p;
        best->state = state;
        best->camera = cameras[c];
        best->gain = gains[c];
        best->estimated_gain = cu.map.gain[index];
        best->articulation_cost = art;
        best->path_cost = cost - art;
        best->utility = u;
        best_cell = cell;
      }
    }
    m.last.push_back(std::move(cu));
  }
  if (!best) return std::nullopt;
  detail::StateData& d = m.stateData(best->state);
  best->gain = m.backend->commit(d, best->camera);
  m.current = best->state;
  m.robot = d.floor.cellCentre(best_cell);
  best->observed = m.backend->observations().observedCount(m.roi);
  best->seconds = watch.wallSeconds();
  ++m.steps;
  return best;
}

std::vector<NbvStep> NbvPlanner::run(const std::function<void(const NbvStep&)>& each) {
  std::vector<NbvStep> steps;
  while (impl_->steps < impl_->options.max_steps) {
    std::optional<NbvStep> s = step();
    if (!s) break;
    if (each) each(*s);
    steps.push_back(std::move(*s));
  }
  return steps;
}

const RoiTexels& NbvPlanner::roi() const { return impl_->roi; }
TexelObservations NbvPlanner::observations() const { return impl_->backend->observations(); }
const std::vector<CandidateUtility>& NbvPlanner::lastUtilities() const { return impl_->last; }
const scene::ArticulationState& NbvPlanner::state() const { return impl_->current; }
Eigen::Vector2d NbvPlanner::robot() const { return impl_->robot; }
const MapFrame& NbvPlanner::frame() const { return impl_->frame; }
const std::string& NbvPlanner::implementation() const { return impl_->implementation; }
const std::string& NbvPlanner::note() const { return impl_->note; }
const NbvOptions& NbvPlanner::options() const { return impl_->options; }
const scene::Scene& NbvPlanner::scene() const { return impl_->scene; }

GridMask NbvPlanner::cameraCells(const scene::ArticulationState& state) {
  const detail::StateData& d = impl_->stateData(state);
  GridMask out(impl_->frame.width, impl_->frame.height, 0);
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i] = !std::isnan(d.surface_z[i]) && std::isfinite(d.cost_map.cost[i]) ? 1 : 0;
  }
  return out;
}

std::vector<std::size_t> NbvPlanner::gains(const scene::ArticulationState& state,
                                           const std::vector<scene::CameraModel>& cameras) {
  return impl_->backend->gains(impl_->stateData(state), cameras);
}

}  // namespace hnav::nbv

namespace hnav::nbv {

std::vector<scene::CameraModel> NbvPlanner::camerasAt(const scene::ArticulationState& state, Cell cell) {
  return impl_->cellCameras(impl_->stateData(state), cell);
}

std::vector<scene::ArticulationState> NbvPlanner::candidateStates(const scene::ArticulationState& from) const {
  std::vector<scene::ArticulationState> out{from};
  for (std::size_t a = 0; a < from.p.size(); ++a) {
    for (double p : impl_->options.candidates.positions) {
      if (p == from.p[a]) continue;
      out.push_back(from);
      out.back().p[a] = p;
    }
  }
  return out;
}

Grid2D<float> NbvPlanner::startDistances(const scene::ArticulationState& state) {
  detail::StateData& d = impl_->stateData(state);
  return impl_->backend->distances(d, detail::nearestFreeCell(d.cost_map, d.floor, impl_->start));
}

const scene::PosedGeometry& NbvPlanner::geometry(const scene::ArticulationState& state) {
  return impl_->stateData(state).geometry;
}

const RoiTexels& NbvPlanner::roiAt(const scene::ArticulationState& state) { return impl_->stateData(state).roi; }

const Grid2D<float>& NbvPlanner::surfaceHeights(const scene::ArticulationState& state) {
  return impl_->stateData(state).surface_z;
}

Cell NbvPlanner::cellOf(const Eigen::Vector2d& xy) const {
  const MapFrame& f = impl_->frame;
  const int x = static_cast<int>(std::floor((xy.x() - f.origin.x()) / f.resolution));
  const int y = static_cast<int>(std::floor((xy.y() - f.origin.y()) / f.resolution));
  return {std::clamp(x, 0, f.width - 1), std::clamp(y, 0, f.height - 1)};
}

}  // namespace hnav::nbv
