#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <exception>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>

#include "command.hpp"
#include "hnav/core/error.hpp"
#include "systems.hpp"

namespace hnav::cli {
namespace {

constexpr SystemInfo kSystems[] = {
    {"map", "Occupancy grids (ROS map_server YAML + PGM/PNG)"},
    {"tsp", "Exact (branch-and-cut) and Lin-Kernighan TSP solving of TSPLIB instances"},
    {"explore", "Exploration guided by a user's topo-metric graph (ch. 3)"},
    {"features", "RGB-D feature descriptors (ch. 4.3) and their evaluation (4.5)"},
    {"slam", "RGB-D SLAM (ch. 4.4) and the TUM benchmark's error measures (4.5.3)"},
    {"gl", "Headless OpenGL ES 3.2 (EGL device or Mesa surfaceless)"},
    {"scene", "Articulated 3D scenes: inspect, render, generate"},
    {"nbv", "Next-best-view planning on the GPU (ch. 6): cost maps, shortest paths, benchmarks"},
    {"directions", "Route directions learned from human demonstrations (ch. 2)"},
    {"coverage", "Humanoid camera coverage (ch. 5): robot model, postures, inverse reachability maps"},
    {"demo", "Run a small instance of every system and write DIR/index.html"},
};

}  // namespace

std::string_view systemSummary(std::string_view name) {
  for (const SystemInfo& system : kSystems) {
    if (system.name == name) return system.summary;
  }
  throw std::logic_error("hnav: no system named " + std::string(name));
}

int runCli(int argc, char** argv, std::span<const SystemEntry> systems) {
  CLI::App app{"hnav — robot navigation in human environments: route directions, TSP-guided exploration, RGB-D "
               "descriptors, RGB-D SLAM, articulated 3D scenes and their headless rendering",
               "hnav"};
  app.set_version_flag("--version", std::string("hnav ") + HNAV_VERSION);
  app.require_subcommand(1);
  app.footer("Run 'hnav <system> --help' for a system's verbs, 'hnav <system> <verb> --help' for a verb.");

  CommandRegistry registry;
  for (const SystemEntry& system : systems) {
    if (system.register_verbs != nullptr) {
      system.register_verbs(app, registry);
    } else {
      app.add_subcommand(std::string(system.name), std::string(systemSummary(system.name)));
    }
  }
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

int runSystemExecutable(std::string_view name, char** argv) {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  const std::filesystem::path executable =
      (error ? std::filesystem::path(argv[0]).parent_path() : self.parent_path()) / ("hnav-" + std::string(name));
  ::execv(executable.c_str(), argv);
  std::cerr << "hnav: internal error: " << executable.string() << ": cannot start the " << name
            << " system: " << std::strerror(errno) << " (it is built and installed next to hnav)\n";
  return 3;
}

}  // namespace hnav::cli
