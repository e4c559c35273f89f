// `hnav coverage irm build|info`: the inverse reachability map of a humanoid's head camera (ch. 5.4–5.5).

#include <iostream>

#include "command.hpp"
#include "hnav/core/error.hpp"
#include "hnav/coverage/irm.hpp"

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
}

}  // namespace hnav::cli
