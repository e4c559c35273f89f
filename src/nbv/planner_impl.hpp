#pragma once
// Private to the next-best-view loop (planner*.cpp): the planner's state and the search of one step, shared by the
// step itself (planner.cpp) and the fallback to witness views (planner_fallback.cpp).

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hnav/core/error.hpp"
#include "hnav/core/progress.hpp"
#include "hnav/nbv/observable.hpp"
#include "hnav/nbv/planner.hpp"
#include "planner_state.hpp"
#include "view_cull.hpp"

namespace hnav::nbv {
namespace detail {

// Metres between the cells checked per candidate (so that they are not all next to one maximum).
inline constexpr double kCheckSpacing = 0.25;
// Radians: a camera towards a panorama centre closer than this to one towards an earlier centre is not checked
// (a quarter of NBVcam's field of view; the sampled directions cover the sphere besides).
inline constexpr double kCentreDirectionSpacing = 0.2;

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

}  // namespace detail

/// The planner's state: the scene, the states posed so far, the back end and what has been observed.
struct NbvPlanner::Impl {
  using Search = detail::Search;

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
    const double spacing = detail::kCheckSpacing / frame.resolution;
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
        for (const Eigen::Vector3d& t : towards) {
          near = near || std::acos(std::clamp(t.dot(dir), -1.0, 1.0)) < detail::kCentreDirectionSpacing;
        }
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

}  // namespace hnav::nbv
