// hnav: one command-line tool for the systems of "Robot Navigation in Human Environments" implemented so far.
// Exit codes: 0 success, 1 bad input (one line "hnav: error: <file>: <what>"), 2 usage error, 3 internal error,
// 4 an experiment ran but failed its success criterion (e.g. exploration below 99 %).

#include <exception>
#include <iostream>

#include <CLI/CLI.hpp>

#include "command.hpp"
#include "hnav/core/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"hnav — robot navigation in human environments: route directions, TSP-guided exploration, RGB-D "
               "descriptors, RGB-D SLAM, articulated 3D scenes and their headless rendering",
               "hnav"};
  app.set_version_flag("--version", std::string("hnav ") + HNAV_VERSION);
  app.require_subcommand(1);
  app.footer("Run 'hnav <system> --help' for a system's verbs, 'hnav <system> <verb> --help' for a verb.");

  hnav::cli::CommandRegistry registry;
  // Only the systems whose modules were built (HNAV_WITH_<MODULE>, apps/hnav/CMakeLists.txt) have verbs.
#ifdef HNAV_HAVE_VIZ
  hnav::cli::registerMapCommands(app, registry);
#endif
#ifdef HNAV_HAVE_TSP
  hnav::cli::registerTspCommands(app, registry);
#endif
#ifdef HNAV_HAVE_EXPLORE
  hnav::cli::registerExploreCommands(app, registry);
#endif
#ifdef HNAV_HAVE_FEATURES
  hnav::cli::registerFeaturesCommands(app, registry);
#endif
#ifdef HNAV_HAVE_SLAM
  hnav::cli::registerSlamCommands(app, registry);
#endif
#ifdef HNAV_HAVE_GL
  hnav::cli::registerGlCommands(app, registry);
#endif
#ifdef HNAV_HAVE_SCENE
  hnav::cli::registerSceneCommands(app, registry);
#endif
#ifdef HNAV_HAVE_DIRECTIONS
  hnav::cli::registerDirectionsCommands(app, registry);
#endif
#ifdef HNAV_HAVE_DEMO
  hnav::cli::registerDemoCommand(app, registry);
#endif

  try {
    app.parse(argc, argv);
  } catch (const CLI::ValidationError& e) {  // a value out of its range: bad input, not a usage error
    std::cerr << "hnav: error: " << e.what() << "\n";
    return 1;
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints help/version (code 0) or the usage error
    return code == 0 ? 0 : 2;
  }
  try {
    const int code = registry.runParsed();
    return code < 0 ? 2 : code;
  } catch (const hnav::InputError& e) {
    std::cerr << "hnav: error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "hnav: internal error: " << e.what() << "\n";
    return 3;
  }
}
