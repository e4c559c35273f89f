// `hnav coverage irm build|info`: the inverse reachability map of a humanoid's head camera (ch. 5.4–5.5);
// `hnav coverage plan`: viewing poses and a tour that cover a scene's region of interest (ch. 5.6).

#include <iostream>

#include "command.hpp"
#include "hnav/core/error.hpp"
#include "hnav/core/io.hpp"
#include "hnav/coverage/irm.hpp"
#include "hnav/coverage/plan_render.hpp"
#include "hnav/coverage/planner.hpp"

namespace hnav::cli {
namespace {

struct BuildArgs {
  std::string urdf, camera_link = "CameraTop_optical_frame", out;
  std::size_t samples = 1000;
  CommonOptions common;
};

struct InfoArgs {
  std::string file;
  CommonOptions common;
};

struct PlanArgs {
  std::string scene, robot, camera_link = "CameraTop_optical_frame", irm, up_axis = "z";
  std::string ray_sampling = "equal-area", cover = "auto";
  std::vector<std::string> roi, articulate;
  std::vector<double> start;
  double resolution = 0.05, range = 1.5, robot_radius = 0.1;
  int rays = 512, orientations = 24;
  std::size_t max_voxels = 500;
  bool observable = false, no_aim = false, no_render = false;
  CommonOptions common;
};

/// Loads the robot and the IRM and checks they belong together.
void checkRobotAndIrm(const coverage::RobotModel& model, const coverage::InverseReachabilityMap& irm,
                      const PlanArgs& a) {
  if (model.linkIndex(a.camera_link) < 0) {
    throw InputError("--camera-link", "the robot has no link '" + a.camera_link + "'");
  }
  if (irm.cameraLink() != a.camera_link) {
    throw InputError(a.irm, "the map was built for camera link '" + irm.cameraLink() + "', not '" + a.camera_link + "'");
  }
  if (irm.jointNames().size() != model.joints().size()) {
    throw InputError(a.irm, "the map was built for a robot with other joints than " + a.robot);
  }
}

int runPlan(const PlanArgs& a) {
  if (a.common.out.empty()) throw InputError("--out", "a directory for the plan is required");
  coverage::RoiSelection roi;
  for (const std::string& rule : a.roi) roi.add(rule);
  coverage::SceneMapOptions map_options;
  map_options.resolution = a.resolution;
  map_options.up_axis = a.up_axis;
  requireValid(map_options, "--resolution/--up-axis");
  std::optional<Eigen::Vector2d> start;
  if (!a.start.empty()) start = Eigen::Vector2d(a.start[0], a.start[1]);
  const coverage::RobotModel model = coverage::RobotModel::load(a.robot);
  const coverage::InverseReachabilityMap irm = coverage::InverseReachabilityMap::load(a.irm);
  checkRobotAndIrm(model, irm, a);
  const coverage::SceneMap map = coverage::loadSceneMap(a.scene, a.articulate, roi, map_options, start);
  coverage::CoveragePlannerOptions options;
  options.camera.max_range = a.range;
  options.viewpoints.rays = a.rays;
  options.viewpoints.sampling = coverage::parseRaySampling(a.ray_sampling);
  options.viewpoints.orientations = a.orientations;
  options.viewpoints.max_voxels = a.max_voxels;
  options.aim.enabled = !a.no_aim;
  options.body.robot_radius = a.robot_radius;
  options.body.spec.camera_link = a.camera_link;
  options.cover.method = coverage::parseCoverMethod(a.cover);
  options.seed = a.common.seed;
  requireValid(options, "--range/--rays/--orientations");
  const auto progress = makeProgress(a.common);
  const coverage::CoveragePlan plan = coverage::planCoverage(map, model, irm, options, progress.get());
  nlohmann::json doc = plan.toJson(model, map);
  doc["robot"] = a.robot;
  doc["irm"] = a.irm;
  doc["ray_sampling"] = a.ray_sampling;
  if (a.observable) {
    const std::vector<std::uint8_t> observable = coverage::observableRoi(map, model, irm, options);
    std::size_t n = 0, seen = 0;
    for (std::size_t i = 0; i < observable.size(); ++i) {
      n += observable[i];
      seen += observable[i] != 0 && plan.covered_flags[i] != 0 ? 1 : 0;
    }
    doc["observable_voxels"] = n;
    doc["coverage_of_observable"] = n > 0 ? static_cast<double>(seen) / static_cast<double>(n) : 0.0;
  }
  ensureDirectory(a.common.out);
  const std::filesystem::path out(a.common.out);
  writeJsonAtomic(out / "plan.json", doc);
  coverage::writeCoveragePly(map, plan, out / "coverage.ply");
  coverage::saveOctomap(map.voxels, out / "scene.bt");
  if (!a.no_render) {
    coverage::PlanRenderOptions render;
    render.camera_link = a.camera_link;
    render.camera = options.camera;
    doc["render"] = coverage::renderPlan(map, plan, model, render, out).toJson();
    writeJsonAtomic(out / "plan.json", doc);
  }
  if (a.common.json) {
    printJson(doc);
  } else if (!a.common.quiet) {
    std::cout << "coverage: " << plan.poses.size() << " poses cover " << plan.covered << " of " << plan.roi_voxels
              << " ROI voxels, tour " << plan.tour_length_m << " m (" << plan.seconds["total"].get<double>()
              << " s) -> " << (out / "plan.json").string() << "\n";
  }
  return 0;
}

int runBuild(const BuildArgs& a) {
  const coverage::RobotModel model = coverage::RobotModel::load(a.urdf);
  coverage::IrmOptions options;
  options.samples = a.samples;
  options.seed = a.common.seed;
  options.spec.camera_link = a.camera_link;
  if (model.linkIndex(a.camera_link) < 0) {
    throw InputError("--camera-link", "the robot has no link '" + a.camera_link + "'");
  }
  coverage::IrmBuildSummary summary;
  const coverage::InverseReachabilityMap map = coverage::InverseReachabilityMap::build(model, options, &summary);
  map.save(a.out);
  if (a.common.json) {
    printJson({{"summary", summary.toJson()}, {"map", map.info()}, {"out", a.out}});
  } else if (!a.common.quiet) {
    std::cout << "irm: " << summary.accepted << " of " << summary.samples << " postures kept in "
              << map.bins().size() << " bins (" << summary.seconds << " s) -> " << a.out << "\n";
  }
  return 0;
}

int runInfo(const InfoArgs& a) {
  const coverage::InverseReachabilityMap map = coverage::InverseReachabilityMap::load(a.file);
  const nlohmann::json info = map.info();
  if (a.common.json) {
    printJson(info);
  } else if (!a.common.quiet) {
    std::cout << info.dump(2) << "\n";
  }
  return 0;
}

}  // namespace

void registerCoverageCommands(CLI::App& app, CommandRegistry& registry) {
  CLI::App* coverage = app.add_subcommand("coverage", std::string(systemSummary("coverage")));
  coverage->require_subcommand(1);
  CLI::App* irm = coverage->add_subcommand("irm", "Inverse reachability maps of a humanoid's head camera");
  irm->require_subcommand(1);

  auto build = std::make_shared<BuildArgs>();
  CLI::App* b = registry.addVerb(*irm, "build", "Sample stable double-support postures into an IRM (SQLite)",
                                 "hnav coverage irm build --urdf nao.urdf --samples 10000 --seed 1 --out irm.sqlite",
                                 [build] { return runBuild(*build); });
  b->add_option("--urdf", build->urdf, "Robot URDF")->required();
  b->add_option("--camera-link", build->camera_link, "Camera link (default CameraTop_optical_frame)");
  b->add_option("--samples", build->samples, "Postures to draw")->check(numberIn(1, 1e8));
  b->add_option("--out", build->out, "Output SQLite file")->required();
  CommandRegistry::addCommonOptions(b, build->common, false, true);

  auto info = std::make_shared<InfoArgs>();
  CLI::App* i = registry.addVerb(*irm, "info", "Bins, entries, camera heights and costs of an IRM",
                                 "hnav coverage irm info irm.sqlite --json", [info] { return runInfo(*info); });
  i->add_option("file", info->file, "IRM SQLite file")->required();
  CommandRegistry::addCommonOptions(i, info->common, false, false);

  auto plan = std::make_shared<PlanArgs>();
  CLI::App* p = registry.addVerb(
      *coverage, "plan", "Viewing poses and a tour that cover a scene's region of interest (plan.json, PLY, pictures)",
      "hnav coverage plan --scene cupboard.dae --articulate door=1 --robot nao.urdf --irm irm.sqlite --out plan",
      [plan] { return runPlan(*plan); });
  p->add_option("--scene", plan->scene, "Scene (Collada, glTF, OBJ, PLY …) or OctoMap (.bt, .ot)")->required();
  p->add_option("--roi", plan->roi, "Region of interest: node:NAME, material:NAME or box:x0,y0,z0,x1,y1,z1 "
                                    "(repeatable; default the scene's target*/roi* nodes)");
  p->add_option("--robot", plan->robot, "Robot URDF")->required();
  p->add_option("--camera-link", plan->camera_link, "Camera link (default CameraTop_optical_frame)");
  p->add_option("--irm", plan->irm, "Inverse reachability map (hnav coverage irm build)")->required();
  p->add_option("--resolution", plan->resolution, "Voxel edge in metres (default 0.05)")->check(numberIn(0.005, 1.0));
  p->add_option("--articulate", plan->articulate, "Articulation state NAME=P, P in [0, 1] (repeatable; *=P sets all)");
  p->add_option("--up-axis", plan->up_axis, "Which file axis points up: z (default), y, x, -z, -y, -x");
  p->add_option("--start", plan->start, "Robot start X,Y in metres (default: the free floor farthest from obstacles)")
      ->delimiter(',')->expected(2)->check(numberIn(-1e6, 1e6));
  p->add_option("--range", plan->range, "Camera range in metres (default 1.5)")->check(numberIn(0.1, 100.0));
  p->add_option("--rays", plan->rays, "Rays per ROI voxel (default 512)")->check(numberIn(1, 100000));
  p->add_option("--ray-sampling", plan->ray_sampling, "equal-area (default) or random (Dornhege's baseline)");
  p->add_option("--orientations", plan->orientations, "Camera poses per candidate voxel (default 24)")
      ->check(numberIn(1, 10000));
  p->add_option("--max-voxels", plan->max_voxels, "Candidate voxels per round (default 500)")->check(numberIn(1, 1e7));
  p->add_flag("--no-render", plan->no_render, "No pictures (overview.png, cutaway.png)");
  p->add_flag("--no-aim", plan->no_aim, "No candidates aimed at the ROI voxels the rounds left unseen");
  p->add_option("--robot-radius", plan->robot_radius, "Walking radius in metres (default 0.1)")->check(numberIn(0, 10));
  p->add_option("--cover", plan->cover, "Set cover: auto (default), greedy or exact (CBC)");
  p->add_flag("--observable", plan->observable, "Also find the observable ROI exhaustively and report its coverage");
  CommandRegistry::addCommonOptions(p, plan->common, true, true);
}

}  // namespace hnav::cli
