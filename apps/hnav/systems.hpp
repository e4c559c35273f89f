#pragma once
// The systems of the hnav command line (`hnav <system> <verb>`). The front-end `hnav` runs the tsp verbs itself
// and starts every other system as its own executable `hnav-<system>` next to it, so a verb loads only the
// libraries of its own module: `hnav tsp solve` does not map OpenCV, Embree, Assimp or GL before reading its file.
// This header stays free of CLI11 so the executables' small main files compile quickly.

#include <span>
#include <string_view>

namespace CLI {
class App;
}

namespace hnav::cli {

class CommandRegistry;

/// A function that adds one system's verbs (`hnav <system> …`) to the application.
using RegisterVerbs = void (*)(CLI::App& app, CommandRegistry& registry);

/// One system of the command line: its subcommand name and the one-line summary `hnav --help` shows.
struct SystemInfo {
  std::string_view name;
  std::string_view summary;
};

/// The summary of system `name` (every system's register function and the front-end's help use the same line).
/// Throws std::logic_error for an unknown name (a programming error).
std::string_view systemSummary(std::string_view name);

/// A system as one executable sees it: its verbs are registered here, or (null) it is only listed in --help
/// because the front-end hands it to `hnav-<name>`.
struct SystemEntry {
  std::string_view name;
  RegisterVerbs register_verbs = nullptr;
};

/// Parses `argc/argv` against the systems' verbs, runs the parsed verb and returns the process's exit code
/// (0 success, 1 bad input, 2 usage error, 3 internal error, 4 a failed success criterion; see main.cpp).
int runCli(int argc, char** argv, std::span<const SystemEntry> systems);

/// Replaces this process by the executable `hnav-<name>` next to the running one, with the same arguments, so
/// that `hnav <name> …` behaves exactly as if the verbs were built in. Returns only when that fails, after
/// printing one line naming the executable: exit code 3 (the installation is incomplete).
int runSystemExecutable(std::string_view name, char** argv);

/// Each system's verbs (one file per system under apps/hnav/).
void registerMapCommands(CLI::App& app, CommandRegistry& registry);
void registerTspCommands(CLI::App& app, CommandRegistry& registry);
void registerExploreCommands(CLI::App& app, CommandRegistry& registry);
void registerFeaturesCommands(CLI::App& app, CommandRegistry& registry);
void registerSlamCommands(CLI::App& app, CommandRegistry& registry);
void registerGlCommands(CLI::App& app, CommandRegistry& registry);
void registerSceneCommands(CLI::App& app, CommandRegistry& registry);
void registerNbvCommands(CLI::App& app, CommandRegistry& registry);
void registerDirectionsCommands(CLI::App& app, CommandRegistry& registry);
void registerCoverageCommands(CLI::App& app, CommandRegistry& registry);
void registerDemoCommand(CLI::App& app, CommandRegistry& registry);

}  // namespace hnav::cli
