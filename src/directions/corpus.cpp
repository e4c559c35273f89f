#include "hnav/directions/corpus.hpp"

#include <cmath>
#include <utility>

#include "hnav/core/error.hpp"
#include "hnav/core/io.hpp"
#include "hnav/directions/route.hpp"

namespace hnav::directions {
namespace {

GeoPoint readPoint(const nlohmann::json& j, const std::string& source, const char* what) {
  if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number()) {
    throw InputError(source, std::string("'") + what + "' must be [lat, lon]");
  }
  const GeoPoint p{j[0].get<double>(), j[1].get<double>()};
  if (!std::isfinite(p.lat) || !std::isfinite(p.lon) || std::abs(p.lat) > 90 || std::abs(p.lon) > 180) {
    throw InputError(source, std::string("'") + what + "' is not a valid coordinate");
  }
  return p;
}

}  // namespace

nlohmann::json RouteRequest::toJson() const {
  return {{"map", map}, {"from", {from.lat, from.lon}}, {"to", {to.lat, to.lon}}};
}

RouteRequest RouteRequest::fromJson(const nlohmann::json& json, const std::string& source) {
  if (!json.is_object() || !json.contains("map") || !json["map"].is_string() || !json.contains("from") ||
      !json.contains("to")) {
    throw InputError(source, "a route needs 'map', 'from' and 'to'");
  }
  return {json["map"].get<std::string>(), readPoint(json["from"], source, "from"), readPoint(json["to"], source, "to")};
}

nlohmann::json Corpus::toJson() const {
  nlohmann::json items = nlohmann::json::array();
  for (const CorpusEntry& e : entries) {
    nlohmann::json item = e.route.toJson();
    item["text"] = e.text;
    item["origin"] = e.origin;
    item["actions"] = e.actions;
    for (const auto& [key, value] : {std::pair{"id", &e.id}, std::pair{"route_id", &e.route_id},
                                     std::pair{"style", &e.style}, std::pair{"split", &e.split}}) {
      if (!value->empty()) item[key] = *value;
    }
    if (!e.grounding.is_null()) item["grounding"] = e.grounding;
    items.push_back(item);
  }
  return {{"format", "hnav-directions-corpus"}, {"version", 1}, {"descriptions", items}};
}

Corpus Corpus::load(const std::filesystem::path& path) {
  const nlohmann::json json = readJsonFile(path);
  const std::string source = path.string();
  if (!json.is_object() || !json.contains("descriptions") || !json["descriptions"].is_array()) {
    throw InputError(source, "a corpus needs a 'descriptions' array");
  }
  Corpus corpus;
  int index = 0;
  for (const auto& item : json["descriptions"]) {
    const std::string where = source + " description " + std::to_string(index++);
    CorpusEntry e;
    e.route = RouteRequest::fromJson(item, where);
    if (item.contains("text") && item["text"].is_string()) e.text = item["text"];
    if (item.contains("origin") && item["origin"].is_string()) e.origin = item["origin"];
    for (const auto& [key, value] : {std::pair{"id", &e.id}, std::pair{"route_id", &e.route_id},
                                     std::pair{"style", &e.style}, std::pair{"split", &e.split}}) {
      if (item.contains(key) && item[key].is_string()) *value = item[key].get<std::string>();
    }
    if (item.contains("grounding")) e.grounding = item["grounding"];
    if (item.contains("actions")) {
      if (!item["actions"].is_array()) throw InputError(where, "'actions' must be an array");
      for (const auto& a : item["actions"]) e.actions.push_back(a);
    } else if (e.text.empty()) {
      throw InputError(where, "needs a 'text' or an 'actions' array");
    }
    corpus.entries.push_back(std::move(e));
  }
  return corpus;
}

void Corpus::save(const std::filesystem::path& path) const { writeJsonAtomic(path, toJson()); }

Corpus Corpus::subset(const std::string& name) const {
  if (name.empty()) return *this;
  // "a,b": the entries in every one of the comma-separated subsets.
  if (const std::size_t comma = name.find(','); comma != std::string::npos) {
    return subset(name.substr(0, comma)).subset(name.substr(comma + 1));
  }
  Corpus out;
  const bool by_style = name.starts_with("style:");
  const std::string want = by_style ? name.substr(6) : name;
  for (const CorpusEntry& e : entries) {
    if ((by_style ? e.style : e.split) == want) out.entries.push_back(e);
  }
  return out;
}

std::vector<RouteRequest> loadRoutes(const std::filesystem::path& path) {
  const nlohmann::json json = readJsonFile(path);
  if (!json.is_object() || !json.contains("routes") || !json["routes"].is_array() || json["routes"].empty()) {
    throw InputError(path.string(), "a routes file needs a non-empty 'routes' array");
  }
  std::vector<RouteRequest> out;
  for (const auto& r : json["routes"]) out.push_back(RouteRequest::fromJson(r, path.string()));
  return out;
}

std::filesystem::path resolveMapPath(const std::string& map) {
  const std::filesystem::path p(map);
  std::error_code ec;
  if (std::filesystem::exists(p, ec) || p.is_absolute()) return p;
  const std::filesystem::path in_data = dataDirectory() / p;
  return std::filesystem::exists(in_data, ec) ? in_data : p;
}

int GroundedCorpus::addRoute(const RouteRequest& request, const InstructionMdpOptions& options) {
  for (std::size_t k = 0; k < mdps.size(); ++k) {
    const Route& r = mdps[k].route();
    if (mdp_maps[k] == maps[request.map] && r.from.lat == request.from.lat && r.from.lon == request.from.lon &&
        r.to.lat == request.to.lat && r.to.lon == request.to.lon) {
      return static_cast<int>(k);
    }
  }
  auto& map = maps[request.map];
  if (!map) map = std::make_shared<const WalkingMap>(WalkingMap::load(resolveMapPath(request.map)));
  const Route route = planRoute(*map, request.from, request.to);
  mdps.push_back(InstructionMdp::build(*map, route, options));
  mdp_maps.push_back(map);
  return static_cast<int>(mdps.size()) - 1;
}

int findAction(const InstructionMdp& mdp, const nlohmann::json& instruction) {
  if (!instruction.is_object() || !instruction.contains("from") || !instruction["from"].is_number_integer()) return -1;
  const int from = instruction["from"].get<int>();
  if (from < 0 || from >= mdp.numStates()) return -1;
  const auto [begin, end] = mdp.actionsFrom(from);
  for (int a = begin; a < end; ++a) {
    if (mdp.actions()[a].instruction.toJson() == instruction) return a;
  }
  return -1;
}

GroundedCorpus groundCorpus(const Corpus& corpus, const std::string& source, const InstructionMdpOptions& options) {
  GroundedCorpus g;
  for (std::size_t k = 0; k < corpus.entries.size(); ++k) {
    const CorpusEntry& e = corpus.entries[k];
    if (e.actions.empty()) {
      throw InputError(source, "description " + std::to_string(k) + " has no grounded actions (run 'annotate')");
    }
    Demonstration d;
    d.mdp = g.addRoute(e.route, options);
    for (std::size_t i = 0; i < e.actions.size(); ++i) {
      const int a = findAction(g.mdps[d.mdp], e.actions[i]);
      if (a < 0) {
        throw InputError(source, "description " + std::to_string(k) + ", instruction " + std::to_string(i) +
                                     " is not a valid instruction of its route");
      }
      d.actions.push_back(a);
    }
    g.demonstrations.push_back(std::move(d));
  }
  return g;
}

}  // namespace hnav::directions
