// `hnav gl info`: which EGL platform and GLES context this machine gives, and the features ch. 6 needs.

#include <iostream>

#include "command.hpp"
#include "hnav/gl/context.hpp"

namespace hnav::cli {
namespace {

struct InfoArgs {
  int device = -1;
  CommonOptions common;
};

int runInfo(const InfoArgs& a) {
  gl::ContextOptions options;
  options.device = a.device;
  gl::Context context = gl::Context::create(options);
  const gl::Features features = context.features();
  if (a.common.json) {
    nlohmann::json document = features.toJson();
    document["extension_names"] = features.extensions;
    printJson(document);
  } else if (!a.common.quiet) {
    std::cout << features.briefReport() << "\n";
  }
  return 0;
}

}  // namespace

void registerGlCommands(CLI::App& app, CommandRegistry& registry) {
  CLI::App* gl = app.add_subcommand("gl", std::string(systemSummary("gl")));
  gl->require_subcommand(1);
  auto info = std::make_shared<InfoArgs>();
  CLI::App* verb = registry.addVerb(*gl, "info", "Show the EGL platform, GL renderer and feature probes",
                                    "hnav gl info --json", [info] {
                                      try {
                                        return runInfo(*info);
                                      } catch (const gl::GlUnavailable& e) {
                                        std::cerr << "hnav: error: gl: " << e.what() << "\n";
                                        return 1;
                                      }
                                    });
  verb->add_option("--device", info->device, "EGL device index (-1: first that works)")
      ->check(numberIn(-1, 1024));
  CommandRegistry::addCommonOptions(verb, info->common, false, false);
}

}  // namespace hnav::cli
