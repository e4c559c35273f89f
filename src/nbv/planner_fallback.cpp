// The fallback of the next-best-view loop: when no ranked view reaches the gain floor, views from where unseen
// observable texels were found visible.

#include "hnav/core/progress.hpp"
#include "planner_impl.hpp"

namespace hnav::nbv {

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
                      k.camera.pose.linear().col(2).dot(v.camera.pose.linear().col(2)) > std::cos(detail::kCentreDirectionSpacing));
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

}  // namespace hnav::nbv
