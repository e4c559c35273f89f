#pragma once
/// @file
/// Demonstration corpora (docs/formats.md): per description the map, start, goal, the raw text and its grounded
/// action sequence (instructions by their slots, so a corpus survives changes to action numbering). Grounding
/// rebuilds each route's MDP and finds every instruction in it.

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hnav/directions/instruction_mdp.hpp"
#include "hnav/directions/max_ent_irl.hpp"

namespace hnav::directions {

/// A route to describe: the map file (as written; resolved by resolveMapPath) and WGS84 start and goal.
struct RouteRequest {
  std::string map;
  GeoPoint from, to;
  nlohmann::json toJson() const;
  static RouteRequest fromJson(const nlohmann::json& json, const std::string& source);
};

/// One demonstration.
struct CorpusEntry {
  RouteRequest route;
  std::string text;                      ///< the description as written (or generated)
  std::vector<nlohmann::json> actions;   ///< Instruction::toJson() of each instruction, start to goal (empty: raw)
  std::string origin = "sampled";        ///< "human", "sampled", …
  std::string id;                        ///< optional: the description's name ("mc01-a")
  std::string route_id;                  ///< optional: which route of the corpus ("mc01")
  std::string style;                     ///< optional: "landmark", "street", "terse", "chatty" …
  std::string split;                     ///< optional: "train" / "test" (a fixed split by route)
  nlohmann::json grounding;              ///< optional: what annotate found (confidence, snippets), null if none
};

/// A corpus file.
struct Corpus {
  std::vector<CorpusEntry> entries;
  nlohmann::json toJson() const;
  /// Throws InputError(path, …) for a malformed file.
  static Corpus load(const std::filesystem::path& path);
  void save(const std::filesystem::path& path) const;
  /// The entries whose split (or, for a name starting with "style:", whose style) is `name`; all for "". Names
  /// joined by commas ("test,style:street") select the entries in all of them.
  Corpus subset(const std::string& name) const;
};

/// Reads {"routes": [{"map", "from": [lat, lon], "to": [lat, lon]}, …]}.
std::vector<RouteRequest> loadRoutes(const std::filesystem::path& path);

/// A map path as given if it exists, else relative to $HNAV_DATA_DIR (so corpora can say "osm/monaco.osm.gz").
std::filesystem::path resolveMapPath(const std::string& map);

/// Maps, routes and MDPs for a set of route requests, with the demonstrations grounded in them.
struct GroundedCorpus {
  std::map<std::string, std::shared_ptr<const WalkingMap>> maps;  ///< by the request's map string
  std::vector<InstructionMdp> mdps;                               ///< one per distinct route
  std::vector<std::shared_ptr<const WalkingMap>> mdp_maps;        ///< the map of each MDP
  std::vector<Demonstration> demonstrations;
  /// The MDP index of a request, building map, route and MDP on first use.
  int addRoute(const RouteRequest& request, const InstructionMdpOptions& options = {});
};

/// Grounds every entry: throws InputError(source, …) naming the entry when an instruction is not a valid action
/// of its route.
GroundedCorpus groundCorpus(const Corpus& corpus, const std::string& source, const InstructionMdpOptions& options = {});

/// The id of the action whose instruction equals `instruction` (by its JSON), −1 when none does.
int findAction(const InstructionMdp& mdp, const nlohmann::json& instruction);

}  // namespace hnav::directions
