// The demo's nbv section: a few greedy next-best-view steps (ch. 6.4.6) on the thesis's cupboard (or, without the
// data, a generated kitchen) at small sizes, on GLES 3.2 or, without EGL, on the CPU references.

#include <optional>

#include "demo/format.hpp"
#include "hnav/core/io.hpp"
#include "hnav/demo/demo.hpp"
#include "hnav/nbv/plan_job.hpp"
#include "hnav/scene/generator.hpp"
#include "hnav/scene/load.hpp"

namespace hnav::demo {

nlohmann::json addNbvSection(HtmlReport& report, const DemoOptions& options, Progress* progress) {
  ReportSection& section = report.addSection("nbv", "Next-best views in articulated scenes");
  section.paragraph(
      "Chapter 6 covers regions of interest inside cupboards: per articulation candidate a utility map is estimated "
      "on the GPU (cost map, shortest paths, panoramas at the openings, integral images), the best cells are checked "
      "by rendering with sampled orientations, and the view with the highest utility = gain factor x new texels - "
      "cost is taken; red texels are still unobserved, green ones observed. Coverage counts the texels that a "
      "camera at 0.5-0.6 m can see at all.");
  const std::filesystem::path dir = options.out / "nbv";
  ensureDirectory(dir);
  nbv::PlanJob job;
  job.out = dir;
  const auto cupboard = options.use_data_dir ? findDataFile("scenes/cupboard.dae") : std::nullopt;
  if (cupboard) {
    job.scene_file = *cupboard;
  } else {
    scene::GeneratorOptions generator;
    generator.seed = options.seed;
    generator.textures = false;
    generator.min_cupboards = generator.max_cupboards = 2;
    job.scene_file = dir / "kitchen.glb";
    scene::exportScene(scene::generateScene(generator), job.scene_file);
  }
  // Small sizes: the section takes about a second.
  job.options.candidates.obstacles.cells = 64;
  job.options.texels.texel_size = 0.04;
  job.options.camera_width = 96;
  job.options.orientations = 6;
  job.options.checked_cells = 2;
  job.options.panorama.width = 128;
  job.options.panorama.face_size = 64;
  job.options.max_steps = 4;
  job.observable.stride = 4;
  job.picture_width = 320;
  progress->update(0.1, "nbv: planning");
  std::unique_ptr<gl::Context> context;
  try {
    context = std::make_unique<gl::Context>(gl::Context::create());
  } catch (const gl::GlUnavailable& e) {
    section.note(std::string("No GLES 3.2 context, so the CPU references plan: ") + e.what());
  }
  const nlohmann::json plan = nbv::runPlanJob(job, context.get());
  const auto& steps = plan["steps"];
  if (!steps.empty()) {
    section.pngFigure(readFile(dir / "step_01.png"), "Step 1");
    const std::string last = steps.size() < 10 ? "0" + std::to_string(steps.size()) : std::to_string(steps.size());
    section.pngFigure(readFile(dir / ("step_" + last + ".png")), "Step " + std::to_string(steps.size()));
    // The last step with a utility map (a fallback step, taken when no ranked view gained, has none).
    std::string utility;
    for (const auto& file : plan["files"]) {
      if (file.get<std::string>().rfind("utility_", 0) == 0) utility = file.get<std::string>();
    }
    if (!utility.empty()) {
      section.pngFigure(readFile(dir / utility), "Utility map of step " + std::to_string(std::stoi(utility.substr(8))) +
                                                     " (north up; yellow to red: estimated gain, blue to white: "
                                                     "utility, white dot: the chosen cell)");
    }
  }
  section.metrics({{"scene", job.scene_file.filename().string()},
                   {"implementation", plan["implementation"].get<std::string>()},
                   {"steps", std::to_string(steps.size())},
                   {"observable texels", std::to_string(plan["observable"]["observable_texels"].get<std::size_t>()) +
                                             " of " + std::to_string(plan["observable"]["texels"].get<std::size_t>())},
                   {"coverage of the observable texels", fixed(100.0 * plan["coverage_observable"].get<double>(), 1) + " %"},
                   {"mean step", fixed(plan["mean_step_seconds"].get<double>(), 2) + " s"}});
  progress->update(1.0, "nbv: done");
  return {{"steps", steps.size()},
          {"implementation", plan["implementation"]},
          {"coverage_observable", plan["coverage_observable"]},
          {"observable_texels", plan["observable"]["observable_texels"]}};
}

}  // namespace hnav::demo
