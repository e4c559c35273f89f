// The demo's coverage section: a humanoid's viewing poses and tour (ch. 5.6) over a generated kitchen with every
// door open, at small sizes, with the plan's pictures (GLES 3.2, or the ray caster without EGL).

#include <optional>

#include "demo/format.hpp"
#include "hnav/core/io.hpp"
#include "hnav/coverage/humanoid_urdf.hpp"
#include "hnav/coverage/plan_render.hpp"
#include "hnav/coverage/planner.hpp"
#include "hnav/demo/demo.hpp"
#include "hnav/scene/generator.hpp"

namespace hnav::demo {

nlohmann::json addCoverageSection(HtmlReport& report, const DemoOptions& options, Progress* progress) {
  ReportSection& section = report.addSection("coverage", "Covering a kitchen with a humanoid's head camera");
  section.paragraph(
      "Chapter 5 plans where a humanoid stands and how it bends so that its head camera sees every surface of a "
      "region of interest: rays from the ROI voxels rank free voxels, camera orientations come from the inverse "
      "reachability map (IRM) of stable double-support postures, each candidate's cheapest whole-body "
      "configuration is checked against the scene, candidates are aimed at what stays unseen, a set cover picks "
      "few poses and an open TSP tour visits them. Green ROI voxels are seen, red ones are not; blue boxes are "
      "the robot's collision shapes at each pose, yellow lines its camera's frustum.");
  const std::filesystem::path dir = options.out / "coverage";
  ensureDirectory(dir);
  progress->update(0.05, "coverage: robot and IRM");
  const auto nao = options.use_data_dir ? findDataFile("robots/nao/nao.urdf") : std::nullopt;
  const coverage::RobotModel robot = nao ? coverage::RobotModel::load(nao->string())
                                         : coverage::RobotModel::fromString(coverage::smallHumanoidUrdf(), "small humanoid");
  if (!nao) section.note("The Nao's URDF is not in $HNAV_DATA_DIR, so a small humanoid with its proportions plans.");
  coverage::IrmOptions irm_options;
  irm_options.samples = 2000;
  irm_options.seed = options.seed;
  const coverage::InverseReachabilityMap irm = coverage::InverseReachabilityMap::build(robot, irm_options);
  progress->update(0.3, "coverage: planning");
  scene::GeneratorOptions generator;
  generator.seed = options.seed;
  generator.textures = false;
  generator.min_cupboards = generator.max_cupboards = 2;
  const scene::Scene kitchen = scene::generateScene(generator);
  const coverage::SceneMap map =
      coverage::voxeliseScene(kitchen, scene::ArticulationState::uniform(kitchen, 1.0), {}, {});
  coverage::CoveragePlannerOptions planner;
  planner.viewpoints.max_voxels = 150;
  planner.viewpoints.orientations = 12;
  planner.seed = options.seed;
  const coverage::CoveragePlan plan = coverage::planCoverage(map, robot, irm, planner);
  progress->update(0.7, "coverage: observable voxels and pictures");
  const std::vector<std::uint8_t> observable = coverage::observableRoi(map, robot, irm, planner);
  std::size_t n = 0, seen = 0;
  for (std::size_t i = 0; i < observable.size(); ++i) {
    n += observable[i];
    seen += observable[i] != 0 && plan.covered_flags[i] != 0 ? 1 : 0;
  }
  const double of_observable = n > 0 ? static_cast<double>(seen) / static_cast<double>(n) : 0.0;
  coverage::PlanRenderOptions render;
  render.width = 640;
  render.height = 480;
  render.camera = planner.camera;
  const coverage::PlanRenderSummary pictures = coverage::renderPlan(map, plan, robot, render, dir);
  if (!pictures.fallback_reason.empty()) section.note("No GLES 3.2 context, so the ray caster draws: " + pictures.fallback_reason);
  nlohmann::json doc = plan.toJson(robot, map);
  doc["observable_voxels"] = n;
  doc["coverage_of_observable"] = of_observable;
  writeJsonAtomic(dir / "plan.json", doc);
  section.pngFigure(readFile(dir / "cutaway.png"), "The plan from above, cut 0.6 m over the floor");
  section.pngFigure(readFile(dir / "overview.png"), "The whole kitchen");
  const double best3 = doc["tradeoff"]["best_3_poses"]["fraction_of_roi"].get<double>();
  const double all = doc["tradeoff"]["all_poses"]["fraction_of_roi"].get<double>();
  section.metrics({{"robot", robot.name() + " (" + std::to_string(irm.entryCount()) + " IRM postures)"},
                   {"ROI voxels", std::to_string(plan.roi_voxels)},
                   {"observable ROI voxels", std::to_string(n)},
                   {"covered of the observable", fixed(100.0 * of_observable, 1) + " %"},
                   {"poses", std::to_string(plan.poses.size())},
                   {"best 3 poses / all poses (of the ROI)", fixed(100.0 * best3, 1) + " % / " + fixed(100.0 * all, 1) + " %"},
                   {"tour", fixed(plan.tour_length_m, 2) + " m"},
                   {"plan time", fixed(plan.seconds["total"].get<double>(), 2) + " s"},
                   {"renderer", pictures.renderer}});
  progress->update(1.0, "coverage: done");
  return {{"poses", plan.poses.size()}, {"observable_voxels", n}, {"coverage_observable", of_observable},
          {"tour_m", plan.tour_length_m}};
}

}  // namespace hnav::demo
