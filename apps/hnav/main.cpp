// hnav: one command-line tool for the systems of "Robot Navigation in Human Environments" implemented so far.
// Exit codes: 0 success, 1 bad input (one line "hnav: error: <file>: <what>"), 2 usage error, 3 internal error,
// 4 an experiment ran but failed its success criterion (e.g. exploration below 99 %).
//
// This front-end runs the tsp verbs itself (they need only hnav::core, hnav::tsp and hnav::viz) and hands every
// other system to its executable `hnav-<system>` (systems.hpp), so each verb starts with its own libraries only.

#include <vector>

#include "systems.hpp"

int main(int argc, char** argv) {
  using hnav::cli::SystemEntry;
  // Only the systems whose modules were built (HNAV_WITH_<MODULE>, apps/hnav/CMakeLists.txt) are listed.
  const std::vector<SystemEntry> systems = {
#ifdef HNAV_HAVE_VIZ
      {"map"},
#endif
#ifdef HNAV_HAVE_TSP
      {"tsp", &hnav::cli::registerTspCommands},
#endif
#ifdef HNAV_HAVE_EXPLORE
      {"explore"},
#endif
#ifdef HNAV_HAVE_FEATURES
      {"features"},
#endif
#ifdef HNAV_HAVE_SLAM
      {"slam"},
#endif
#ifdef HNAV_HAVE_GL
      {"gl"},
#endif
#ifdef HNAV_HAVE_SCENE
      {"scene"},
#endif
#ifdef HNAV_HAVE_NBV
      {"nbv"},
#endif
#ifdef HNAV_HAVE_DIRECTIONS
      {"directions"},
#endif
#ifdef HNAV_HAVE_COVERAGE
      {"coverage"},
#endif
#ifdef HNAV_HAVE_DEMO
      {"demo"},
#endif
  };
  if (argc > 1) {
    for (const SystemEntry& system : systems) {
      if (system.register_verbs == nullptr && system.name == argv[1]) {
        return hnav::cli::runSystemExecutable(system.name, argv);
      }
    }
  }
  return hnav::cli::runCli(argc, argv, systems);
}
