// The demo's directions section (ch. 2): a route described turn by turn and in two styles learned by MaxEnt IRL
// from demonstrations of two teachers, on a generated street grid and, when the data is present, in Monaco; the
// reward-recovery learning curve on the grid.

#include <cstdlib>
#include <optional>
#include <random>

#include "demo/format.hpp"
#include "hnav/core/error.hpp"
#include "hnav/core/io.hpp"
#include "hnav/demo/demo.hpp"
#include "hnav/directions/benchmark.hpp"
#include "hnav/directions/corpus.hpp"
#include "hnav/directions/route_picture.hpp"
#include "hnav/directions/street_grid.hpp"

namespace hnav::demo {
namespace {

using namespace hnav::directions;

// A model learned from `count` demonstrations sampled from `teacher` on the given training MDPs.
DirectionsModel learnStyle(const std::vector<InstructionMdp>& train, const DirectionsModel& teacher, int count,
                           std::uint64_t seed, const std::string& name) {
  std::vector<FeatureMdp> mdps;
  for (const InstructionMdp& m : train) mdps.push_back(teacher.space.featureMdp(m));
  std::mt19937_64 rng(seed);
  std::vector<Demonstration> demos;
  for (int k = 0; k < count; ++k) {
    const int m = k % static_cast<int>(mdps.size());
    demos.push_back({m, sampleTrajectory(mdps[m], computeVisitation(mdps[m], teacher.weights), rng)});
  }
  DirectionsModel learned;
  learned.name = name;
  learned.space = teacher.space;
  learned.weights = MaxEntIrl::learn(mdps, demos, {});
  return learned;
}

// The shipped models learned from the written corpus (data/models, or $HNAV_MODELS_DIR), when present.
std::optional<std::pair<DirectionsModel, DirectionsModel>> shippedStyles() {
  const char* env = std::getenv("HNAV_MODELS_DIR");
  const std::filesystem::path dir = env != nullptr ? std::filesystem::path(env) : std::filesystem::path("data/models");
  std::error_code ec;
  if (!std::filesystem::exists(dir / "style-landmark.json", ec) || !std::filesystem::exists(dir / "style-street.json", ec)) {
    return std::nullopt;
  }
  try {
    DirectionsModel a = DirectionsModel::load(dir / "style-landmark.json");
    DirectionsModel b = DirectionsModel::load(dir / "style-street.json");
    a.name = "landmark style (written corpus)";
    b.name = "street style (written corpus)";
    return std::make_pair(std::move(a), std::move(b));
  } catch (const InputError&) {
    return std::nullopt;
  }
}

std::string numbered(const Description& d) {
  std::string out;
  for (std::size_t k = 0; k < d.sentences.size(); ++k) out += (k ? " " : "") + std::to_string(k + 1) + ". " + d.sentences[k];
  return out;
}

// Describes one route three ways and adds text, numbers and the picture.
void describeThreeWays(ReportSection& section, const WalkingMap& map, const Route& route, const DirectionsModel& landmark,
                       const DirectionsModel& street, const std::filesystem::path& dir, const std::string& caption,
                       std::uint64_t seed, nlohmann::json& numbers) {
  const InstructionMdp mdp = InstructionMdp::build(map, route);
  const Description base = describeRoute(map, mdp, DirectionsModel::turnByTurnBaseline(), DescribeMode::kMostLikely, seed);
  const Description a = describeRoute(map, mdp, landmark, DescribeMode::kSample, seed);
  const Description b = describeRoute(map, mdp, street, DescribeMode::kSample, seed + 1);
  section.metrics({{"route", fixed(route.length_m, 0) + " m"},
                   {"decision points", std::to_string(route.points.size())},
                   {"valid instructions (MDP actions)", std::to_string(mdp.numActions())},
                   {"MDP built in", fixed(1000.0 * mdp.summary().seconds, 1) + " ms"}});
  section.table({"style", "description"}, {{"turn-by-turn baseline", numbered(base)},
                                           {"learned: " + landmark.name, numbered(a)},
                                           {"learned: " + street.name, numbered(b)}});
  saveRoutePictures(map, route, numberedInstructions(a), dir / "route.png", dir / "route.svg", 900, landmark.name);
  section.pngFigure(readFile(dir / "route.png"), caption);
  writeJsonAtomic(dir / "descriptions.json", {{"turn_by_turn", base.toJson(mdp)}, {"landmark", a.toJson(mdp)},
                                              {"street", b.toJson(mdp)}});
  numbers = {{"route_m", route.length_m}, {"decision_points", route.points.size()}, {"actions", mdp.numActions()},
             {"instructions", {{"turn_by_turn", base.instructions.size()}, {"landmark", a.instructions.size()},
                               {"street", b.instructions.size()}}}};
}

}  // namespace

nlohmann::json addDirectionsSection(HtmlReport& report, const DemoOptions& options, Progress* progress) {
  SilentProgress silent;
  Progress* p = progress != nullptr ? progress : &silent;
  ReportSection& section = report.addSection("directions", "directions — route descriptions learned from demonstrations");
  nlohmann::json numbers;
  p->update(0.0, "directions: street grid");
  StreetGridOptions grid_options;
  grid_options.columns = grid_options.rows = 12;
  grid_options.landmarks = 40;
  grid_options.seed = options.seed;
  const WalkingMap grid = makeStreetGrid(grid_options);
  const std::vector<Route> train_routes = randomRoutes(grid, 6, 400.0, 1500.0, options.seed);
  std::vector<InstructionMdp> train;
  for (const Route& r : train_routes) train.push_back(InstructionMdp::build(grid, r));
  const DirectionsModel landmark = learnStyle(train, DirectionsModel::landmarkTeacher(), 24, options.seed, "landmark style");
  const DirectionsModel street = learnStyle(train, DirectionsModel::streetTeacher(), 24, options.seed + 1, "street style");
  section.paragraph(
      "Every valid, unambiguous description of a route is a path through an MDP whose states are the route's "
      "decision points and whose actions are instructions with their slots (anchor, turn frame, street names, "
      "landmarks, counters, distances, chunking). Two styles were learned by maximum-entropy IRL from 24 "
      "descriptions each, sampled from a landmark-loving and a street-name-loving teacher on 6 training routes of a "
      "generated city; the turn-by-turn baseline is a fixed model in the style of web routing services. A simulated "
      "recipient walks each description on the map and reaches the goal.");
  p->update(0.3, "directions: grid route");
  const std::filesystem::path dir = options.out / "directions";
  const Route grid_route = planRoute(grid, Eigen::Vector2d(5.0, 3.0), Eigen::Vector2d(9 * 90.0, 10 * 90.0 + 40.0));
  describeThreeWays(section, grid, grid_route, landmark, street, dir / "grid",
                    "Generated city: the route, its decision points (white), nearby landmarks and the numbered "
                    "instruction ends of the landmark-style description.",
                    options.seed, numbers["grid"]);
  if (options.use_data_dir) {
    if (const auto monaco = findDataFile("osm/monaco.osm.gz")) {
      p->update(0.5, "directions: Monaco");
      const WalkingMap map = WalkingMap::load(*monaco);
      const Route route = planRoute(map, GeoPoint{43.7396, 7.4277}, GeoPoint{43.7314, 7.4198});
      const auto shipped = shippedStyles();
      section.paragraph("Monaco (OpenStreetMap, " + std::to_string(map.edges().size()) + " street pieces, " +
                        std::to_string(map.landmarks().size()) + " landmarks): from the Casino to the Prince's "
                        "Palace, described " + (shipped ? "with the two shipped models learned from the written "
                        "corpus, one author imitating four styles (data/models/style-*.json)." :
                        "with the same two learned models."));
      describeThreeWays(section, map, route, shipped ? shipped->first : landmark, shipped ? shipped->second : street,
                        dir / "monaco",
                        "Monaco, Casino to Prince's Palace (© OpenStreetMap contributors, ODbL).", options.seed,
                        numbers["monaco"]);
    }
  }
  p->update(0.7, "directions: reward recovery");
  DirectionsBenchOptions bench_options;
  bench_options.seed = options.seed;
  const DirectionsBenchResult bench = runDirectionsBench(grid, "12 x 12 grid", bench_options);
  std::vector<std::vector<std::string>> rows;
  for (const RecoveryPoint& r : bench.curve) {
    rows.push_back({std::to_string(r.demonstrations), fixed(r.learned_nll, 2), fixed(r.teacher_nll, 2), fixed(r.ratio, 4)});
  }
  section.paragraph("Reward recovery (Fig. 2.5): demonstrations sampled from the landmark teacher on 10 training "
                    "routes, learned reward evaluated on fresh teacher samples of 10 held-out routes.");
  section.table({"demonstrations", "held-out NLL, learned", "held-out NLL, teacher", "ratio"}, rows);
  writeJsonAtomic(dir / "bench.json", bench.toJson());
  numbers["reward_recovery_ratio"] = bench.curve.empty() ? 0.0 : bench.curve.back().ratio;
  p->update(1.0, "directions");
  return numbers;
}

}  // namespace hnav::demo
