// The coverage planner (ch. 5.6): candidates, whole-body checks, set cover, the open tour, the coverage curve.
#include "hnav/coverage/planner.hpp"

#include "coverage/aimed_views.hpp"

#include "hnav/core/error.hpp"
#include "hnav/core/grid_search.hpp"
#include "hnav/tsp/solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hnav::coverage {
namespace {

/// Lowest and highest camera height (m above the floor) of the IRM's bins.
std::pair<double, double> irmHeights(const InverseReachabilityMap& irm) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& [bin, entries] : irm.bins()) {
    const double z = irm.binCentre(bin)[2];
    lo = std::min(lo, z);
    hi = std::max(hi, z);
  }
  return {lo, hi};
}

/// A* lengths (m) between every pair of floor points on the reachable region; +large when no path.
std::vector<double> pathLengths(const SceneMap& map, const GridMask& traversable, const std::vector<Eigen::Vector2d>& points,
                                std::vector<std::vector<double>>* matrix) {
  const std::size_t n = points.size();
  std::vector<double> flat(n * n, 0.0);
  std::vector<Cell> cells;
  for (const Eigen::Vector2d& p : points) cells.push_back(map.floor.worldToCellUnchecked(p));
  const double res = map.floor.resolution(), unreachable = 1e6;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const auto path = gridAStar(traversable, cells[i], cells[j]);
      const double length = path ? path->length_cells * res : unreachable;
      flat[i * n + j] = flat[j * n + i] = length;
    }
  }
  if (matrix != nullptr) {
    matrix->assign(n, std::vector<double>(n));
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = 0; j < n; ++j) (*matrix)[i][j] = flat[i * n + j];
    }
  }
  return flat;
}

nlohmann::json poseJson(const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d t = pose.translation();
  const Eigen::Quaterniond q(pose.linear());
  return {{"position", {t.x(), t.y(), t.z()}}, {"quaternion_xyzw", {q.x(), q.y(), q.z(), q.w()}}};
}

/// Valid candidates: the cheapest whole-body configuration of each candidate, with what its real camera sees.
std::vector<PlannedPose> validPoses(const SceneMap& map, const WholeBodyChecker& checker,
                                    const std::vector<ViewCandidate>& candidates, const CoveragePlannerOptions& options,
                                    BodyCheckStats* stats) {
  const std::vector<std::size_t> roi = map.voxels.roiVoxels();
  std::vector<PlannedPose> out;
  for (const ViewCandidate& c : candidates) {
    if (c.visible.size() < options.min_utility) continue;
    const std::optional<BodyPose> body = checker.check(c.camera, c.bin, stats);
    if (!body) continue;
    PlannedPose p;
    p.camera = body->camera;
    p.base = body->base;
    p.q = body->entry->q;
    p.cost = body->entry->cost;
    p.visible = visibleRoi(map.voxels, roi, p.camera, options.camera);
    p.ray_count = c.ray_count;
    if (p.visible.size() >= options.min_utility) out.push_back(std::move(p));
  }
  return out;
}

}  // namespace

bool CoveragePlannerOptions::isValid(std::string* why) const {
  if (rounds < 1 || rounds > 100) {
    if (why != nullptr) *why = "rounds must be in [1, 100]";
    return false;
  }
  return camera.isValid(why) && viewpoints.isValid(why) && aim.isValid(why) && body.isValid(why) && cover.isValid(why) &&
         checkRange(tour_time_limit_s, 0.0, 1e6, "tour_time_limit_s", why, true);
}

CoveragePlan planCoverage(const SceneMap& map, const RobotModel& model, const InverseReachabilityMap& irm,
                          const CoveragePlannerOptions& options, Progress* progress) {
  requireValid(options, "coverage planner options");
  if (irm.bins().empty()) throw InputError("--irm", "the inverse reachability map is empty");
  if (irm.jointNames().size() != model.joints().size()) {
    throw InputError("--irm", "the map was built for a robot with other joints than --robot");
  }
  SilentProgress silent;
  Progress& report = progress != nullptr ? *progress : silent;
  CoveragePlan plan;
  Stopwatch watch;
  const double res = map.voxels.resolution();
  const auto [lo, hi] = irmHeights(irm);
  ViewpointOptions viewpoints = options.viewpoints;
  viewpoints.seed = options.seed;
  const WholeBodyChecker checker(map, model, irm, options.body);
  std::vector<PlannedPose> valid;
  std::vector<std::size_t> unseen = map.voxels.roiVoxels();
  const auto [low_look, high_look] = viewingElevations(irm, options.camera);
  for (int round = 0; round < options.rounds && !unseen.empty(); ++round) {
    report.update(0.7 * round / options.rounds, "candidates");
    viewpoints.seed = options.seed + static_cast<std::uint64_t>(round);
    const std::vector<std::uint32_t> counts =
        rayCounts(map.voxels, options.camera, viewpoints, lo - res / 2, hi + res / 2, &unseen, low_look, high_look);
    const std::vector<ViewCandidate> candidates = sampleCandidates(map.voxels, counts, irm, options.camera, viewpoints);
    plan.candidates += candidates.size();
    std::vector<PlannedPose> found = validPoses(map, checker, candidates, options, &plan.body);
    // Keep the voxels still unseen for the next round.
    std::vector<std::uint8_t> seen(map.voxels.voxelCount(), 0);
    for (const PlannedPose& p : found) {
      for (std::uint32_t v : p.visible) seen[v] = 1;
    }
    const std::size_t before = unseen.size();
    std::erase_if(unseen, [&](std::size_t v) { return seen[v] != 0; });
    valid.insert(valid.end(), std::make_move_iterator(found.begin()), std::make_move_iterator(found.end()));
    if (unseen.size() == before) break;
  }
  if (options.aim.enabled && !unseen.empty()) {
    report.update(0.7, "aimed candidates");
    const detail::ViewLimits limits{lo - res / 2, hi + res / 2, low_look, high_look};
    const std::vector<std::uint32_t> counts =
        rayCounts(map.voxels, options.camera, viewpoints, limits.min_height, limits.max_height, &unseen, low_look,
                  high_look);
    std::vector<PlannedPose> aimed =
        detail::aimedPoses(map, checker, irm, options, unseen, counts, limits, &plan.body, &plan.aimed_candidates);
    plan.candidates += plan.aimed_candidates;
    plan.aimed_valid = aimed.size();
    valid.insert(valid.end(), std::make_move_iterator(aimed.begin()), std::make_move_iterator(aimed.end()));
  }
  plan.valid_candidates = valid.size();
  plan.seconds["candidates_and_whole_body"] = watch.wallSeconds();
  // Set cover over compact ROI ids.
  report.update(0.8, "set cover");
  const std::vector<std::size_t> roi = map.voxels.roiVoxels();
  plan.roi_voxels = roi.size();
  std::vector<std::uint32_t> compact(map.voxels.voxelCount(), 0);
  for (std::size_t k = 0; k < roi.size(); ++k) compact[roi[k]] = static_cast<std::uint32_t>(k);
  std::vector<std::vector<std::uint32_t>> sets;
  std::vector<double> costs;
  for (const PlannedPose& p : valid) {
    sets.emplace_back();
    for (std::uint32_t v : p.visible) sets.back().push_back(compact[v]);
    costs.push_back(p.cost.total);
  }
  const SetCover cover = coverSets(sets, roi.size(), costs, options.cover);
  plan.cover_method = cover.method;
  plan.cover_optimal = cover.optimal;
  plan.seconds["set_cover"] = watch.wallSeconds();
  std::vector<PlannedPose> chosen;
  std::size_t covered = 0;
  for (std::size_t k = 0; k < cover.chosen.size(); ++k) {
    PlannedPose p = valid[static_cast<std::size_t>(cover.chosen[k])];
    p.newly_covered = cover.newly_covered[k];
    p.rank = static_cast<int>(k);
    covered += p.newly_covered;
    plan.coverage_curve.push_back(covered);
    chosen.push_back(std::move(p));
  }
  plan.covered = covered;
  plan.covered_flags.assign(map.voxels.voxelCount(), 0);
  for (const PlannedPose& p : chosen) {
    for (std::uint32_t v : p.visible) plan.covered_flags[v] = 1;
  }
  // The open tour from the start (city 0) over A* lengths on the region the robot walks.
  report.update(0.9, "tour");
  std::vector<Eigen::Vector2d> points{map.start};
  for (const PlannedPose& p : chosen) points.push_back(p.base.translation().head<2>());
  std::vector<std::vector<double>> lengths;
  std::vector<double> flat = pathLengths(map, checker.reachable(), points, &lengths);
  std::vector<int> order;
  if (points.size() > 2) {
    tsp::TspProblem problem = tsp::TspProblem::fromMatrix(static_cast<int>(points.size()), flat, "coverage tour");
    problem.setOpenPath(0);
    tsp::TspSolverOptions tsp_options;
    tsp_options.time_limit_s = options.tour_time_limit_s;
    tsp_options.seed = options.seed;
    order = tsp::TspSolver::solve(problem, tsp_options).tour;
  } else {
    for (std::size_t i = 0; i < points.size(); ++i) order.push_back(static_cast<int>(i));
  }
  for (std::size_t k = 1; k < order.size(); ++k) {
    plan.poses.push_back(chosen[static_cast<std::size_t>(order[k] - 1)]);
    plan.legs_m.push_back(lengths[static_cast<std::size_t>(order[k - 1])][static_cast<std::size_t>(order[k])]);
    plan.tour_length_m += plan.legs_m.back();
  }
  plan.seconds["tour"] = watch.wallSeconds();
  plan.seconds["total"] = watch.wallSeconds();
  plan.seconds["total_cpu"] = watch.cpuSeconds();  // process CPU: the planner runs on one thread
  report.finish();
  return plan;
}

nlohmann::json CoveragePlan::toJson(const RobotModel& model, const SceneMap& map) const {
  nlohmann::json poses_json = nlohmann::json::array();
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const PlannedPose& p = poses[k];
    nlohmann::json joints = nlohmann::json::object();
    for (std::size_t j = 0; j < model.joints().size(); ++j) joints[model.joints()[j].name] = p.q[static_cast<Eigen::Index>(j)];
    const double yaw = std::atan2(p.base.linear()(1, 0), p.base.linear()(0, 0));
    poses_json.push_back({{"tour_index", k},
                          {"rank", p.rank},
                          {"camera", poseJson(p.camera)},
                          {"base", {{"x", p.base.translation().x()}, {"y", p.base.translation().y()}, {"yaw", yaw}}},
                          {"joints_rad", joints},
                          {"cost", {{"total", p.cost.total}, {"c_w", p.cost.c_w}, {"dt_s", p.cost.dt},
                                    {"power", p.cost.power}, {"weight_ratio", p.cost.weight_ratio}}},
                          {"visible_voxels", p.visible.size()},
                          {"newly_covered_voxels", p.newly_covered},
                          {"ray_count", p.ray_count},
                          {"leg_length_m", legs_m[k]}});
  }
  nlohmann::json curve = nlohmann::json::array();
  for (std::size_t k = 0; k < coverage_curve.size(); ++k) {
    curve.push_back({{"poses", k + 1},
                     {"covered_voxels", coverage_curve[k]},
                     {"fraction_of_roi", roi_voxels > 0 ? static_cast<double>(coverage_curve[k]) / roi_voxels : 0.0}});
  }
  // Fig. 5.7: the few best poses against the full set.
  const auto fraction = [&](std::size_t k) {
    if (coverage_curve.empty() || roi_voxels == 0) return 0.0;
    return static_cast<double>(coverage_curve[std::min(k, coverage_curve.size()) - 1]) / static_cast<double>(roi_voxels);
  };
  const nlohmann::json tradeoff = {{"best_3_poses", {{"poses", std::min<std::size_t>(3, poses.size())}, {"fraction_of_roi", fraction(3)}}},
                                   {"all_poses", {{"poses", poses.size()}, {"fraction_of_roi", fraction(poses.size())}}}};
  return {{"scene", map.source},
          {"resolution_m", map.voxels.resolution()},
          {"start", {map.start.x(), map.start.y()}},
          {"roi_voxels", roi_voxels},
          {"covered_voxels", covered},
          {"coverage_of_roi", roi_voxels > 0 ? static_cast<double>(covered) / roi_voxels : 0.0},
          {"candidates", candidates},
          {"valid_candidates", valid_candidates},
          {"aimed_candidates", {{"tried", aimed_candidates}, {"valid", aimed_valid}}},
          {"whole_body_checks", {{"queries", body.queries}, {"no_entries", body.no_entries},
                                 {"unreachable", body.unreachable}, {"feet", body.feet}, {"body", body.body},
                                 {"valid", body.valid}}},
          {"set_cover", {{"method", cover_method}, {"optimal", cover_optimal}}},
          {"poses", poses_json},
          {"tour", {{"length_m", tour_length_m}, {"legs_m", legs_m}}},
          {"coverage_vs_poses", curve},
          {"tradeoff", tradeoff},
          {"seconds", seconds}};
}

}  // namespace hnav::coverage
