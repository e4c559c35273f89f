#include "hnav/demo/demo.hpp"

#include "hnav/core/error.hpp"
#include "hnav/core/io.hpp"

namespace hnav::demo {

nlohmann::json DemoSummary::toJson() const {
  return {{"index", index.string()}, {"sections", sections}, {"numbers", numbers}, {"seconds", seconds}};
}

FloorPlanOptions demoFloorPlanOptions(std::uint64_t seed) {
  FloorPlanOptions options;
  options.width_m = 30.0;
  options.height_m = 20.0;
  options.margin_m = 1.2;  // room for the scale bar outside the building
  options.seed = seed;
  return options;
}

bool DemoOptions::isValid(std::string* why) const {
  if (!out.empty()) return true;
  if (why != nullptr) *why = "out must name an output directory";
  return false;
}

DemoSummary runDemo(const DemoOptions& options, Progress* progress) {
  requireValid(options, "demo options");
  Stopwatch watch;
  ensureDirectory(options.out);
  SilentProgress silent;
  Progress* p = progress != nullptr ? progress : &silent;
  HtmlReport report("hnav demo",
                    "A small run of every hnav system on data hnav generates itself (seed " +
                        std::to_string(options.seed) +
                        "), with real public data where it was found. Every number on this page was computed "
                        "in this run.");
  DemoSummary summary;
  {
    ScopedProgress core(p, 0.0, 0.15);
    summary.numbers["core"] = addCoreSection(report, options, &core);
    summary.sections.push_back("core");
  }
  {
    ScopedProgress tsp(p, 0.15, 0.3);
    summary.numbers["tsp"] = addTspSection(report, options, &tsp);
    summary.sections.push_back("tsp");
  }
  {
    ScopedProgress explore(p, 0.3, 0.55);
    summary.numbers["explore"] = addExploreSection(report, options, &explore);
    summary.sections.push_back("explore");
  }
  {
    ScopedProgress features(p, 0.55, 0.7);
    summary.numbers["features"] = addFeaturesSection(report, options, &features);
    summary.sections.push_back("features");
  }
  {
    ScopedProgress scene(p, 0.7, 0.85);
    summary.numbers["scene"] = addSceneSection(report, options, &scene);
    summary.sections.push_back("scene");
  }
  {
    ScopedProgress directions(p, 0.85, 1.0);
    summary.numbers["directions"] = addDirectionsSection(report, options, &directions);
    summary.sections.push_back("directions");
  }
  summary.index = options.out / "index.html";
  report.save(summary.index);
  p->update(1.0, "done");
  p->finish();
  summary.seconds = watch.wallSeconds();
  return summary;
}

}  // namespace hnav::demo
