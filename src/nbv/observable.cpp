// Observable region-of-interest texels by exhaustive sampling of camera positions (Embree), and the exhaustive
// ground-truth utility map (thesis Fig. 6.5) compared with the estimate of Alg. 6.6.

#include "hnav/nbv/observable.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "hnav/core/error.hpp"
#include "hnav/scene/render.hpp"
#include "view_geometry.hpp"

namespace hnav::nbv {

bool ObservableOptions::isValid(std::string* why) const {
  return checkRange(stride, 1, 1024, "stride", why) && checkRange(heights, 1, 16, "heights", why) &&
         checkRange(far, 0.0, 1e6, "far", why, true);
}

double ObservableTexels::fraction() const { return total == 0 ? 0.0 : static_cast<double>(count) / total; }

std::size_t ObservableTexels::covered(const TexelObservations& observed) const {
  std::size_t n = 0;
  for (std::size_t r = 0; r < observable.size() && r < observed.observed.size(); ++r) {
    for (std::size_t i = 0; i < observable[r].size() && i < observed.observed[r].size(); ++i) {
      n += observable[r][i] && observed.observed[r][i] ? 1 : 0;
    }
  }
  return n;
}

double ObservableTexels::coverage(const TexelObservations& observed) const {
  return count == 0 ? 1.0 : static_cast<double>(covered(observed)) / count;
}

nlohmann::json ObservableTexels::toJson() const {
  return {{"observable_texels", count}, {"texels", total}, {"observable_fraction", fraction()},
          {"camera_positions", positions}};
}

namespace {

// A texel's centre on its triangle: world point and the triangle's front normal.
struct TexelPoint {
  std::size_t region = 0;
  std::size_t index = 0;
  Eigen::Vector3d point;
  Eigen::Vector3d normal;
};

std::vector<TexelPoint> texelPoints(const scene::PosedGeometry& geometry, const RoiTexels& roi) {
  std::vector<TexelPoint> out;
  std::vector<std::vector<std::uint8_t>> taken;
  for (const TexelGrid& g : roi.grids) taken.emplace_back(g.inside.size(), 0);
  for (std::size_t t = 0; t < roi.triangle_roi.size(); ++t) {
    const std::int32_t r = roi.triangle_roi[t];
    if (r < 0) continue;
    const TexelGrid& grid = roi.grids[static_cast<std::size_t>(r)];
    const auto& tri = geometry.triangles[t];
    const Eigen::Vector3d a = geometry.positions[tri[0]].cast<double>();
    const Eigen::Vector3d b = geometry.positions[tri[1]].cast<double>();
    const Eigen::Vector3d c = geometry.positions[tri[2]].cast<double>();
    const Eigen::Vector3d normal = (b - a).cross(c - a);
    if (normal.norm() < 1e-12) continue;
    const auto& uv = roi.triangle_uv[t];
    const Eigen::Vector2d u0 = uv[0].cast<double>() * grid.size, u1 = uv[1].cast<double>() * grid.size,
                          u2 = uv[2].cast<double>() * grid.size;
    const double det = (u1.x() - u0.x()) * (u2.y() - u0.y()) - (u2.x() - u0.x()) * (u1.y() - u0.y());
    if (std::abs(det) < 1e-12) continue;
    const int i0 = std::max(0, static_cast<int>(std::floor(std::min({u0.x(), u1.x(), u2.x()}))));
    const int i1 = std::min(grid.size - 1, static_cast<int>(std::ceil(std::max({u0.x(), u1.x(), u2.x()}))));
    const int j0 = std::max(0, static_cast<int>(std::floor(std::min({u0.y(), u1.y(), u2.y()}))));
    const int j1 = std::min(grid.size - 1, static_cast<int>(std::ceil(std::max({u0.y(), u1.y(), u2.y()}))));
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        const std::size_t k = grid.index(i, j);
        if (!grid.inside[k] || taken[static_cast<std::size_t>(r)][k]) continue;
        const Eigen::Vector2d p(i + 0.5, j + 0.5);
        const double l1 = ((p.x() - u0.x()) * (u2.y() - u0.y()) - (u2.x() - u0.x()) * (p.y() - u0.y())) / det;
        const double l2 = ((u1.x() - u0.x()) * (p.y() - u0.y()) - (p.x() - u0.x()) * (u1.y() - u0.y())) / det;
        if (l1 < -1e-9 || l2 < -1e-9 || l1 + l2 > 1.0 + 1e-9) continue;
        taken[static_cast<std::size_t>(r)][k] = 1;
        out.push_back({static_cast<std::size_t>(r), k, a + l1 * (b - a) + l2 * (c - a), normal.normalized()});
      }
    }
  }
  return out;
}

// Per region: the edge of one texel on the surface, metres (√(area / texels)).
std::vector<double> texelEdges(const scene::PosedGeometry& geometry, const RoiTexels& roi) {
  std::vector<double> area(roi.grids.size(), 0.0);
  for (std::size_t t = 0; t < roi.triangle_roi.size(); ++t) {
    const std::int32_t r = roi.triangle_roi[t];
    if (r < 0) continue;
    const auto& tri = geometry.triangles[t];
    const Eigen::Vector3f a = geometry.positions[tri[0]];
    area[static_cast<std::size_t>(r)] +=
        0.5 * static_cast<double>((geometry.positions[tri[1]] - a).cross(geometry.positions[tri[2]] - a).norm());
  }
  std::vector<double> edge(roi.grids.size(), 0.0);
  for (std::size_t r = 0; r < edge.size(); ++r) {
    const auto n = static_cast<double>(roi.grids[r].texel_count);
    edge[r] = n > 0 ? std::sqrt(area[r] / n) : 0.0;
  }
  return edge;
}

}  // namespace

ObservableTexels observableTexels(NbvPlanner& planner, const ObservableOptions& options) {
  requireValid(options, "observable options");
  const NbvOptions& nbv = planner.options();
  ObservableTexels out;
  const RoiTexels& roi = planner.roi();
  for (const TexelGrid& g : roi.grids) out.observable.emplace_back(g.inside.size(), 0);
  out.total = roi.texelCount();
  const MapFrame& frame = planner.frame();
  for (const scene::ArticulationState& state :
       planner.candidateStates(scene::ArticulationState::uniform(planner.scene(), 0.0))) {
    const scene::PosedGeometry& geometry = planner.geometry(state);
    const RoiTexels& texels = planner.roiAt(state);
    const Grid2D<float> dist = planner.startDistances(state);
    const Grid2D<float>& surface = planner.surfaceHeights(state);
    std::vector<Eigen::Vector3d> eyes;
    for (int y = 0; y < frame.height; y += options.stride) {
      for (int x = 0; x < frame.width; x += options.stride) {
        if (!std::isfinite(dist(x, y)) || std::isnan(surface(x, y))) continue;
        for (int k = 0; k < options.heights; ++k) {
          const double f = options.heights == 1 ? 0.5 : static_cast<double>(k) / (options.heights - 1);
          const double h = nbv.camera_height_min + f * (nbv.camera_height_max - nbv.camera_height_min);
          eyes.emplace_back(frame.origin.x() + (x + 0.5) * frame.resolution,
                            frame.origin.y() + (y + 0.5) * frame.resolution, surface(x, y) + h);
        }
      }
    }
    out.positions += eyes.size();
    // Camera surfaces hide nothing (as in Alg. 6.4).
    std::vector<std::uint32_t> source;
    const scene::PosedGeometry obstacles = detail::selectTriangles(
        geometry, detail::cameraSurfaceTriangles(planner.scene(), geometry), 0, &source);
    const scene::RayCaster caster(obstacles);
    const std::vector<double> edge = texelEdges(geometry, texels);
    const double pixel = nbv.utility.horizontal_fov / nbv.camera_width;  // radians per pixel
    for (const TexelPoint& t : texelPoints(geometry, texels)) {
      if (out.observable[t.region][t.index]) continue;
      for (const Eigen::Vector3d& eye : eyes) {
        const Eigen::Vector3d d = t.point - eye;
        const double length = d.norm();
        if (length > options.far || length < 1e-6 || t.normal.dot(d) >= 0.0) continue;
        // Resolvable: the texel, foreshortened, spans at least one pixel of the robot camera.
        if (edge[t.region] * -t.normal.dot(d) / length < pixel * length) continue;
        const scene::RayHit hit = caster.cast(eye, d / length, 0.0, length + 1e-3);
        const bool free = !hit.hit() || hit.distance >= length - 1e-4 * std::max(1.0, length);
        if (!free) continue;
        out.observable[t.region][t.index] = 1;
        ++out.count;
        out.witnesses.push_back({t.region, t.index, state.p, eye, t.point});
        break;
      }
    }
  }
  return out;
}

double rankCorrelation(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) throw std::logic_error("rankCorrelation: samples of different sizes");
  const auto ranks = [](const std::vector<double>& v) {
    std::vector<std::size_t> order(v.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return v[i] < v[j]; });
    std::vector<double> r(v.size());
    for (std::size_t i = 0; i < order.size();) {
      std::size_t j = i;
      while (j + 1 < order.size() && v[order[j + 1]] == v[order[i]]) ++j;
      for (std::size_t k = i; k <= j; ++k) r[order[k]] = 0.5 * static_cast<double>(i + j) + 1.0;
      i = j + 1;
    }
    return r;
  };
  const std::vector<double> ra = ranks(a), rb = ranks(b);
  const double n = static_cast<double>(a.size());
  if (n < 2) return 0.0;
  const double ma = std::accumulate(ra.begin(), ra.end(), 0.0) / n;
  const double mb = std::accumulate(rb.begin(), rb.end(), 0.0) / n;
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < ra.size(); ++i) {
    sab += (ra[i] - ma) * (rb[i] - mb);
    saa += (ra[i] - ma) * (ra[i] - ma);
    sbb += (rb[i] - mb) * (rb[i] - mb);
  }
  return saa <= 0.0 || sbb <= 0.0 ? 0.0 : sab / std::sqrt(saa * sbb);
}

nlohmann::json UtilityComparison::toJson() const {
  return {{"cells", cells},           {"rank_correlation", rank_correlation}, {"top_k", top_k},
          {"top_k_overlap", top_k_overlap}, {"gaining_cells", gaining},        {"unestimated_gaining_cells", unestimated}};
}

UtilityComparison compareWithGroundTruth(NbvPlanner& planner, const CandidateUtility& candidate, int stride,
                                         int top_k) {
  if (stride < 1) throw InputError("ground truth", "stride must be at least 1");
  if (top_k < 1) throw InputError("ground truth", "top_k must be at least 1");
  const MapFrame& frame = planner.frame();
  UtilityComparison out;
  out.true_gain = Grid2D<std::int64_t>(frame.width, frame.height, -1);
  std::vector<double> estimated, truth, u_est, u_true;
  for (int y = 0; y < frame.height; y += stride) {
    for (int x = 0; x < frame.width; x += stride) {
      const float cost = candidate.cost(x, y);
      if (!std::isfinite(cost)) continue;
      const std::vector<std::size_t> g = planner.gains(candidate.state, planner.camerasAt(candidate.state, {x, y}));
      const std::size_t best = g.empty() ? 0 : *std::max_element(g.begin(), g.end());
      out.true_gain(x, y) = static_cast<std::int64_t>(best);
      out.gaining += best > 0 ? 1 : 0;
      out.unestimated += best > 0 && candidate.map.gain(x, y) == 0 ? 1 : 0;
      estimated.push_back(candidate.map.gain(x, y));
      truth.push_back(static_cast<double>(best));
      const double factor = planner.options().utility.gain_factor;
      u_est.push_back(factor * candidate.map.gain(x, y) - cost);
      u_true.push_back(factor * static_cast<double>(best) - cost);
    }
  }
  out.cells = truth.size();
  out.rank_correlation = rankCorrelation(estimated, truth);
  const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(top_k), out.cells);
  out.top_k = static_cast<int>(k);
  if (k > 0) {
    const auto top = [&](const std::vector<double>& u) {
      std::vector<std::size_t> order(u.size());
      std::iota(order.begin(), order.end(), 0);
      std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return u[i] > u[j]; });
      order.resize(k);
      std::sort(order.begin(), order.end());
      return order;
    };
    const std::vector<std::size_t> a = top(u_est), b = top(u_true);
    std::vector<std::size_t> both;
    std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(both));
    out.top_k_overlap = static_cast<double>(both.size()) / static_cast<double>(k);
  }
  return out;
}

}  // namespace hnav::nbv
