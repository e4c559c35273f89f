// `hnav map …`: occupancy grids in the ROS map_server format (core).

#include <cmath>
#include <iostream>

#include "command.hpp"
#include "hnav/core/distance_transform.hpp"
#include "hnav/core/error.hpp"
#include "hnav/core/building_family.hpp"
#include "hnav/core/floor_plan.hpp"
#include "hnav/core/io.hpp"
#include "hnav/core/map_info.hpp"
#include "hnav/core/map_path.hpp"
#include "hnav/core/occupancy_grid.hpp"
#include "hnav/viz/map_pictures.hpp"

namespace hnav::cli {
namespace {

nlohmann::json mapSummary(const std::string& file, const OccupancyGrid& grid) {
  nlohmann::json summary = {{"file", file}};
  summary.update(mapInfoJson(grid));
  return summary;
}

Eigen::Vector2d point(const std::vector<double>& xy) { return {xy.at(0), xy.at(1)}; }

struct InfoArgs {
  CommonOptions common;
  std::string file;
};

int runInfo(const InfoArgs& a) {
  const OccupancyGrid grid = loadMap(a.file);
  const nlohmann::json summary = mapSummary(a.file, grid);
  if (a.common.json) {
    printJson(summary);
  } else if (!a.common.quiet) {
    std::cout << a.file << ": " << grid.width() << " x " << grid.height() << " cells at " << grid.resolution()
              << " m (" << summary["size_m"][0].get<double>() << " x " << summary["size_m"][1].get<double>()
              << " m)\n  free " << summary["free"] << ", occupied " << summary["occupied"] << ", unknown "
              << summary["unknown"] << " cells; free area " << summary["free_area_m2"].get<double>() << " m²\n";
  }
  return 0;
}

struct RenderArgs {
  CommonOptions common;
  std::string file;
  MapPathOptions path;
  double scale = 1.0;
};

int runRender(RenderArgs& a) {
  if (a.common.out.empty()) throw InputError("--out", "an output directory is required");
  const OccupancyGrid grid = loadMap(a.file);
  const double w_px = std::ceil(grid.width() * a.scale), h_px = std::ceil(grid.height() * a.scale);
  if (w_px > 32767 || h_px > 32767 || w_px * h_px > 268435456.0) {
    throw InputError("--scale", "the picture would be " + std::to_string(std::lround(w_px)) + " x " +
                                    std::to_string(std::lround(h_px)) +
                                    " pixels; at most 32767 a side and 2^28 in all");
  }
  ensureDirectory(a.common.out);
  const MapPathPlanner planner(grid, a.path);
  const std::filesystem::path dir(a.common.out);
  saveInflationPicture(grid, planner, a.scale, dir / "map.png");
  const float vmax = saveClearancePicture(grid, planner, a.scale, dir / "clearance.png");
  nlohmann::json result = mapSummary(a.file, grid);
  result["pictures"] = {(dir / "map.png").string(), (dir / "clearance.png").string()};
  result["max_clearance_m"] = vmax;
  if (a.common.json) printJson(result);
  else if (!a.common.quiet) std::cout << "wrote " << (dir / "map.png").string() << " and " << (dir / "clearance.png").string() << "\n";
  return 0;
}

struct PathArgs {
  CommonOptions common;
  std::string file;
  std::vector<double> from, to;
  MapPathOptions path;
};

int runPath(const PathArgs& a) {
  const OccupancyGrid grid = loadMap(a.file);
  const MapPathPlanner planner(grid, a.path);
  const auto path = planner.plan(point(a.from), point(a.to), "--from", "--to");
  if (!path) throw InputError("--to", "unreachable: no collision-free path from --from for this robot radius");
  nlohmann::json result = {{"file", a.file},          {"length_m", path->length_m},
                           {"straight_line_m", path->straight_line_m}, {"waypoints", path->waypoints.size()},
                           {"expansions", path->expansions}};
  if (!a.common.out.empty()) {
    ensureDirectory(a.common.out);
    const auto png = std::filesystem::path(a.common.out) / "path.png";
    savePathPicture(grid, path->waypoints, png);
    result["picture"] = png.string();
  }
  if (a.common.json) printJson(result);
  else if (!a.common.quiet) std::cout << "path of " << path->length_m << " m (straight line " << path->straight_line_m << " m)\n";
  return 0;
}

struct GenerateArgs {
  CommonOptions common;
  FloorPlanOptions plan;
  std::string kind = "rooms";
};

int runGenerate(GenerateArgs& a) {
  if (a.common.out.empty()) throw InputError("--out", "an output directory is required");
  a.plan.seed = a.common.seed;
  FloorPlan plan;
  if (a.kind == "rooms") {
    requireValid(a.plan, "options");
    plan = generateFloorPlan(a.plan);
  } else {
    BuildingOptions b;
    b.seed = a.common.seed;
    b.kind = a.kind == "family" ? buildingKindOfSeed(b.seed) : parseBuildingKind(a.kind);
    b.resolution = a.plan.resolution;
    requireValid(b, "options");
    plan = generateBuilding(b);
  }
  ensureDirectory(a.common.out);
  const std::filesystem::path dir(a.common.out);
  const auto yaml = saveMap(plan.map, dir / "floorplan.yaml");
  nlohmann::json rooms = nlohmann::json::array(), anchors = nlohmann::json::array(), doors = nlohmann::json::array();
  for (const FloorPlanRoom& r : plan.rooms) {
    rooms.push_back({{"id", r.id}, {"name", r.name}, {"min", {r.bounds.min().x(), r.bounds.min().y()}},
                     {"max", {r.bounds.max().x(), r.bounds.max().y()}}, {"corridor", r.corridor}});
    anchors.push_back({r.anchor().x(), r.anchor().y()});
  }
  for (const FloorPlanDoor& d : plan.doors) {
    doors.push_back({{"rooms", {d.room_a, d.room_b}}, {"position", {d.position.x(), d.position.y()}}});
  }
  writeJsonAtomic(dir / "floorplan.json", {{"seed", a.plan.seed}, {"kind", a.kind}, {"rooms", rooms}, {"doors", doors}});
  saveFloorPlanPicture(plan, dir / "floorplan.png");
  const nlohmann::json result = {{"map", yaml.string()},           {"width", plan.map.width()},
                                 {"height", plan.map.height()},    {"rooms", plan.rooms.size()},
                                 {"doors", plan.doors.size()},     {"room_anchors", anchors},
                                 {"picture", (dir / "floorplan.png").string()}};
  if (a.common.json) printJson(result);
  else if (!a.common.quiet) std::cout << "wrote " << yaml.string() << " (" << plan.rooms.size() << " rooms, " << plan.doors.size() << " doors)\n";
  return 0;
}

void addRobotRadius(CLI::App* verb, MapPathOptions& options) {
  verb->add_option("--robot-radius", options.robot_radius_m, "Robot radius in metres (obstacles are inflated by it)")
      ->check(numberIn(0.0, 100.0))
      ->capture_default_str();
}

}  // namespace

void registerMapCommands(CLI::App& app, CommandRegistry& registry) {
  CLI::App* map = app.add_subcommand("map", std::string(systemSummary("map")));
  map->require_subcommand(1);

  auto info = std::make_shared<InfoArgs>();
  CLI::App* v = registry.addVerb(*map, "info", "Print size, resolution and free/occupied/unknown counts of a map",
                                 "hnav map info maps/intel.yaml --json", [info] { return runInfo(*info); });
  v->add_option("FILE", info->file, "map_server YAML file")->required();
  CommandRegistry::addCommonOptions(v, info->common, false, false);

  auto render = std::make_shared<RenderArgs>();
  v = registry.addVerb(*map, "render", "Draw a map, its inflated obstacles and its clearance (distance transform)",
                       "hnav map render maps/intel.yaml --robot-radius 0.2 --out out/intel",
                       [render] { return runRender(*render); });
  v->add_option("FILE", render->file, "map_server YAML file")->required();
  addRobotRadius(v, render->path);
  v->add_option("--scale", render->scale, "Picture pixels per map cell")
      ->check(positiveUpTo(64.0))
      ->capture_default_str();
  CommandRegistry::addCommonOptions(v, render->common, true, false);

  auto path = std::make_shared<PathArgs>();
  v = registry.addVerb(*map, "path", "Shortest collision-free path for a round robot between two points (A*)",
                       "hnav map path maps/intel.yaml --from 16.6,24.3 --to 30.2,10.5 --out out/path",
                       [path] { return runPath(*path); });
  v->add_option("FILE", path->file, "map_server YAML file")->required();
  v->add_option("--from", path->from, "Start x,y in metres (map frame)")
      ->required()->delimiter(',')->expected(2)->check(numberIn(-1e7, 1e7));
  v->add_option("--to", path->to, "Goal x,y in metres (map frame)")
      ->required()->delimiter(',')->expected(2)->check(numberIn(-1e7, 1e7));
  addRobotRadius(v, path->path);
  v->add_flag("--unknown-is-free", path->path.unknown_is_free, "Plan through unknown cells");
  CommandRegistry::addCommonOptions(v, path->common, true, false);

  auto gen = std::make_shared<GenerateArgs>();
  v = registry.addVerb(*map, "generate", "Generate a procedural floor plan (rooms, walls, doors) as a map",
                       "hnav map generate --seed 7 --width 30 --height 20 --out out/plan",
                       [gen] { return runGenerate(*gen); });
  v->add_option("--width", gen->plan.width_m, "Building width in metres")
      ->check(positiveUpTo(1e4))->capture_default_str();
  v->add_option("--height", gen->plan.height_m, "Building depth in metres")
      ->check(positiveUpTo(1e4))->capture_default_str();
  v->add_option("--resolution", gen->plan.resolution, "Metres per cell")
      ->check(positiveUpTo(10.0))->capture_default_str();
  v->add_option("--min-room", gen->plan.min_room_m, "Shortest room side in metres")
      ->check(positiveUpTo(1e4))->capture_default_str();
  v->add_option("--max-room", gen->plan.max_room_m, "Rooms with a longer side are split")
      ->check(positiveUpTo(1e4))->capture_default_str();
  v->add_option("--extra-doors", gen->plan.extra_door_probability, "Probability of a second door (loops)")
      ->check(numberIn(0.0, 1.0))
      ->capture_default_str();
  v->add_option("--kind", gen->kind,
                "rooms (split rectangle; --width/--height/--min-room/--max-room/--extra-doors apply) or a building "
                "of the family: corridor, ring, hall, wings (sizes drawn from --seed), or family (the kind of "
                "`explore bench-suite`'s building --seed)")
      ->check(CLI::IsMember({"rooms", "corridor", "ring", "hall", "wings", "family"}))
      ->capture_default_str();
  CommandRegistry::addCommonOptions(v, gen->common, true, true);
}

}  // namespace hnav::cli
