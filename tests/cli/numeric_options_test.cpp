// Every numeric option of every verb rejects 0 / negative / NaN / ±inf / absurdly large values where they are
// out of range with exit code 1 and one line naming the option, before the verb does any work.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <future>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "test_support.hpp"

namespace hnav {
namespace {

using hnav::testing::CliResult;
using hnav::testing::runCli;
using hnav::testing::TempDir;

// Bad values by the kind of range an option has: one out of the range and one not finite or far beyond it. Each
// process start costs a fraction of a second, so two per option; the check behind every option is one function
// (numberIn over hnav::checkRange, whose NaN/inf/bound cases test_core covers value by value).
const std::vector<std::string> kPositive = {"0", "nan"};
const std::vector<std::string> kNonNegative = {"-1", "inf"};
const std::vector<std::string> kFraction = {"1.5", "nan"};
const std::vector<std::string> kCount = {"0", "99999999999"};
const std::vector<std::string> kCountOrZero = {"-1", "-inf"};
const std::vector<std::string> kSigned = {"nan", "-1e308"};
const std::vector<std::string> kGrid = {"1e-300", "nan"};  // 0 means no grid; a tiny spacing would never end
const std::vector<std::string> kPoint = {"0,inf", "-1e308,0"};  // x,y options

// One verb invocation (required arguments included) and the flags whose values are swept.
struct Sweep {
  std::string verb;
  std::vector<std::pair<std::string, const std::vector<std::string>*>> flags;
};

struct Case {
  std::string args;
  std::string flag;
};

using hnav::testing::countLines;

// The systems this hnav was built with (modules can be left out), from the commands `hnav --help` lists.
std::vector<std::string> builtSystems(const std::filesystem::path& scratch) {
  const CliResult help = runCli("--help", scratch);
  std::vector<std::string> systems;
  for (const char* name : {"map", "explore", "features", "gl", "scene", "directions", "coverage"}) {
    if (help.out.find(std::string("\n  ") + name + " ") != std::string::npos) systems.push_back(name);
  }
  return systems;
}

std::vector<Case> allCases(const std::string& map, const std::string& graph, const std::string& out,
                           const std::vector<std::string>& systems) {
  const std::string explore = "--map '" + map + "' --graph '" + graph + "' --out '" + out + "' --quiet";
  const std::vector<std::pair<std::string, const std::vector<std::string>*>> explore_flags = {
      {"--robot-radius", &kNonNegative}, {"--beams", &kCount},           {"--max-range", &kPositive},
      {"--speed", &kPositive},           {"--min-frontier", &kNonNegative}, {"--progress-timeout", &kNonNegative},
      {"--observed-unknown-share", &kSigned}, {"--alpha1", &kNonNegative}, {"--alpha2", &kNonNegative},
      {"--alpha3", &kNonNegative},       {"--alpha4", &kNonNegative},   {"--tsp-time-limit", &kPositive},
      {"--assignment-resolution", &kPositive}, {"--anchor-radius", &kNonNegative},
      {"--correction-batch", &kNonNegative}};
  const std::string frames = "--rgb a.png --depth a_d.png --camera c.yaml --out '" + out + "'";
  const std::vector<Sweep> sweeps = {
      {"map render '" + map + "' --out '" + out + "'", {{"--robot-radius", &kNonNegative}, {"--scale", &kPositive}}},
      {"map path '" + map + "' --from 1,1 --to 2,2", {{"--robot-radius", &kNonNegative}}},
      {"map path '" + map + "' --to 2,2", {{"--from", &kPoint}}},
      {"map generate --out '" + out + "'",
       {{"--width", &kPositive}, {"--height", &kPositive}, {"--resolution", &kPositive},
        {"--min-room", &kPositive}, {"--max-room", &kPositive}, {"--extra-doors", &kFraction}}},
      {"explore run --start 1,1 " + explore, explore_flags},
      {"explore run --start 1,1 " + explore, {{"--frames", &kCountOrZero}}},
      {"explore run " + explore, {{"--start", &kPoint}}},
      {"explore bench " + explore, {{"--starts", &kCount}, {"--noise", &kNonNegative}, {"--speed", &kPositive}}},
      {"explore graph --map '" + map + "' --draft g.yaml --out '" + out + "'",
       {{"--spacing", &kPositive}, {"--coverage", &kPositive}, {"--grid", &kGrid}}},
      {"explore generate --out '" + out + "'", {{"--index", &kCount}, {"--resolution", &kPositive}}},
      {"features eval " + frames, {{"--features", &kCount}, {"--ratio", &kPositive}, {"--frames", &kCountOrZero}}},
      {"features bench " + frames,
       {{"--keypoints", &kCount}, {"--repeats", &kCount}, {"--warmup", &kCountOrZero},
        {"--runs-per-round", &kCount}, {"--features", &kCount}}},
      {"scene render s.glb --out '" + out + "'", {{"--width", &kCount}, {"--depth-scale", &kPositive}}},
      {"scene synth-rgbd s.glb --walk '0,0;1,1' --out '" + out + "'",
       {{"--speed", &kPositive}, {"--step-frequency", &kPositive}, {"--camera-height", &kPositive},
        {"--pitch", &kSigned}, {"--sway", &kNonNegative}, {"--bounce", &kNonNegative}, {"--rate", &kPositive},
        {"--blur", &kCount}}},
      {"gl info", {{"--device", &kSigned}}},
      {"coverage irm build --urdf u.urdf --out '" + out + "/irm.sqlite'", {{"--samples", &kCount}}},
      {"coverage plan --scene s.dae --robot u.urdf --irm i.sqlite --out '" + out + "'",
       {{"--resolution", &kPositive}, {"--range", &kPositive}, {"--rays", &kCount}, {"--orientations", &kCount},
        {"--max-voxels", &kCount}, {"--robot-radius", &kNonNegative}, {"--start", &kPoint}}},
      {"directions learn --corpus c.json --out '" + out + "/w.json'",
       {{"--lambda", &kNonNegative}, {"--max-iterations", &kCount}, {"--max-pairs", &kCountOrZero}}},
      {"directions sample --routes r.json --out '" + out + "/c.json'", {{"--n", &kCount}}},
      {"directions annotate --corpus c.json --out '" + out + "/g.json'",
       {{"--warn-below", &kFraction}, {"--max-group", &kCount}}},
      {"directions bench --out '" + out + "'",
       {{"--train-routes", &kCount}, {"--test-routes", &kCount}, {"--curve", &kCount}, {"--lambda", &kNonNegative}}},
      {"directions follow --out '" + out + "'",
       {{"--routes", &kCount}, {"--texts", &kCountOrZero}, {"--short-step-m", &kNonNegative}}},
  };
  std::vector<Case> cases;
  for (const Sweep& s : sweeps) {
    const std::string system = s.verb.substr(0, s.verb.find(' '));
    if (std::find(systems.begin(), systems.end(), system) == systems.end()) continue;  // module not built
    for (const auto& [flag, values] : s.flags) {
      for (const std::string& v : *values) cases.push_back({s.verb + " " + flag + " '" + v + "'", flag});
    }
  }
  return cases;
}

TEST(CliNumericOptions, OutOfRangeValuesExitOneNamingTheOption) {
  TempDir dir;
  // A small generated map and graph, so the verbs would have real work to do if the value slipped through.
  ASSERT_EQ(runCli("explore generate --index 1 --resolution 0.1 --out '" + (dir / "maps").string() + "' --quiet",
                   dir / "gen").exit_code, 0);
  const std::string map = (dir / "maps" / "map1.yaml").string(), graph = (dir / "maps" / "map1.graph.yaml").string();
  const std::vector<std::string> systems = builtSystems(dir / "help");
  const std::vector<Case> cases = allCases(map, graph, (dir / "out").string(), systems);
  ASSERT_GT(cases.size(), systems.size() >= 6 ? 120u : 30u);
  // Four runs at a time: each is a process start and an option check.
  std::vector<CliResult> results(cases.size());
  for (std::size_t begin = 0; begin < cases.size(); begin += 4) {
    std::vector<std::future<CliResult>> batch;
    for (std::size_t i = begin; i < std::min(cases.size(), begin + 4); ++i) {
      batch.push_back(std::async(std::launch::async, [&, i] {
        return runCli(cases[i].args, dir / ("run" + std::to_string(i % 4)));
      }));
    }
    for (std::size_t k = 0; k < batch.size(); ++k) results[begin + k] = batch[k].get();
  }
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const CliResult& r = results[i];
    SCOPED_TRACE("hnav " + cases[i].args);
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_EQ(countLines(r.err), 1) << r.err;
    EXPECT_EQ(r.err.rfind("hnav: error: " + cases[i].flag + ": ", 0), 0u) << r.err;
  }
}

TEST(CliNumericOptions, ReportedCasesAndValuesOnlyTheMapReveals) {
  TempDir dir;
  ASSERT_EQ(runCli("map generate --seed 3 --width 30 --height 20 --out '" + (dir / "m").string() + "' --quiet",
                   dir / "gen").exit_code, 0);
  const std::string map = (dir / "m" / "floorplan.yaml").string();
  ASSERT_EQ(runCli("explore generate --index 2 --resolution 0.1 --out '" + (dir / "e").string() + "' --quiet",
                   dir / "gen").exit_code, 0);
  const std::string explore_map = (dir / "e" / "map2.yaml").string();
  const std::string graph = (dir / "e" / "map2.graph.yaml").string();
  const std::vector<Case> cases = {
      {"map path '" + map + "' --from 1,1 --to 2,2 --robot-radius -1", "--robot-radius"},
      {"map render '" + map + "' --scale 0 --out '" + (dir / "o").string() + "'", "--scale"},
      {"explore run --map '" + explore_map + "' --graph '" + graph + "' --start 2,2 --assignment-resolution 0",
       "--assignment-resolution"},
      // in range for the flag, too large for this map's picture
      {"map render '" + map + "' --scale 64 --out '" + (dir / "o").string() + "'", "--scale"},
      // every field in range, the combination too large
      {"map generate --width 9000 --height 9000 --resolution 0.05 --out '" + (dir / "o").string() + "'", "options"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE("hnav " + c.args);
    const CliResult r = runCli(c.args, dir / "run");
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_EQ(countLines(r.err), 1) << r.err;
    EXPECT_EQ(r.err.rfind("hnav: error: " + c.flag + ": ", 0), 0u) << r.err;
  }
  // Non-numbers stay usage errors (exit 2), as before.
  EXPECT_EQ(runCli("map render '" + map + "' --scale abc --out x", dir / "run").exit_code, 2);
}

}  // namespace
}  // namespace hnav
