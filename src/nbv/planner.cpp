// The greedy next-best-view loop of thesis ch. 6.4.6: utility maps per articulation candidate, the best cells
// checked with sampled orientations, the best view committed, until no view gains.

#include "hnav/nbv/planner.hpp"

#include "hnav/core/error.hpp"
#include "hnav/core/progress.hpp"
#include "planner_impl.hpp"

namespace hnav::nbv {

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
  Impl::Search s = m.search(m.options.new_panoramas > 0 ? m.options.new_panoramas : -1);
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
