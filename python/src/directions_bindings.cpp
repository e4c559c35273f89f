// hnav.directions: walking maps from OSM extracts, shortest walking routes with their instruction MDP, and route
// descriptions from a reward model — what `hnav directions route|describe` call.

#include <memory>

#include "bindings.hpp"
#include "convert.hpp"
#include "hnav/core/error.hpp"
#include "hnav/directions/corpus.hpp"
#include "hnav/directions/describe.hpp"
#include "hnav/directions/instruction_mdp.hpp"
#include "hnav/directions/route.hpp"
#include "hnav/directions/route_picture.hpp"
#include "hnav/directions/walking_map.hpp"

namespace hnav::python {
namespace {

using namespace hnav::directions;

/// A route with the map it was planned on and its instruction MDP (built once, used by every description).
struct PlannedRoute {
  std::shared_ptr<const WalkingMap> map;
  Route route;
  std::shared_ptr<const InstructionMdp> mdp;

  /// `hnav directions route --json`.
  nlohmann::json toJson() const {
    return {{"length_m", route.length_m},
            {"decision_points", route.points.size()},
            {"start_snap_m", route.start_snap_m},
            {"goal_snap_m", route.goal_snap_m},
            {"landmarks_near", landmarksNearRoute(*map, route).size()},
            {"mdp", mdp->summary().toJson()},
            {"map", map->summary().toJson()}};
  }
};

/// A description with the MDP it is a trajectory of (for its JSON).
struct RouteDescription {
  Description description;
  std::shared_ptr<const InstructionMdp> mdp;
  std::string model;
};

/// (lat, lon) from a pair of degrees or a "LAT,LON" string.
GeoPoint geoPoint(const py::handle& value, const std::string& source) {
  if (py::isinstance<py::str>(value)) return parseGeoPoint(value.cast<std::string>(), source);
  const Eigen::Vector2d p = pointFrom(value, source);
  return parseGeoPoint(std::to_string(p.x()) + "," + std::to_string(p.y()), source);
}

/// The model argument: a style name ("turn-by-turn", "landmark", "street") or the path of a learned model.
DirectionsModel modelArgument(const py::handle& model) {
  const std::string text = pathString(model);
  if (text == "turn-by-turn") return DirectionsModel::turnByTurnBaseline();
  if (text == "landmark") return DirectionsModel::landmarkTeacher();
  if (text == "street") return DirectionsModel::streetTeacher();
  return DirectionsModel::load(text);
}

PlannedRoute route(const std::shared_ptr<const WalkingMap>& map, const py::object& from, const py::object& to) {
  PlannedRoute r;
  r.map = map;
  r.route = planRoute(*map, geoPoint(from, "from"), geoPoint(to, "to"));
  r.mdp = std::make_shared<const InstructionMdp>(InstructionMdp::build(*map, r.route));
  return r;
}

RouteDescription describe(const std::shared_ptr<const WalkingMap>& map, const PlannedRoute& route,
                          const py::object& model_arg, std::uint64_t seed, const py::object& most_likely) {
  if (route.map != map) throw InputError("route", "was planned on another WalkingMap");
  const DirectionsModel model = modelArgument(model_arg);
  // As the CLI: the teachers' styles give a seeded sample, the baseline and a learned model the most likely one.
  const std::string name = pathString(model_arg);
  const bool teacher = name == "landmark" || name == "street";
  const bool sample = most_likely.is_none() ? teacher : !most_likely.cast<bool>();
  RouteDescription d;
  d.mdp = route.mdp;
  d.model = model.name;
  py::gil_scoped_release release;
  d.description = describeRoute(*map, *route.mdp, model, sample ? DescribeMode::kSample : DescribeMode::kMostLikely,
                                seed);
  return d;
}

}  // namespace

void bindDirections(py::module_& parent) {
  py::module_ m = parent.def_submodule("directions", "Route directions described the way people do (ch. 2).");
  py::class_<WalkingMap, std::shared_ptr<WalkingMap>>(m, "WalkingMap",
                                                      "The walking graph and landmarks of an OSM extract.")
      .def(py::init([](const py::object& path) {
             const std::filesystem::path file = resolveMapPath(pathString(path));
             py::gil_scoped_release release;
             return std::make_shared<WalkingMap>(WalkingMap::load(file));
           }),
           py::arg("path"),
           "Reads an OSM extract (.osm, .osm.gz, .osm.bz2, .pbf; a relative path is also looked up in the data "
           "directory, as the CLI does).")
      .def_property_readonly("nodes", [](const WalkingMap& w) { return pointsToArray(w.nodes()); },
                             "(n, 2) graph node positions, metres east and north of the map's origin")
      .def_property_readonly("num_edges", [](const WalkingMap& w) { return w.edges().size(); }, "Street edges")
      .def_property_readonly("num_landmarks", [](const WalkingMap& w) { return w.landmarks().size(); },
                             "Landmarks (named amenities, shops, sights …)")
      .def("to_dict", [](const WalkingMap& w) { return toPython(w.summary().toJson()); },
           "What loading found: OSM nodes and ways, walkable ways, graph size, landmarks, seconds.")
      .def(
          "route",
          [](const std::shared_ptr<WalkingMap>& w, const py::object& from, const py::object& to) {
            return route(w, from, to);
          },
          py::arg("from_"), py::arg("to"),
          "The shortest walking route between two WGS84 points, each (lat, lon) in degrees or 'LAT,LON'.")
      .def(
          "describe",
          [](const std::shared_ptr<WalkingMap>& w, const PlannedRoute& r, const py::object& model,
             std::uint64_t seed, const py::object& most_likely) { return describe(w, r, model, seed, most_likely); },
          py::arg("route"), py::kw_only(), py::arg("model") = "turn-by-turn", py::arg("seed") = 1,
          py::arg("most_likely") = py::none(),
          "Describes a route of this map with model = 'turn-by-turn' (web-service style), 'landmark' or 'street' "
          "(the experiments' teachers) or the path of a learned model JSON: as `hnav directions describe`, a sample "
          "seeded by `seed` for the teachers and the most likely description otherwise; most_likely=True/False "
          "chooses.")
      .def("__repr__", [](const WalkingMap& w) {
        return "hnav.directions.WalkingMap(" + std::to_string(w.nodes().size()) + " nodes, " +
               std::to_string(w.edges().size()) + " edges, " + std::to_string(w.landmarks().size()) + " landmarks)";
      });

  Record<PlannedRoute>(m, "Route", "A shortest walking route and its decision points.")
      .computed("length_m", [](const PlannedRoute& r) { return r.route.length_m; }, "Walking length, metres")
      .computed("decision_points", [](const PlannedRoute& r) { return r.route.points.size(); },
                "Start, intersections and goal")
      .computed("polyline", [](const PlannedRoute& r) { return pointsToArray(r.route.polyline); },
                "(k, 2) route points from start to goal, metres")
      .computed("nodes", [](const PlannedRoute& r) { return indicesToArray(r.route.nodes); }, "Graph nodes passed")
      .computed("start_snap_m", [](const PlannedRoute& r) { return r.route.start_snap_m; },
                "Distance from the requested start to the street, metres")
      .computed("goal_snap_m", [](const PlannedRoute& r) { return r.route.goal_snap_m; }, "The same for the goal")
      .finish([](const PlannedRoute& r) { return r.toJson(); })
      .def("geojson", [](const PlannedRoute& r) {
        return toPython(r.route.toGeoJson(*r.map, landmarksNearRoute(*r.map, r.route)));
      }, "The route as a GeoJSON FeatureCollection (line, start, goal, decision points, landmarks near it).");

  Record<RouteDescription>(m, "Description", "A route description: instructions rendered to sentences.")
      .computed("sentences", [](const RouteDescription& d) { return d.description.sentences; },
                "One paragraph per instruction")
      .computed("text", [](const RouteDescription& d) { return d.description.text(); }, "The whole text")
      .computed("actions", [](const RouteDescription& d) { return indicesToArray(d.description.actions); },
                "Action ids in the route's MDP")
      .computed("log_likelihood", [](const RouteDescription& d) { return d.description.log_likelihood; },
                "ln p(trajectory) under the model")
      .readonly("model", &RouteDescription::model, "The model's name")
      .finish([](const RouteDescription& d) { return d.description.toJson(*d.mdp); });
}

}  // namespace hnav::python
