// `hnav nbv cost-map`: a scene's floor grid and cost map (Alg. 6.1); `hnav nbv plan`: the greedy next-best-view
// plan (ch. 6.4.6); `hnav nbv bench`: Table 6.2 of thesis ch. 6 — each GPU kernel's time beside its CPU reference.

#include <filesystem>
#include <iostream>
#include <optional>

#include "command.hpp"
#include "hnav/core/error.hpp"
#include "hnav/core/io.hpp"
#include "hnav/nbv/bench.hpp"
#include "hnav/nbv/cost_map_job.hpp"
#include "hnav/nbv/plan_job.hpp"

namespace hnav::cli {
namespace {

struct BenchArgs {
  std::vector<int> sizes{256};
  int repetitions = 10;
  int warmup = 1;
  int device = -1;
  std::vector<std::string> only;
  CommonOptions common;
};

struct CostMapArgs {
  nbv::CostMapJob job;
  std::string scene, out;
  bool cpu = false;
  int device = -1;
  CommonOptions common;
};

struct PlanArgs {
  nbv::PlanJob job;
  std::string scene, out, heights = "0.5:0.6";
  bool cpu = false;
  int device = -1;
  CommonOptions common;
};

int runPlan(PlanArgs& a) {
  a.job.scene_file = a.scene;
  a.job.out = a.out;
  nbv::parseCameraHeights(a.heights, a.job.options);
  requireValid(a.job, "plan job");
  std::optional<gl::Context> context;
  if (!a.cpu) {
    gl::ContextOptions context_options;
    context_options.device = a.device;
    try {
      context.emplace(gl::Context::create(context_options));
    } catch (const gl::GlUnavailable& e) {
      if (!a.common.quiet) std::cerr << "hnav: note: no GL (" << e.what() << "): the CPU references plan\n";
    }
  }
  const nlohmann::json summary = nbv::runPlanJob(a.job, context ? &*context : nullptr);
  if (a.common.json) {
    printJson(summary);
  } else if (!a.common.quiet) {
    std::cout << summary["steps"].size() << " steps (" << summary["implementation"].get<std::string>()
              << "): " << 100.0 * summary["coverage_observable"].get<double>() << " % of the observable texels ("
              << summary["observable"]["observable_texels"] << " of " << summary["observable"]["texels"]
              << "), mean step " << summary["mean_step_seconds"].get<double>() << " s -> " << a.out << "\n";
  }
  return 0;
}

int runCostMap(CostMapArgs& a) {
  a.job.scene_file = a.scene;
  a.job.out = a.out;
  requireValid(a.job, "cost map job");
  std::optional<gl::Context> context;
  if (!a.cpu) {
    gl::ContextOptions context_options;
    context_options.device = a.device;
    context.emplace(gl::Context::create(context_options));
  }
  const nlohmann::json summary = nbv::runCostMapJob(a.job, context ? &*context : nullptr);
  if (a.common.json) {
    printJson(summary);
  } else if (!a.common.quiet) {
    std::cout << "cost map " << summary["width"] << " x " << summary["height"] << " cells of "
              << summary["resolution_m"].get<double>() << " m (" << summary["implementation"].get<std::string>()
              << ") -> " << a.out << "\n";
  }
  return 0;
}

int runBench(const BenchArgs& a) {
  nbv::BenchOptions options;
  options.sizes = a.sizes;
  options.repetitions = a.repetitions;
  options.warmup = a.warmup;
  options.seed = a.common.seed;
  options.only = a.only;
  requireValid(options, "bench options");
  gl::ContextOptions context_options;
  context_options.device = a.device;
  const gl::Context context = gl::Context::create(context_options);
  const std::unique_ptr<Progress> progress = makeProgress(a.common);
  const nbv::BenchReport report = nbv::runBench(options, context, nbv::benchKernels(), progress.get());
  const std::string markdown = report.toMarkdown();
  if (!a.common.out.empty()) {
    std::filesystem::create_directories(a.common.out);
    writeJsonAtomic(std::filesystem::path(a.common.out) / "bench.json", report.toJson());
    writeFileAtomic(std::filesystem::path(a.common.out) / "bench.md", markdown);
  }
  if (a.common.json) {
    printJson(report.toJson());
  } else if (!a.common.quiet) {
    std::cout << markdown;
  }
  return 0;
}

}  // namespace

void registerNbvCommands(CLI::App& app, CommandRegistry& registry) {
  CLI::App* nbv = app.add_subcommand("nbv", std::string(systemSummary("nbv")));
  nbv->require_subcommand(1);

  auto cost = std::make_shared<CostMapArgs>();
  CLI::App* c = registry.addVerb(
      *nbv, "cost-map", "A scene's floor grid and inflation cost map (Alg. 6.1): pictures + cost_map.json",
      "hnav nbv cost-map cupboard.dae --articulate door=1 --cells 256 --out cost/", [cost] {
        try {
          return runCostMap(*cost);
        } catch (const gl::GlUnavailable& e) {
          std::cerr << "hnav: error: gl: " << e.what() << " (--cpu computes the exact map without GL)\n";
          return 1;
        }
      });
  nbv::CostMapJob& job = cost->job;
  c->add_option("scene", cost->scene, "Scene file (Collada, glTF 2, OBJ, PLY, URDF)")->required();
  c->add_option("--articulate", job.articulate, "NAME=P with P in [0,1] (repeatable; others stay at 0)");
  c->add_option("--cells", job.obstacles.cells, "Cells along the floor's longer side (default 256)")
      ->check(numberIn(2, 8192));
  c->add_option("--min-height", job.obstacles.min_height, "Metres above the floor below which nothing blocks (0.02)")
      ->check(numberIn(-1e3, 1e3));
  c->add_option("--max-height", job.obstacles.max_height, "Metres above the floor above which nothing blocks (1.0)")
      ->check(numberIn(-1e3, 1e3));
  c->add_option("--cost-distance", job.cost.cost_distance, "Lethal margin around obstacles, metres (0.1)")
      ->check(numberIn(0, 1e3));
  c->add_option("--edge-cost", job.cost.edge_cost, "Cost at the margin, metres of path (0.1)")->check(numberIn(0, 1e6));
  c->add_option("--decay", job.cost.decay, "Exponential decay of the cost beyond the margin, 1/m (10)")
      ->check(numberIn(0, 1e6));
  c->add_option("--refine-passes", job.cost.refine_passes, "Extra step-1 jump-flood passes (JFA+k, default 0)")
      ->check(numberIn(0, 8));
  c->add_flag("--cpu", cost->cpu, "Compute the exact CPU reference only (no GL)");
  c->add_option("--device", cost->device, "EGL device index (-1: first that works)")->check(numberIn(-1, 1024));
  c->add_option("--out", cost->out, "Output directory")->required();
  CommandRegistry::addCommonOptions(c, cost->common, false, false);
  auto plan = std::make_shared<PlanArgs>();
  CLI::App* pl = registry.addVerb(
      *nbv, "plan", "Greedy next-best-view plan (ch. 6.4.6): plan.json, a picture and a utility map per step",
      "hnav nbv plan cupboard.dae --camera-height 0.5:0.6 --cost-distance 0.1 --gain-factor 1e-4 --out plan/",
      [plan] { return runPlan(*plan); });
  nbv::NbvOptions& o = plan->job.options;
  pl->add_option("scene", plan->scene, "Scene file (Collada, glTF 2, OBJ, PLY, URDF)")->required();
  pl->add_option("--camera-height", plan->heights, "Camera heights above the camera surfaces, MIN:MAX metres (0.5:0.6)");
  pl->add_option("--cost-distance", o.candidates.cost.cost_distance, "Lethal margin around obstacles, metres (0.1)")
      ->check(numberIn(0, 1e3));
  pl->add_option("--gain-factor", o.utility.gain_factor, "U = gain factor x texels - cost (1e-4)")->check(numberIn(0, 1e6));
  pl->add_option("--cells", o.candidates.obstacles.cells, "Floor cells along the longer side (128)")->check(numberIn(2, 8192));
  pl->add_option("--texel-size", o.texels.texel_size, "Edge of a region-of-interest texel, metres (0.01)")
      ->check(numberIn(1e-4, 10));
  pl->add_option("--camera-width", o.camera_width, "Robot camera width, pixels (320)")->check(numberIn(8, 4096));
  pl->add_option("--orientations", o.orientations, "Directions sampled per checked pose (16)")->check(numberIn(0, 4096));
  pl->add_option("--checked-cells", o.checked_cells, "Cells per candidate checked by Alg. 6.4, per list (4)")
      ->check(numberIn(1, 1024));
  pl->add_option("--max-steps", o.max_steps, "Steps at most (100)")->check(numberIn(1, 100000));
  pl->add_option("--gain-floor", o.gain_floor,
                 "Share of the unseen observable texels a view should see before smaller ones count (0.05)")
      ->check(numberIn(0, 1));
  pl->add_option("--state-margin", o.state_margin,
                 "Utility a view that moves an object must gain over the best that moves none, metres (0.1)")
      ->check(numberIn(0, 1e6));
  pl->add_option("--new-panoramas", o.new_panoramas,
                 "Panoramas a step renders for the first time at most, the rest later (24; 0: no limit)")
      ->check(numberIn(0, 1000000));
  pl->add_flag("!--no-cull", o.cull_views,
               "Render every checked view, also those with no unseen region texel in their frustum (same plan, slower)");
  pl->add_option("--panorama-width", o.panorama.width, "Equirectangular width, pixels, even (512)")->check(numberIn(2, 8192));
  pl->add_option("--face-size", o.panorama.face_size, "Cube-map face size, texels (256)")->check(numberIn(1, 4096));
  pl->add_option("--observable-stride", plan->job.observable.stride, "Floor cells between sampled positions (2)")
      ->check(numberIn(1, 1024));
  pl->add_option("--ground-truth", plan->job.ground_truth_stride,
                 "Exhaustive utility map of step 1 at every n-th cell (0: none)")->check(numberIn(0, 1024));
  pl->add_option("--top-k", plan->job.top_k, "k of the ground truth's top-k overlap (20)")->check(numberIn(1, 100000));
  pl->add_flag("--cpu", plan->cpu, "Use the CPU references only (no GL)");
  pl->add_option("--device", plan->device, "EGL device index (-1: first that works)")->check(numberIn(-1, 1024));
  pl->add_option("--out", plan->out, "Output directory")->required();
  CommandRegistry::addCommonOptions(pl, plan->common, false, false);
  auto bench = std::make_shared<BenchArgs>();
  CLI::App* b = registry.addVerb(
      *nbv, "bench", "Table 6.2: each GPU kernel (mean ± sd) beside its CPU reference, markdown + JSON",
      "hnav nbv bench --sizes 64,256 --repetitions 10 --out bench-nbv", [bench] {
        try {
          return runBench(*bench);
        } catch (const gl::GlUnavailable& e) {
          std::cerr << "hnav: error: gl: " << e.what() << "\n";
          return 1;
        }
      });
  b->add_option("--sizes", bench->sizes, "Grid sizes n (n x n cells), comma-separated (default 256)")
      ->delimiter(',')
      ->check(numberIn(8, 4096));
  b->add_option("--repetitions", bench->repetitions, "Timed runs per kernel and size (default 10)")
      ->check(numberIn(2, 10000));
  b->add_option("--warmup", bench->warmup, "Untimed runs before them (default 1)")->check(numberIn(0, 1000));
  b->add_option("--only", bench->only, "Run only kernels whose name contains this text (repeatable)");
  b->add_option("--device", bench->device, "EGL device index (-1: first that works)")->check(numberIn(-1, 1024));
  CommandRegistry::addCommonOptions(b, bench->common, true, true);
}

}  // namespace hnav::cli
