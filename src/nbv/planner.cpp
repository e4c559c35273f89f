// The greedy next-best-view loop of thesis ch. 6.4.6: utility maps per articulation candidate, the best cells
// checked with sampled orientations, the best view committed, until no view gains.

#include "hnav/nbv/planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "hnav/core/error.hpp"
#include "hnav/core/progress.hpp"
#include "hnav/nbv/observable.hpp"
#include "planner_state.hpp"
#include "view_cull.hpp"

namespace hnav::nbv {

// Metres between the cells checked per candidate (so that they are not all next to one maximum).
constexpr double kCheckSpacing = 0.25;
// Radians: a camera towards a panorama centre closer than this to one towards an earlier centre is not checked
// (a quarter of NBVcam's field of view; the sampled directions cover the sphere besides).
constexpr double kCentreDirectionSpacing = 0.2;

namespace {

// The best view of a step so far, with what bounds the rest.
struct Search {
  std::optional<NbvStep> best;     // the best view gaining at least `floor` texels
  Cell cell;
  std::optional<NbvStep> reserve;  // the best view gaining fewer: taken only when no view reaches the floor
  Cell reserve_cell;
  std::size_t floor = 0;           // texels: NbvOptions::gain_floor of the unseen (observable) texels
  NbvStepTimes times;
  std::size_t unseen = 0;  // texels not observed yet: no view gains more
  int new_panoramas = -1;  // first panoramas the step may still render (−1: any number)
  double factor = 0.0;     // gain_factor

  // Whether a view of path + articulation cost `cost` cannot beat the best, even seeing every unseen texel.
  bool beaten(double cost) const {
    return best && factor * static_cast<double>(unseen) - cost <= best->utility;
  }
};

}  // namespace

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
  std::size_t observed = 0;  // texels committed so far
  Eigen::Vector2d start = Eigen::Vector2d::Zero();
  std::optional<ObservableTexels> observable;
  std::size_t unseen_observable = 0;  // observable texels not observed yet (with `observable`)
  TexelObservations seen;             // the committed observations (as the back end holds them)
  std::map<const detail::StateData*, detail::LiveTriangles> live;  // per state: live triangles of this step

  // The live region triangles of state d against the committed observations (built once per step).
  const detail::LiveTriangles& liveAt(const detail::StateData& d) {
    auto it = live.find(&d);
    if (it == live.end()) it = live.emplace(&d, detail::LiveTriangles(d.geometry, d.roi, seen)).first;
    return it->second;
  }

  // IG of each camera at state d (Alg. 6.4). With NbvOptions::cull_views the views that cannot gain (no live
  // region triangle's front face in their frustum) get 0 without being rendered.
  std::vector<std::size_t> viewGains(Search& s, detail::StateData& d, const std::vector<scene::CameraModel>& cameras) {
    if (!options.cull_views) {
      s.times.views += cameras.size();
      return backend->gains(d, cameras);
    }
    const detail::LiveTriangles& triangles = liveAt(d);
    std::vector<scene::CameraModel> kept;
    std::vector<std::size_t> where;
    for (std::size_t c = 0; c < cameras.size(); ++c) {
      if (!triangles.mayGain(cameras[c])) continue;
      kept.push_back(cameras[c]);
      where.push_back(c);
    }
    std::vector<std::size_t> out(cameras.size(), 0);
    if (!kept.empty()) {
      const std::vector<std::size_t> g = backend->gains(d, kept);
      for (std::size_t k = 0; k < kept.size(); ++k) out[where[k]] = g[k];
    }
    s.times.views += kept.size();
    s.times.culled += cameras.size() - kept.size();
    return out;
  }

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
      std::vector<Eigen::Vector3d> towards;
      for (const Eigen::Vector3d& c : d.centres) {
        if ((c - eye).norm() <= 1e-6) continue;
        const Eigen::Vector3d dir = (c - eye).normalized();
        bool near = false;
        for (const Eigen::Vector3d& t : towards) near = near || std::acos(std::clamp(t.dot(dir), -1.0, 1.0)) < kCentreDirectionSpacing;
        if (near) continue;
        towards.push_back(dir);
        out.push_back(options.camera(lookAlong(eye, dir)));
      }
      for (const Eigen::Vector3d& dir : sampled) out.push_back(options.camera(lookAlong(eye, dir)));
    }
    return out;
  }

  // Takes camera c of `cameras` (at `cell` of state d, with gains) as the best view when it beats it.
  void consider(Search& s, int a, double p, const detail::StateData& d, const std::vector<scene::CameraModel>& cameras,
                const std::vector<std::size_t>& gains, std::size_t c, double cost, double art,
                std::uint32_t estimated, Cell cell, bool fallback) const {
    if (gains[c] < options.min_gain) return;
    const double u = s.factor * static_cast<double>(gains[c]) - cost;
    const bool small = gains[c] < s.floor;
    std::optional<NbvStep>& slot = small ? s.reserve : s.best;
    if (slot && u <= slot->utility) return;
    slot = NbvStep{};
    NbvStep& b = *slot;
    b.articulation = a;
    b.p = p;
    b.state = d.state;
    b.camera = cameras[c];
    b.gain = gains[c];
    b.estimated_gain = estimated;
    b.articulation_cost = art;
    b.path_cost = cost - art;
    b.utility = u;
    b.fallback = fallback;
    (small ? s.reserve_cell : s.cell) = cell;
  }

  // One articulation candidate (object a moved to p; a < 0: the current state): its utility map, then Alg. 6.4 at
  // its checked cells. Skipped where the gain bound shows that no view of it can beat the best so far.
  void evaluateCandidate(Search& s, int a, double p) {
    scene::ArticulationState state = current;
    if (a >= 0) state.p[static_cast<std::size_t>(a)] = p;
    Stopwatch part;
    detail::StateData& d = stateData(state);
    s.times.states += part.wallSeconds();
    ++s.times.candidates;
    const double art = articulationCost(current, state, options.candidates.articulation);
    if (s.beaten(art)) {
      ++s.times.skipped;
      return;
    }
    part.restart();
    CandidateUtility cu{a, a >= 0 ? p : 0.0, state, {}, d.centres, candidateCost(d, art)};
    s.times.paths += part.wallSeconds();
    float cheapest = std::numeric_limits<float>::infinity();
    for (std::size_t i = 0; i < cu.cost.size(); ++i) cheapest = std::min(cheapest, cu.cost[i]);
    if (!std::isfinite(cheapest) || s.beaten(cheapest)) {
      ++s.times.skipped;
      return;
    }
    part.restart();
    schedulePanoramas(s, d);
    cu.map = backend->utility(d, cu.cost);
    d.deferred.assign(d.deferred.size(), 0);
    s.times.utility += part.wallSeconds();
    part.restart();
    const auto w = static_cast<std::size_t>(frame.width);
    for (std::size_t index : checkedCells(cu.map)) {
      if (s.beaten(cu.cost[index])) continue;
      const Cell cell{static_cast<int>(index % w), static_cast<int>(index / w)};
      const std::vector<scene::CameraModel> cameras = cellCameras(d, cell);
      const std::vector<std::size_t> gains = viewGains(s, d, cameras);
      ++s.times.cells;
      for (std::size_t c = 0; c < cameras.size(); ++c) {
        consider(s, a, cu.p, d, cameras, gains, c, cu.cost[index], art, cu.map.gain[index], cell, false);
      }
    }
    s.times.checks += part.wallSeconds();
    last.push_back(std::move(cu));
  }

  // An empty search of this step: its floor and bound from the observations, `budget` first panoramas (−1: any).
  Search search(int budget) const {
    Search s;
    s.unseen = roi.texelCount() - std::min(observed, roi.texelCount());
    s.factor = options.utility.gain_factor;
    s.floor = static_cast<std::size_t>(
        std::ceil(options.gain_floor * static_cast<double>(observable ? unseen_observable : s.unseen)));
    s.new_panoramas = budget;
    return s;
  }

  // The ranked views of a step: the current state, then each object moved to each other candidate position (as
  // candidateStates()); a view that moves an object wins only by more than state_margin over the best that moves
  // none.
  void rank(Search& s) {
    last.clear();
    evaluateCandidate(s, -1, 0.0);
    const Search stay = s;  // the best views that move nothing
    for (std::size_t a = 0; a < current.p.size(); ++a) {
      for (double p : options.candidates.positions) {
        if (p != current.p[a]) evaluateCandidate(s, static_cast<int>(a), p);
      }
    }
    const auto keep = [&](std::optional<NbvStep>& slot, Cell& cell, const std::optional<NbvStep>& still, Cell at) {
      if (slot && still && slot->articulation >= 0 && still->utility >= slot->utility - options.state_margin) {
        slot = still;
        cell = at;
      }
    };
    keep(s.best, s.cell, stay.best, stay.cell);
    keep(s.reserve, s.reserve_cell, stay.reserve, stay.reserve_cell);
  }

  // Marks the centres of d whose first panorama no longer fits the step's budget deferred (they are not rendered
  // now) and counts the panoramas the utility map will render.
  void schedulePanoramas(Search& s, detail::StateData& d) const {
    const std::size_t n = d.centres.size();
    d.silent.resize(n, 0);
    d.drawn.resize(n, 0);
    d.deferred.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
      if (d.silent[i]) continue;
      if (!d.drawn[i]) {
        if (s.new_panoramas == 0) {
          d.deferred[i] = 1;
          ++s.times.deferred;
          continue;
        }
        if (s.new_panoramas > 0) --s.new_panoramas;
        d.drawn[i] = 1;
      }
      ++s.times.panoramas;
    }
  }

  void fallback(Search& s);

  // The floor cell of world x, y (clamped to the grid).
  Cell cellAt(const Eigen::Vector2d& xy) const {
    const int x = static_cast<int>(std::floor((xy.x() - frame.origin.x()) / frame.resolution));
    const int y = static_cast<int>(std::floor((xy.y() - frame.origin.y()) / frame.resolution));
    return {std::clamp(x, 0, frame.width - 1), std::clamp(y, 0, frame.height - 1)};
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
  m.seen = m.backend->observations();
}

NbvPlanner::~NbvPlanner() = default;

std::optional<NbvStep> NbvPlanner::step() {
  Impl& m = *impl_;
  Stopwatch watch;
  Search s = m.search(m.options.new_panoramas > 0 ? m.options.new_panoramas : -1);
  m.rank(s);
  // No ranked view reaches the floor: the witness views may; else the best smaller view of either.
  if (!s.best) m.fallback(s);
  if (!s.best && !s.reserve && s.times.deferred > 0) {
    // Nothing gains while first panoramas were put off: rank again with all of them (the witness views do not
    // depend on panoramas) before the loop may end.
    const NbvStepTimes so_far = s.times;
    s = m.search(-1);
    s.times = so_far;
    m.rank(s);
  }
  if (!s.best && s.reserve) {
    s.best = std::move(s.reserve);
    s.cell = s.reserve_cell;
  }
  if (!s.best) return std::nullopt;
  NbvStep& best = *s.best;
  detail::StateData& d = m.stateData(best.state);
  best.gain = m.backend->commit(d, best.camera);
  m.current = best.state;
  m.robot = d.floor.cellCentre(s.cell);
  m.seen = m.backend->observations();
  m.live.clear();  // built again from the new observations when next asked
  m.observed = m.seen.observedCount(m.roi);
  if (m.observable) m.unseen_observable = m.observable->count - m.observable->covered(m.seen);
  best.observed = m.observed;
  best.times = s.times;
  best.seconds = watch.wallSeconds();
  best.cpu_seconds = watch.cpuSeconds();
  ++m.steps;
  return std::move(s.best);
}

// The fallback of a step in which no ranked view reaches the gain floor: views from the witnesses of unseen
// observable texels, looking at the texel, in the loop's candidate state that moves the witness's objects (from
// the current state) and in the witness's own state; checked in batches of `fallback_views`, cheapest first,
// until one reaches the floor — all of them when none does (the best smaller view is then the step's choice).
void NbvPlanner::Impl::fallback(Search& s) {
  if (!options.fallback || !observable) return;
  struct View {
    detail::StateData* data;
    Cell cell;
    scene::CameraModel camera;
    double cost;
    double art;
  };
  std::map<std::vector<double>, Grid2D<float>> costs;  // per state: eq. 6.1's cost from the robot
  std::vector<View> views;
  Stopwatch part;
  for (const TexelWitness& w : observable->witnesses) {
    if (seen.observed[w.region][w.index]) continue;
    scene::ArticulationState moved = current;
    for (std::size_t a = 0; a < moved.p.size() && a < w.state.size(); ++a) {
      if (w.state[a] != 0.0) moved.p[a] = w.state[a];
    }
    std::vector<scene::ArticulationState> tried{moved};
    if (w.state != moved.p) {
      tried.push_back(current);
      tried.back().p = w.state;
    }
    for (const scene::ArticulationState& state : tried) {
      detail::StateData& d = stateData(state);
      const double art = articulationCost(current, state, options.candidates.articulation);
      auto it = costs.find(state.p);
      if (it == costs.end()) it = costs.emplace(state.p, candidateCost(d, art)).first;
      const Cell cell = cellAt(w.eye.head<2>());
      const float cost = it->second(cell.x, cell.y);
      if (std::isfinite(cost)) views.push_back({&d, cell, options.camera(lookAlong(w.eye, w.point - w.eye)), cost, art});
    }
  }
  s.times.paths += part.wallSeconds();
  part.restart();
  std::stable_sort(views.begin(), views.end(), [](const View& a, const View& b) { return a.cost < b.cost; });
  // Witnesses share eyes: of the views from one eye in one state, those looking nearly the same way are one.
  std::vector<View> distinct;
  for (const View& v : views) {
    bool same = false;
    for (const View& k : distinct) {
      same = same || (k.data == v.data && (k.camera.pose.translation() - v.camera.pose.translation()).norm() < 1e-9 &&
                      k.camera.pose.linear().col(2).dot(v.camera.pose.linear().col(2)) > std::cos(kCentreDirectionSpacing));
      if (same) break;
    }
    if (!same) distinct.push_back(v);
  }
  views.swap(distinct);
  const auto batch = static_cast<std::size_t>(options.fallback_views);
  for (std::size_t first = 0; first < views.size() && !s.best; first += batch) {
    const std::size_t end = std::min(views.size(), first + batch);
    std::map<detail::StateData*, std::vector<std::size_t>> by_state;
    for (std::size_t i = first; i < end; ++i) by_state[views[i].data].push_back(i);
    for (const auto& [d, members] : by_state) {
      std::vector<scene::CameraModel> cameras;
      for (std::size_t i : members) cameras.push_back(views[i].camera);
      const std::vector<std::size_t> gains = viewGains(s, *d, cameras);
      s.times.fallback_views += cameras.size();
      int a = -1;
      for (std::size_t o = 0; o < d->state.p.size(); ++o) {
        if (d->state.p[o] != current.p[o]) a = static_cast<int>(o);
      }
      for (std::size_t c = 0; c < cameras.size(); ++c) {
        const View& v = views[members[c]];
        consider(s, a, a >= 0 ? d->state.p[static_cast<std::size_t>(a)] : 0.0, *d, cameras, gains, c, v.cost, v.art, 0,
                 v.cell, true);
      }
    }
  }
  s.times.checks += part.wallSeconds();
}

void NbvPlanner::setObservable(const ObservableTexels& observable) {
  impl_->observable = observable;
  impl_->unseen_observable = observable.count - observable.covered(impl_->backend->observations());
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

std::vector<std::uint8_t> NbvPlanner::mayGain(const scene::ArticulationState& state,
                                              const std::vector<scene::CameraModel>& cameras) {
  const detail::LiveTriangles& live = impl_->liveAt(impl_->stateData(state));
  std::vector<std::uint8_t> out;
  for (const scene::CameraModel& c : cameras) out.push_back(live.mayGain(c) ? 1 : 0);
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

Cell NbvPlanner::cellOf(const Eigen::Vector2d& xy) const { return impl_->cellAt(xy); }

}  // namespace hnav::nbv
