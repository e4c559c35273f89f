// `hnav slam eval`: ATE/RPE of two trajectory files, the JSON and the two benchmark pictures.

#include "hnav/slam/evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hnav/core/error.hpp"
#include "hnav/core/io.hpp"
#include "hnav/viz/plot.hpp"

namespace hnav::slam {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The error of each associated pair and, with RPE, the per-frame translational error, against seconds since
// the first associated ground-truth pose.
void writeErrorOverTime(const std::filesystem::path& png, const AteResult& ate, const RpeResult* per_frame) {
  Plot plot("Error over time");
  plot.setXLabel("time [s]");
  plot.setYLabel("error [m]");
  const double t0 = ate.pairs.front().time_groundtruth;
  std::vector<double> xs, ys;
  for (const AtePair& p : ate.pairs) {
    xs.push_back(p.time_groundtruth - t0);
    ys.push_back(p.error);
  }
  plot.addLine("ATE (aligned position error)", xs, ys, {}, colors::kBlue, Marker::kNone);
  if (per_frame != nullptr) {
    xs.clear();
    ys.clear();
    for (const RpePair& p : per_frame->pairs) {
      xs.push_back(p.time_groundtruth_0 - t0);
      ys.push_back(p.translation);
    }
    plot.addLine("RPE per frame (translation)", xs, ys, {}, colors::kVermillion, Marker::kNone);
  }
  const double hi = plot.yRange().hi;
  plot.setYRange(0.0, hi > 0.0 ? hi : 1.0);
  plot.savePng(png);
  plot.saveSvg(std::filesystem::path(png).replace_extension(".svg"));
}

}  // namespace

void writeTopView(const std::filesystem::path& png_path, const std::string& title, const std::vector<TopViewLine>& lines,
                  const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>& segments, int up_axis,
                  const std::string& segments_name) {
  if (up_axis != 1 && up_axis != 2) throw std::logic_error("writeTopView: up_axis must be 1 or 2");
  Plot plot(title, 720, 640);
  plot.setXLabel("x [m]");
  plot.setYLabel(up_axis == 1 ? "y [m]" : "z [m]");
  double lo_x = std::numeric_limits<double>::infinity(), hi_x = -lo_x, lo_y = lo_x, hi_y = -lo_x;
  const auto extend = [&](const Eigen::Vector3d& p) {
    lo_x = std::min(lo_x, p.x());
    hi_x = std::max(hi_x, p.x());
    lo_y = std::min(lo_y, p[up_axis]);
    hi_y = std::max(hi_y, p[up_axis]);
  };
  if (!segments.empty()) {
    std::vector<double> xs, ys;
    for (const auto& [a, b] : segments) {
      xs.insert(xs.end(), {a.x(), b.x(), kNaN});
      ys.insert(ys.end(), {a[up_axis], b[up_axis], kNaN});
      extend(a);
      extend(b);
    }
    plot.addLine(segments_name, xs, ys, {}, colors::kRed.withAlpha(0.6), Marker::kNone);
  }
  int colour = 0;  // the palette without its vermillion, which is near the segments' red
  for (const TopViewLine& line : lines) {
    std::vector<double> xs, ys;
    for (const Eigen::Vector3d& p : line.points) {
      xs.push_back(p.x());
      ys.push_back(p[up_axis]);
      extend(p);
    }
    plot.addLine(line.name, xs, ys, {}, paletteColor(colour >= 1 ? colour + 1 : colour), Marker::kNone);
    ++colour;
  }
  if (std::isfinite(lo_x)) {
    // Equal metres per pixel on both axes: widen the narrower interval (the plot area is about 620 × 520 px).
    const double aspect = 620.0 / 520.0;
    double span_x = std::max(hi_x - lo_x, 1e-3) * 1.1, span_y = std::max(hi_y - lo_y, 1e-3) * 1.1;
    if (span_x / span_y < aspect) span_x = span_y * aspect;
    else span_y = span_x / aspect;
    const double mx = 0.5 * (lo_x + hi_x), my = 0.5 * (lo_y + hi_y);
    plot.setXRange(mx - 0.5 * span_x, mx + 0.5 * span_x);
    plot.setYRange(my - 0.5 * span_y, my + 0.5 * span_y);
  }
  plot.savePng(png_path);
  plot.saveSvg(std::filesystem::path(png_path).replace_extension(".svg"));
}

nlohmann::json evaluateTrajectoryFiles(const std::filesystem::path& groundtruth, const std::filesystem::path& estimate,
                                       const TrajectoryEvalOptions& options, const std::filesystem::path& out_dir) {
  requireValid(options, "evaluation options");
  const auto truth = readTumTrajectory(groundtruth, TumReadMode::kBenchmark);
  const auto est = readTumTrajectory(estimate, TumReadMode::kBenchmark);
  const AteResult ate = computeAte(truth, est, options.ate, estimate.string());
  nlohmann::json out = {{"groundtruth", groundtruth.string()},
                        {"estimate", estimate.string()},
                        {"groundtruth_poses", truth.size()},
                        {"estimate_poses", est.size()},
                        {"max_difference_s", options.ate.max_difference},
                        {"offset_s", options.ate.offset},
                        {"scale", options.ate.scale},
                        {"ate", ate.toJson()}};
  RpeResult per_frame, per_second;
  if (options.rpe) {
    RpeOptions rpe;
    rpe.offset = options.ate.offset;
    rpe.scale = options.ate.scale;
    rpe.unit = RpeUnit::kFrames;
    per_frame = computeRpe(truth, est, rpe, estimate.string());
    out["rpe_per_frame"] = per_frame.toJson();
    rpe.unit = RpeUnit::kSeconds;
    try {
      per_second = computeRpe(truth, est, rpe, estimate.string());
      out["rpe_per_second"] = per_second.toJson();
    } catch (const InputError& e) {  // a trajectory shorter than a second has no 1 s pairs
      out["rpe_per_second"] = {{"compared_pose_pairs", 0}, {"note", e.detail()}};
    }
  }
  if (out_dir.empty()) return out;
  ensureDirectory(out_dir);
  std::vector<TopViewLine> lines(2);
  lines[0].name = "ground truth";
  lines[1].name = "estimate (aligned)";
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> segments;
  for (const AtePair& p : ate.pairs) {
    lines[0].points.push_back(p.groundtruth);
    lines[1].points.push_back(p.estimate_aligned);
    segments.emplace_back(p.groundtruth, p.estimate_aligned);
  }
  char title[96];
  std::snprintf(title, sizeof title, "Top view, ATE RMSE %.4f m over %zu pairs", ate.translation.rmse, ate.pairs.size());
  writeTopView(out_dir / "ate_top_view.png", title, lines, segments);
  writeErrorOverTime(out_dir / "error_over_time.png", ate, options.rpe ? &per_frame : nullptr);
  writeJsonAtomic(out_dir / "eval.json", out);
  return out;
}

bool LoopEvalOptions::isValid(std::string* why) const {
  return checkRange(max_distance_m, 0.0, 1e3, "max_distance_m", why, true) &&
         checkRange(max_angle_deg, 0.0, 180.0, "max_angle_deg", why, true) &&
         checkRange(max_error_m, 0.0, 1e3, "max_error_m", why, true) &&
         checkRange(max_error_deg, 0.0, 180.0, "max_error_deg", why, true) &&
         checkRange(max_difference_s, 0.0, 10.0, "max_difference_s", why, true);
}

nlohmann::json evaluateLoops(const std::filesystem::path& groundtruth, const std::filesystem::path& loops,
                             const LoopEvalOptions& options) {
  requireValid(options, "loop evaluation options");
  const auto truth = readTumTrajectory(groundtruth, TumReadMode::kBenchmark);
  const auto at = [&](double t) {
    const StampedPose* best = nullptr;
    for (const StampedPose& p : truth) {
      if (best == nullptr || std::abs(p.time - t) < std::abs(best->time - t)) best = &p;
    }
    if (best == nullptr || std::abs(best->time - t) > options.max_difference_s) {
      throw InputError(groundtruth.string(), "no pose within " + std::to_string(options.max_difference_s) + " s of " +
                                                 std::to_string(t));
    }
    return best->pose;
  };
  nlohmann::json document;
  try {
    document = nlohmann::json::parse(readFile(loops));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(loops.string(), std::string("not JSON: ") + e.what());
  }
  std::size_t candidates = 0, correct = 0, accepted = 0, accepted_correct = 0, false_loops = 0;
  double max_error = 0.0;
  try {
    for (const char* kind : {"accepted", "rejected"}) {
      for (const nlohmann::json& c : document.at(kind)) {
        const Eigen::Isometry3d query = at(c.at("query_time").get<double>());
        const Eigen::Isometry3d match = at(c.at("match_time").get<double>());
        const Eigen::Isometry3d truth_mq = match.inverse() * query;
        const double angle = Eigen::AngleAxisd(truth_mq.linear()).angle() * 180.0 / M_PI;
        const bool same_place = truth_mq.translation().norm() <= options.max_distance_m && angle <= options.max_angle_deg;
        ++candidates;
        correct += same_place ? 1 : 0;
        if (std::string(kind) != "accepted") continue;
        ++accepted;
        const nlohmann::json& m = c.at("match_from_query");
        Eigen::Isometry3d measured = Eigen::Isometry3d::Identity();
        measured.translation() = Eigen::Vector3d(m.at("translation")[0], m.at("translation")[1], m.at("translation")[2]);
        const auto& q = m.at("quaternion_xyzw");
        measured.linear() = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized().toRotationMatrix();
        const Eigen::Isometry3d error = truth_mq.inverse() * measured;
        max_error = std::max(max_error, error.translation().norm());
        const bool right = error.translation().norm() <= options.max_error_m &&
                           Eigen::AngleAxisd(error.linear()).angle() * 180.0 / M_PI <= options.max_error_deg;
        accepted_correct += right ? 1 : 0;
        false_loops += right ? 0 : 1;
      }
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(loops.string(), std::string("bad loops file: ") + e.what());
  }
  return {{"candidates", candidates},      {"candidates_correct", correct}, {"accepted", accepted},
          {"accepted_correct", accepted_correct}, {"false_loops", false_loops}, {"max_error_m", max_error},
          {"recognizer", document.value("recognizer", "")}};
}

}  // namespace hnav::slam
