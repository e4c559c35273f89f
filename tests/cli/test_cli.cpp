// The command-line contract: exit codes 0 (success) / 1 (bad input, one line naming the file) / 2 (usage),
// --json output that parses, --help at every level with an example, --out created when missing.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "test_support.hpp"

namespace hnav {
namespace {

using hnav::testing::CliResult;
using hnav::testing::runCli;
using hnav::testing::TempDir;

using hnav::testing::countLines;

TEST(Cli, VersionAndHelp) {
  TempDir dir;
  const CliResult version = runCli("--version", dir.path());
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_NE(version.out.find("hnav "), std::string::npos);
  const CliResult help = runCli("--help", dir.path());
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("map"), std::string::npos);
  EXPECT_NE(help.out.find("demo"), std::string::npos);
  const CliResult verb_help = runCli("map info --help", dir.path());
  EXPECT_EQ(verb_help.exit_code, 0);
  EXPECT_NE(verb_help.out.find("Example:"), std::string::npos);
}

// The front-end runs the tsp verbs itself and starts `hnav-<system>` next to it for every other system: a front-end
// without its siblings still solves, and names the missing executable (exit 3) instead of failing obscurely.
TEST(Cli, FrontEndStartsEachSystemFromTheExecutableNextToIt) {
  TempDir dir;
  const std::filesystem::path lone = dir / "lone" / "hnav";
  std::filesystem::create_directories(lone.parent_path());
  std::filesystem::copy_file(HNAV_CLI_PATH, lone);
  const auto run = [&](const std::string& args) {
    const std::string command = "'" + lone.string() + "' " + args + " </dev/null >'" + (dir / "out.txt").string() +
                                "' 2>'" + (dir / "err.txt").string() + "'";
    const int status = std::system(command.c_str());
    return CliResult{WIFEXITED(status) ? WEXITSTATUS(status) : -1, hnav::testing::slurp(dir / "out.txt"),
                     hnav::testing::slurp(dir / "err.txt")};
  };
  const CliResult tsp = run("tsp solve --help");
  EXPECT_EQ(tsp.exit_code, 0) << tsp.err;
  const CliResult map = run("map info --help");
  EXPECT_EQ(map.exit_code, 3);
  EXPECT_EQ(countLines(map.err), 1) << map.err;
  EXPECT_NE(map.err.find((lone.parent_path() / "hnav-map").string() + ": cannot start the map system"),
            std::string::npos)
      << map.err;
  // Next to its siblings the same verb runs: `hnav map` is served by hnav-map.
  const CliResult served = runCli("map info --help", dir.path());
  EXPECT_EQ(served.exit_code, 0) << served.err;
  EXPECT_NE(served.out.find("Usage: hnav map info"), std::string::npos) << served.out;
}

TEST(Cli, UsageErrorsExitTwo) {
  TempDir dir;
  EXPECT_EQ(runCli("", dir.path()).exit_code, 2);
  EXPECT_EQ(runCli("--no-such-flag", dir.path()).exit_code, 2);
  EXPECT_EQ(runCli("map", dir.path()).exit_code, 2);
  EXPECT_EQ(runCli("map info", dir.path()).exit_code, 2);  // missing FILE
  EXPECT_EQ(runCli("map info x.yaml --bogus", dir.path()).exit_code, 2);
  EXPECT_EQ(runCli("map generate --seed notanumber", dir.path()).exit_code, 2);
}

TEST(Cli, BadInputExitsOneWithOneLineNamingTheFile) {
  TempDir dir;
  const CliResult missing = runCli("map info '" + (dir / "absent.yaml").string() + "'", dir.path());
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_EQ(countLines(missing.err), 1) << missing.err;
  EXPECT_EQ(missing.err.rfind("hnav: error: ", 0), 0u) << missing.err;
  EXPECT_NE(missing.err.find("absent.yaml: file not found"), std::string::npos) << missing.err;

  std::ofstream(dir / "bad.yaml") << "image: m.pgm\nresolution: -1\norigin: [0,0,0]\nnegate: 0\n"
                                     "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
  const CliResult bad = runCli("map info '" + (dir / "bad.yaml").string() + "' --json", dir.path());
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_TRUE(bad.out.empty());
  EXPECT_NE(bad.err.find("bad.yaml:2: key 'resolution' must be positive"), std::string::npos) << bad.err;
}

TEST(Cli, GenerateInfoAndPathWithJson) {
  TempDir dir;
  const CliResult gen =
      runCli("map generate --seed 3 --width 16 --height 12 --out '" + (dir / "gen").string() + "' --json", dir.path());
  ASSERT_EQ(gen.exit_code, 0) << gen.err;
  const auto g = nlohmann::json::parse(gen.out);
  ASSERT_TRUE(g.contains("map"));
  EXPECT_GT(g["rooms"].get<int>(), 1);
  const std::string yaml = g["map"].get<std::string>();

  const CliResult info = runCli("map info '" + yaml + "' --json", dir.path());
  ASSERT_EQ(info.exit_code, 0) << info.err;
  const auto i = nlohmann::json::parse(info.out);
  EXPECT_EQ(i["width"].get<int>(), g["width"].get<int>());
  EXPECT_GT(i["free"].get<long>(), 0);

  // Same seed, same map.
  const CliResult again =
      runCli("map generate --seed 3 --width 16 --height 12 --out '" + (dir / "gen2").string() + "' --json", dir.path());
  ASSERT_EQ(again.exit_code, 0);
  EXPECT_EQ(testing::slurp(dir / "gen" / "floorplan.pgm"), testing::slurp(dir / "gen2" / "floorplan.pgm"));

  const auto& rooms = g["room_anchors"];
  ASSERT_GE(rooms.size(), 2u);
  const std::string from = std::to_string(rooms[0][0].get<double>()) + "," + std::to_string(rooms[0][1].get<double>());
  const std::string to = std::to_string(rooms[1][0].get<double>()) + "," + std::to_string(rooms[1][1].get<double>());
  const CliResult path = runCli("map path '" + yaml + "' --from " + from + " --to " + to + " --json --out '" +
                                    (dir / "path").string() + "'",
                                dir.path());
  ASSERT_EQ(path.exit_code, 0) << path.err;
  const auto p = nlohmann::json::parse(path.out);
  EXPECT_GE(p["length_m"].get<double>(), p["straight_line_m"].get<double>() - 1e-9);
  EXPECT_TRUE(std::filesystem::exists(dir / "path" / "path.png"));

  // A goal outside the map is bad input, not a crash.
  const CliResult outside = runCli("map path '" + yaml + "' --from " + from + " --to 1000,1000", dir.path());
  EXPECT_EQ(outside.exit_code, 1);
  EXPECT_NE(outside.err.find("--to"), std::string::npos) << outside.err;
}

TEST(Cli, OutMustNotBeAFile) {
  TempDir dir;
  std::ofstream(dir / "file") << "x";
  const CliResult r = runCli("map generate --out '" + (dir / "file").string() + "'", dir.path());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("not a directory"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace hnav

namespace hnav {
namespace {

TEST(CliTsp, SolvesAWrittenInstanceWithJsonAndFiles) {
  TempDir dir;
  // A 6-city instance on a 2 x 3 grid of unit spacing: the optimal tour is the perimeter, length 6.
  std::ofstream(dir / "grid6.tsp") << "NAME: grid6\nTYPE: TSP\nDIMENSION: 6\nEDGE_WEIGHT_TYPE: EUC_2D\n"
                                      "NODE_COORD_SECTION\n1 0 0\n2 10 0\n3 20 0\n4 20 10\n5 10 10\n6 0 10\nEOF\n";
  const CliResult r = runCli("tsp solve '" + (dir / "grid6.tsp").string() + "' --exact --json --out '" +
                                 (dir / "out").string() + "'",
                             dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"name", "n", "length", "lower_bound", "optimal", "gap", "tour", "seconds", "nodes", "cuts"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["n"].get<int>(), 6);
  EXPECT_DOUBLE_EQ(j["length"].get<double>(), 60.0);
  EXPECT_TRUE(j["optimal"].is_boolean());
  EXPECT_TRUE(j["optimal"].get<bool>());
  EXPECT_EQ(j["tour"][0].get<int>(), 0);
  EXPECT_EQ(j["tour"].size(), 6u);
  bool tour_file = false, png = false;
  for (const auto& entry : std::filesystem::directory_iterator(dir / "out")) {
    tour_file |= entry.path().extension() == ".tour";
    png |= entry.path().extension() == ".png";
  }
  EXPECT_TRUE(tour_file);
  EXPECT_TRUE(png);
}

TEST(CliTsp, MalformedInstanceExitsOneNamingFileAndLine) {
  TempDir dir;
  std::ofstream(dir / "bad.tsp") << "NAME: bad\nTYPE: TSP\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: EUC_2D\n"
                                    "NODE_COORD_SECTION\n1 0 0\n2 x 0\n3 1 1\nEOF\n";
  const CliResult r = runCli("tsp solve '" + (dir / "bad.tsp").string() + "'", dir.path());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(countLines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("bad.tsp:7"), std::string::npos) << r.err;
  const CliResult start = runCli("tsp solve '" + (dir / "bad.tsp").string() + "' --start 99", dir.path());
  EXPECT_EQ(start.exit_code, 1);
  EXPECT_EQ(runCli("tsp solve x.tsp --open --end 2", dir.path()).exit_code, 2);
  EXPECT_EQ(runCli("tsp solve x.tsp --exact --heuristic", dir.path()).exit_code, 2);
}

}  // namespace
}  // namespace hnav

namespace hnav {
namespace {

using hnav::testing::CliResult;
using hnav::testing::runCli;
using hnav::testing::TempDir;

// An exploration run of the smallest artificial map writes result.json, the final picture and, with --frames,
// a numbered frame sequence; --frames without --out is bad input.
TEST(CliExplore, RunWritesResultPictureAndFrames) {
  const TempDir dir;
  const std::string maps = (dir.path() / "maps").string();
  ASSERT_EQ(runCli("explore generate --index 3 --seed 1 --out '" + maps + "' --quiet", dir.path()).exit_code, 0);
  const std::string base = "explore run --map '" + maps + "/map3.yaml' --graph '" + maps +
                           "/map3.graph.yaml' --start 2,2 --strategy tsp";
  const CliResult run = runCli(base + " --frames 50 --json --out '" + (dir.path() / "run").string() + "'", dir.path());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json result = nlohmann::json::parse(run.out);
  EXPECT_GE(result.at("explored_fraction").get<double>(), 0.99);
  const int frames = result.at("frames").at("count").get<int>();
  // One frame per 50 decisions plus the last one.
  EXPECT_EQ(frames, (result.at("decisions").get<int>() - 1) / 50 + 1 + ((result.at("decisions").get<int>() - 1) % 50 != 0));
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "run" / "frames" / "frame_00000.png"));
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "run" / "final.png"));
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "run" / "result.json"));
  const CliResult no_out = runCli(base + " --frames 5", dir.path());
  EXPECT_EQ(no_out.exit_code, 1);
  EXPECT_NE(no_out.err.find("--frames"), std::string::npos);
  // --node-noise perturbs the graph from --seed: the same seed gives the same run; a negative sigma is bad input.
  const CliResult noisy1 = runCli(base + " --node-noise 1 --seed 3 --json", dir.path());
  const CliResult noisy2 = runCli(base + " --node-noise 1 --seed 3 --json", dir.path());
  ASSERT_EQ(noisy1.exit_code, 0) << noisy1.err;
  ASSERT_EQ(noisy2.exit_code, 0) << noisy2.err;
  EXPECT_EQ(nlohmann::json::parse(noisy1.out).at("travelled_m"), nlohmann::json::parse(noisy2.out).at("travelled_m"));
  const CliResult negative = runCli(base + " --node-noise -1", dir.path());
  EXPECT_NE(negative.exit_code, 0);
  EXPECT_NE(negative.err.find("--node-noise"), std::string::npos) << negative.err;
}

}  // namespace
}  // namespace hnav

namespace hnav {
namespace {

// The three-building smoke run of `explore bench-suite`: one row per building, pooled statistics, the maps and
// sketched graphs written for review; bad options are one-line errors.
TEST(CliExplore, BenchSuiteSmokeRun) {
  const hnav::testing::TempDir dir;
  const std::string out = (dir.path() / "suite").string();
  const hnav::testing::CliResult run = hnav::testing::runCli(
      "explore bench-suite --buildings 3 --seed 1 --starts 1 --threads 2 --resolution 0.1 --json --out '" + out + "'",
      dir.path());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json result = nlohmann::json::parse(run.out);
  ASSERT_EQ(result.at("maps").size(), 3u);
  EXPECT_EQ(result.at("maps")[0].at("kind"), "corridor");
  EXPECT_EQ(result.at("maps")[1].at("kind"), "ring");
  EXPECT_EQ(result.at("maps")[2].at("kind"), "hall");
  EXPECT_EQ(result.at("pooled").at("runs"), 3);
  EXPECT_GE(result.at("pooled").at("explored_fraction_min").get<double>(), 0.99);
  EXPECT_TRUE(result.at("targets").contains("maps_better_share"));
  for (const nlohmann::json& map : result.at("maps")) {
    for (const nlohmann::json& r : map.at("runs")) {
      EXPECT_LE(r.at("reversals").get<int>(), r.at("replans").get<int>());  // a reversal is one kind of re-plan
      EXPECT_GE(r.at("revisits").get<int>(), 0);
      EXPECT_GE(r.at("corrected_edges").get<int>(), 0);
    }
  }
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "suite" / "suite.md"));
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "suite" / "building_2.graph.yaml"));
  const hnav::testing::CliResult bad = hnav::testing::runCli("explore bench-suite --threads 0", dir.path());
  EXPECT_NE(bad.exit_code, 0);
  const hnav::testing::CliResult unpaired = hnav::testing::runCli(
      "explore bench-suite --buildings 0 --real-map x.yaml", dir.path());
  EXPECT_EQ(unpaired.exit_code, 1);
  EXPECT_NE(unpaired.err.find("--real-graph"), std::string::npos);
}

}  // namespace
}  // namespace hnav
