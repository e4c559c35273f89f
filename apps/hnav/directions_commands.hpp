#pragma once
// What the two files of `hnav directions …` share: map loading and the registration of the evaluation verbs.

#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "command.hpp"
#include "hnav/directions/walking_map.hpp"

namespace hnav::cli {

/// Loads an OSM extract (path resolved against the data directory) and, unless `quiet`, warns once on stderr
/// about node references outside the extract.
std::shared_ptr<const directions::WalkingMap> loadWalkingMap(const std::string& path, bool quiet);

/// Registers `directions bench` and `directions follow` under the `directions` command.
void registerDirectionsEvaluationVerbs(CLI::App& dir, CommandRegistry& registry);

}  // namespace hnav::cli
