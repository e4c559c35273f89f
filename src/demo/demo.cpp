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
  // One section per system that is built (HNAV_HAVE_<MODULE>), each with its share of the progress bar.
  struct Section {
    const char* id;
    nlohmann::json (*add)(HtmlReport&, const DemoOptions&, Progress*);
    double weight;
  };
  const Section sections[] = {
      {"core", &addCoreSection, 0.15},
#ifdef HNAV_HAVE_TSP
      {"tsp", &addTspSection, 0.15},
#endif
#ifdef HNAV_HAVE_EXPLORE
      {"explore", &addExploreSection, 0.25},
#endif
#ifdef HNAV_HAVE_FEATURES
      {"features", &addFeaturesSection, 0.15},
#endif
#ifdef HNAV_HAVE_SLAM
      {"slam", &addSlamSection, 0.1},
#endif
#ifdef HNAV_HAVE_SCENE
      {"scene", &addSceneSection, 0.15},
#endif
#ifdef HNAV_HAVE_NBV
      {"nbv", &addNbvSection, 0.1},
#endif
#ifdef HNAV_HAVE_COVERAGE
      {"coverage", &addCoverageSection, 0.1},
#endif
#ifdef HNAV_HAVE_DIRECTIONS
      {"directions", &addDirectionsSection, 0.15},
#endif
  };
  double total = 0.0;
  for (const Section& section : sections) total += section.weight;
  double done = 0.0;
  for (const Section& section : sections) {
    ScopedProgress part(p, done / total, (done + section.weight) / total);
    summary.numbers[section.id] = section.add(report, options, &part);
    summary.sections.push_back(section.id);
    done += section.weight;
  }
  summary.index = options.out / "index.html";
  report.save(summary.index);
  p->update(1.0, "done");
  p->finish();
  summary.seconds = watch.wallSeconds();
  return summary;
}

}  // namespace hnav::demo
