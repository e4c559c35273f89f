// `hnav directions …` end to end: bad input exits 1 with one line, route/describe write their files, sampled
// demonstrations can be learned from and evaluated, the bench passes on the generated grid.

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "test_support.hpp"

namespace hnav::testing {
namespace {

int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

TEST(DirectionsCli, BadInputsExitOneWithOneLine) {
  TempDir dir;
  std::ofstream(dir / "empty.osm").close();
  std::ofstream(dir / "plain.osm.gz") << "<osm version=\"0.6\"></osm>\n";
  std::ofstream(dir / "notes.osm") << "these are my notes, not a map\n";
  const std::string to = " --from 43.7396,7.4277 --to 43.7314,7.4198";
  for (const char* file : {"empty.osm", "plain.osm.gz", "notes.osm", "missing.osm"}) {
    const CliResult r = runCli("directions route --map '" + (dir / file).string() + "'" + to, dir / "run");
    EXPECT_EQ(r.exit_code, 1) << file << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
  }
  HNAV_REQUIRE_DATA(monaco, "osm/monaco.osm.gz");
  for (const char* bad : {" --from nan,7.42 --to 43.7314,7.4198", " --from 43.7396,7.4277 --to 43.7314,200",
                                 " --from 43.80,7.4277 --to 43.7314,7.4198", " --from 43.7396 --to 43.7314,7.4198"}) {
    const CliResult r = runCli("directions describe --map '" + monaco.string() + "'" + bad, dir / "run");
    EXPECT_EQ(r.exit_code, 1) << bad << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
  }
}

TEST(DirectionsCli, RouteAndDescribeWriteFiles) {
  HNAV_REQUIRE_DATA(monaco, "osm/monaco.osm.gz");
  TempDir dir;
  const std::string args = " --map '" + monaco.string() + "' --from 43.7396,7.4277 --to 43.7314,7.4198";
  CliResult r = runCli("directions route" + args + " --quiet --out '" + (dir / "route").string() + "'", dir / "run");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto geo = nlohmann::json::parse(slurp(dir / "route" / "route.geojson"));
  EXPECT_EQ(geo["type"], "FeatureCollection");
  EXPECT_EQ(geo["features"][0]["geometry"]["type"], "LineString");
  EXPECT_GT(std::filesystem::file_size(dir / "route" / "route.png"), 10000u);
  r = runCli("directions describe" + args + " --style landmark --seed 4 --out '" + (dir / "d").string() + "'", dir / "run");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("1. "), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir / "d" / "description.png"));
  const CliResult again = runCli("directions describe" + args + " --style landmark --seed 4", dir / "run");
  EXPECT_EQ(again.out, r.out);  // deterministic per seed
}

TEST(DirectionsCli, SampleLearnEval) {
  HNAV_REQUIRE_DATA(monaco, "osm/monaco.osm.gz");
  TempDir dir;
  const nlohmann::json routes = {{"routes",
                                  {{{"map", monaco.string()}, {"from", {43.7396, 7.4277}}, {"to", {43.7314, 7.4198}}},
                                   {{"map", monaco.string()}, {"from", {43.7448, 7.4345}}, {"to", {43.7370, 7.4240}}}}}};
  std::ofstream(dir / "routes.json") << routes.dump();
  CliResult r = runCli("directions sample --style landmark --n 6 --quiet --routes '" + (dir / "routes.json").string() +
                           "' --out '" + (dir / "corpus.json").string() + "'",
                       dir / "run");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = runCli("directions learn --quiet --corpus '" + (dir / "corpus.json").string() + "' --out '" +
                 (dir / "model.json").string() + "'",
             dir / "run");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto model = nlohmann::json::parse(slurp(dir / "model.json"));
  EXPECT_EQ(model["features"].size(), model["weights"].size());
  r = runCli("directions eval --json --model '" + (dir / "model.json").string() + "' --corpus '" +
                 (dir / "corpus.json").string() + "'",
             dir / "run");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto eval = nlohmann::json::parse(r.out);
  // The learned model explains its demonstrations far better than the turn-by-turn baseline.
  EXPECT_LT(eval["learned"]["mean_nll"].get<double>(), eval["turn_by_turn"]["mean_nll"].get<double>());
  EXPECT_LT(eval["learned"]["base_feature_difference"].get<double>(),
            eval["turn_by_turn"]["base_feature_difference"].get<double>());
  EXPECT_LT(eval["learned"]["mean_nll"].get<double>(), eval["uniform"]["mean_nll"].get<double>());
}

TEST(DirectionsCli, BenchPassesOnTheGrid) {
  TempDir dir;
  const CliResult r = runCli("directions bench --json --quiet", dir / "run");
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const auto result = nlohmann::json::parse(r.out);
  EXPECT_TRUE(result["passed"].get<bool>());
  EXPECT_LE(result["reward_recovery"].back()["ratio"].get<double>(), 1.05);
}

}  // namespace
}  // namespace hnav::testing
