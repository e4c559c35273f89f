// `hnav nbv plan`: the greedy next-best-view plan of a scene file as JSON, step pictures and utility maps.

#include "hnav/nbv/plan_job.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "hnav/core/error.hpp"
#include "hnav/core/image.hpp"
#include "hnav/core/io.hpp"
#include "hnav/core/progress.hpp"
#include "hnav/scene/load.hpp"
#include "hnav/scene/render.hpp"
#include "view_geometry.hpp"

namespace hnav::nbv {
namespace {

using Rgb = std::array<std::uint8_t, 3>;

void put(Image8& image, int x, int y, const Rgb& c) {
  if (x < 0 || y < 0 || x >= image.width || y >= image.height) return;
  const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) + static_cast<std::size_t>(x)) * 3;
  std::copy(c.begin(), c.end(), image.pixels.begin() + static_cast<std::ptrdiff_t>(i));
}

std::uint8_t byte(double v) { return static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(v, 0.0, 1.0))); }

// The overview camera: in front of and above the regions of interest (on the side of the robot's start), looking
// at their centre, 60° wide.
scene::CameraModel overview(const scene::PosedGeometry& geometry, const RoiTexels& roi, const Eigen::Vector2d& start,
                            int width) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (std::size_t t = 0; t < roi.triangle_roi.size(); ++t) {
    if (roi.triangle_roi[t] < 0) continue;
    for (std::uint32_t v : geometry.triangles[t]) {
      lo = lo.cwiseMin(geometry.positions[v].cast<double>());
      hi = hi.cwiseMax(geometry.positions[v].cast<double>());
    }
  }
  if (!lo.allFinite()) std::tie(lo, hi) = geometry.bounds();
  const Eigen::Vector3d centre = 0.5 * (lo + hi);
  Eigen::Vector3d away(start.x() - centre.x(), start.y() - centre.y(), 0.0);
  away = away.norm() > 1e-6 ? away.normalized() : Eigen::Vector3d(0.0, -1.0, 0.0);
  const double distance = std::max(1.5, 1.5 * (hi - lo).norm());
  const Eigen::Vector3d eye = centre + distance * (away + Eigen::Vector3d(0.0, 0.0, 0.6));
  scene::CameraModel c;
  c.pose = lookAlong(eye, centre - eye);
  c.width = width;
  c.height = width * 3 / 4;
  c.fx = c.fy = 0.5 * width / std::tan(M_PI / 6.0);
  c.cx = 0.5 * width - 0.5;
  c.cy = 0.5 * c.height - 0.5;
  return c;
}

// The scene at the step's state: region texels red (unobserved) or green (observed), the rest grey by shading.
Image8 stepPicture(const scene::Scene& scene, const scene::PosedGeometry& geometry, const RoiTexels& roi,
                   const TexelObservations& observed, const scene::CameraModel& view, const scene::CameraModel& robot) {
  std::vector<std::uint32_t> source;
  const scene::PosedGeometry shown =
      detail::selectTriangles(geometry, detail::cameraSurfaceTriangles(scene, geometry), 0, &source);
  const scene::RayCaster caster(shown);
  Image8 image{view.width, view.height, 3, std::vector<std::uint8_t>(static_cast<std::size_t>(view.width) * view.height * 3, 0)};
  const auto normal = [&](std::uint32_t primitive) {
    const auto& tri = shown.triangles[primitive];
    return Eigen::Vector3f((shown.positions[tri[1]] - shown.positions[tri[0]])
                               .cross(shown.positions[tri[2]] - shown.positions[tri[0]])
                               .normalized());
  };
  for (int v = 0; v < view.height; ++v) {
    for (int u = 0; u < view.width; ++u) {
      // Back faces are see-through (walls and planes seen from outside hide nothing).
      const Eigen::Vector3d ray = (view.pose.linear() * view.rayDirection(u, v)).normalized();
      double near = view.near;
      scene::RayHit h;
      for (int layer = 0; layer < 8; ++layer) {
        h = caster.cast(view.pose.translation(), ray, near, view.far);
        if (!h.hit() || normal(h.primitive).cast<double>().dot(ray) < 0.0) break;
        near = h.distance + 1e-4;
        h = scene::RayHit{};
      }
      if (!h.hit()) {
        put(image, u, v, {30, 30, 40});
        continue;
      }
      const std::uint32_t t = source[h.primitive];
      const std::int32_t r = roi.triangle_roi[t];
      if (r >= 0) {
        const TexelGrid& grid = roi.grids[static_cast<std::size_t>(r)];
        const auto texel = texelOf(detail::hitUv(roi, t, h.b1, h.b2), grid.size);
        const std::size_t i = grid.index(texel[0], texel[1]);
        if (grid.inside[i]) {
          put(image, u, v, observed.observed[static_cast<std::size_t>(r)][i] ? Rgb{40, 200, 60} : Rgb{220, 30, 30});
          continue;
        }
      }
      const auto& tri = shown.triangles[h.primitive];
      const double shade = 0.35 + 0.65 * std::abs(normal(h.primitive).cast<double>().dot(ray));
      const Eigen::Vector3f c = shown.colours[tri[0]];
      put(image, u, v, {byte(c.x() * shade), byte(c.y() * shade), byte(c.z() * shade)});
    }
  }
  const Eigen::Vector3d eye = view.pose.inverse() * robot.pose.translation();
  if (eye.z() > 0.0) {
    const int px = static_cast<int>(std::lround(view.fx * eye.x() / eye.z() + view.cx));
    const int py = static_cast<int>(std::lround(view.fy * eye.y() / eye.z() + view.cy));
    for (int dy = -2; dy <= 2; ++dy) {
      for (int dx = -2; dx <= 2; ++dx) put(image, px + dx, py + dy, {255, 255, 255});
    }
  }
  return image;
}

// A utility map with north up (see runPlanJob); `chosen` is drawn white.
Image8 utilityPicture(const CandidateUtility& c, std::optional<Cell> chosen) {
  const int w = c.map.utility.width(), h = c.map.utility.height();
  Image8 image{w, h, 3, std::vector<std::uint8_t>(static_cast<std::size_t>(w) * h * 3, 0)};
  float lo = std::numeric_limits<float>::infinity(), hi = -lo;
  std::uint32_t top = 0;
  for (std::size_t i = 0; i < c.map.utility.size(); ++i) {
    if (!std::isfinite(c.map.utility[i])) continue;
    lo = std::min(lo, c.map.utility[i]);
    hi = std::max(hi, c.map.utility[i]);
    top = std::max(top, c.map.gain[i]);
  }
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const float u = c.map.utility(x, y);
      Rgb rgb{60, 60, 60};
      if (std::isfinite(u) && c.map.gain(x, y) > 0) {
        rgb = {255, byte(1.0 - static_cast<double>(c.map.gain(x, y)) / top), 0};
      } else if (std::isfinite(u)) {
        const double f = hi > lo ? (u - lo) / (hi - lo) : 1.0;
        rgb = {byte(f), byte(f), 255};
      } else if (std::isinf(c.cost(x, y)) && c.map.gain(x, y) == 0) {
        rgb = {60, 60, 60};
      }
      put(image, x, h - 1 - y, rgb);
    }
  }
  if (chosen) put(image, chosen->x, h - 1 - chosen->y, {255, 255, 255});
  return image;
}

std::string numbered(const char* stem, std::size_t i) {
  char name[64];
  std::snprintf(name, sizeof name, "%s_%02zu.png", stem, i);
  return name;
}

// The median of `values` (0 when empty): the step time the ≤ 3 s target is judged by.
double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const std::size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid), values.end());
  const double upper = values[mid];
  if (values.size() % 2 == 1) return upper;
  return 0.5 * (upper + *std::max_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid)));
}

}  // namespace

bool PlanJob::isValid(std::string* why) const {
  if (scene_file.empty() || out.empty()) {
    if (why) *why = scene_file.empty() ? "the scene file is empty" : "the output directory is empty";
    return false;
  }
  if (!checkRange(ground_truth_stride, 0, 1024, "ground_truth_stride", why)) return false;
  if (!checkRange(top_k, 1, 100000, "top_k", why)) return false;
  if (!checkRange(picture_width, 16, 4096, "picture_width", why)) return false;
  return options.isValid(why) && observable.isValid(why);
}

void parseCameraHeights(const std::string& text, NbvOptions& options) {
  const std::size_t colon = text.find(':');
  const auto number = [&](const std::string& s) {
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(s, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != s.size() || !std::isfinite(v)) {
      throw InputError("--camera-height", "'" + text + "' is not a height or MIN:MAX in metres");
    }
    return v;
  };
  options.camera_height_min = number(text.substr(0, colon));
  options.camera_height_max = colon == std::string::npos ? options.camera_height_min : number(text.substr(colon + 1));
  if (options.camera_height_max < options.camera_height_min) {
    throw InputError("--camera-height", "'" + text + "': the maximum is below the minimum");
  }
}

nlohmann::json runPlanJob(const PlanJob& job, gl::Context* context) {
  requireValid(job, "plan job");
  const scene::Scene scene = scene::loadScene(job.scene_file);
  NbvPlanner planner(scene, job.options, context);
  Stopwatch watch;
  const ObservableTexels observable = observableTexels(planner, job.observable);
  const double observable_seconds = watch.wallSeconds();
  planner.setObservable(observable);
  std::filesystem::create_directories(job.out);
  nlohmann::json steps = nlohmann::json::array();
  std::vector<std::string> files{"plan.json"};
  std::optional<UtilityComparison> truth;
  std::size_t index = 0;
  double total_seconds = 0.0, slowest = 0.0;
  std::vector<double> step_seconds;
  int fallback_steps = 0;
  const std::size_t texels = planner.roi().texelCount();
  const Eigen::Vector2d start = planner.robot();
  planner.run([&](const NbvStep& s) {
    ++index;
    const TexelObservations seen = planner.observations();
    nlohmann::json j = s.toJson();
    j["step"] = index;
    j["coverage_observable"] = observable.coverage(seen);
    j["coverage_all"] = texels == 0 ? 0.0 : static_cast<double>(s.observed) / static_cast<double>(texels);
    steps.push_back(j);
    total_seconds += s.seconds;
    step_seconds.push_back(s.seconds);
    fallback_steps += s.fallback ? 1 : 0;
    slowest = std::max(slowest, s.seconds);
    const scene::PosedGeometry& geometry = planner.geometry(s.state);
    const Image8 picture = stepPicture(scene, geometry, planner.roiAt(s.state), seen,
                                       overview(geometry, planner.roiAt(s.state), start, job.picture_width), s.camera);
    files.push_back(numbered("step", index));
    writeFileAtomic(job.out / files.back(), encodePng(picture));
    if (index == 1 && job.ground_truth_stride > 0) {
      const CandidateUtility* richest = nullptr;
      std::uint64_t most = 0;
      for (const CandidateUtility& c : planner.lastUtilities()) {
        std::uint64_t sum = 0;
        for (std::size_t i = 0; i < c.map.gain.size(); ++i) sum += c.map.gain[i];
        if (!richest || sum > most) richest = &c, most = sum;
      }
      truth = compareWithGroundTruth(planner, *richest, job.ground_truth_stride, job.top_k);
    }
    for (const CandidateUtility& c : planner.lastUtilities()) {
      if (c.state.p != s.state.p) continue;
      files.push_back(numbered("utility", index));
      writeFileAtomic(job.out / files.back(),
                      encodePng(utilityPicture(c, planner.cellOf(s.camera.pose.translation().head<2>()))));
    }
  });
  const TexelObservations seen = planner.observations();
  nlohmann::json summary = {
      {"scene", job.scene_file.string()},
      {"implementation", planner.implementation()},
      {"note", planner.note()},
      {"camera_height_m", {job.options.camera_height_min, job.options.camera_height_max}},
      {"cost_distance_m", job.options.candidates.cost.cost_distance},
      {"gain_factor", job.options.utility.gain_factor},
      {"floor_cells", {planner.frame().width, planner.frame().height}},
      {"resolution_m", planner.frame().resolution},
      {"observable", observable.toJson()},
      {"observable_seconds", observable_seconds},
      {"steps", steps},
      {"coverage_observable", observable.coverage(seen)},
      {"coverage_all", seen.coverage(planner.roi())},
      {"mean_step_seconds", index == 0 ? 0.0 : total_seconds / static_cast<double>(index)},
      {"max_step_seconds", slowest},
      {"median_step_seconds", median(step_seconds)},
      {"fallback_steps", fallback_steps}};
  if (context != nullptr) summary["renderer"] = context->features().renderer;
  if (truth) {
    summary["ground_truth"] = truth->toJson();
    CandidateUtility shown;
    shown.map.gain = Grid2D<std::uint32_t>(truth->true_gain.width(), truth->true_gain.height(), 0);
    shown.map.utility = Grid2D<float>(truth->true_gain.width(), truth->true_gain.height(),
                                      -std::numeric_limits<float>::infinity());
    shown.cost = shown.map.utility;
    for (std::size_t i = 0; i < truth->true_gain.size(); ++i) {
      if (truth->true_gain[i] < 0) continue;
      shown.map.gain[i] = static_cast<std::uint32_t>(truth->true_gain[i]);
      shown.map.utility[i] = 0.0f;
    }
    files.push_back("ground_truth.png");
    writeFileAtomic(job.out / files.back(), encodePng(utilityPicture(shown, std::nullopt)));
  }
  summary["files"] = files;
  writeJsonAtomic(job.out / "plan.json", summary);
  return summary;
}

}  // namespace hnav::nbv
