// `hnav demo`: a small run of every system, written to DIR/index.html.

#include <iostream>

#include "command.hpp"
#include "hnav/demo/demo.hpp"

namespace hnav::cli {
namespace {

struct DemoArgs {
  CommonOptions common;
  bool no_data = false;
};

int runDemoVerb(const DemoArgs& a) {
  demo::DemoOptions options;
  options.out = a.common.out.empty() ? "demo-out" : a.common.out;
  options.seed = a.common.seed;
  options.use_data_dir = !a.no_data;
  const auto progress = makeProgress(a.common);
  const demo::DemoSummary summary = demo::runDemo(options, progress.get());
  if (a.common.json) printJson(summary.toJson());
  else if (!a.common.quiet) std::cout << summary.index.string() << "\n";
  return 0;
}

}  // namespace

void registerDemoCommand(CLI::App& app, CommandRegistry& registry) {
  auto args = std::make_shared<DemoArgs>();
  CLI::App* v = registry.addVerb(app, "demo", std::string(systemSummary("demo")),
                                 "hnav demo --out demo-out", [args] { return runDemoVerb(*args); });
  v->add_flag("--no-data", args->no_data, "Do not show real data from $HNAV_DATA_DIR even when present");
  CommandRegistry::addCommonOptions(v, args->common, true, true);
}

}  // namespace hnav::cli
