// `hnav tsp bench` and `hnav tsp solve` end to end on instances the test writes itself (no shared data): the JSON
// of the benchmark, null matches_optimum without an optimum, exit 4 for a doctored optimum, a fake Concorde
// executable that prints Concorde's output format, and exit 1 with the path or option for every bad input.

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "test_support.hpp"

namespace hnav {
namespace {

using hnav::testing::CliResult;
using hnav::testing::runCli;
using hnav::testing::TempDir;

// Optima found by enumerating every tour: six 59, seven 233, five (asymmetric) 14.
constexpr const char* kSix =
    "NAME: six\nTYPE: TSP\nDIMENSION: 6\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n"
    "1 0 0\n2 10 0\n3 20 5\n4 15 15\n5 5 12\n6 8 6\nEOF\n";
constexpr const char* kSeven =
    "NAME: seven\nTYPE: TSP\nDIMENSION: 7\nEDGE_WEIGHT_TYPE: EXPLICIT\nEDGE_WEIGHT_FORMAT: UPPER_ROW\n"
    "EDGE_WEIGHT_SECTION\n29 82 46 68 52 72\n55 46 42 43 43\n68 46 55 23\n82 15 72\n74 23\n61\nEOF\n";
constexpr const char* kFive =
    "NAME: five\nTYPE: ATSP\nDIMENSION: 5\nEDGE_WEIGHT_TYPE: EXPLICIT\nEDGE_WEIGHT_FORMAT: FULL_MATRIX\n"
    "EDGE_WEIGHT_SECTION\n0 3 9 7 4\n5 0 2 8 6\n7 4 0 3 9\n2 8 6 0 5\n6 3 7 4 0\nEOF\n";

/// DIR/instances with the three instances and an optima file listing `optima` (not every instance).
std::filesystem::path writeInstances(const TempDir& dir, const std::string& optima) {
  const auto instances = dir / "instances";
  std::filesystem::create_directories(instances);
  std::ofstream(instances / "six.tsp") << kSix;
  std::ofstream(instances / "seven.tsp") << kSeven;
  std::ofstream(instances / "five.atsp") << kFive;
  std::ofstream(instances / "optima.txt") << optima;
  return instances;
}

/// An executable shell script at path.
void writeScript(const std::filesystem::path& path, const std::string& body) {
  std::ofstream(path) << "#!/bin/sh\n" << body;
  ::chmod(path.c_str(), 0755);
}

/// A fake Concorde: checks its arguments and the instance file, burns a little CPU, prints Concorde's lines with
/// the length given for the instance's NAME (wrong_seven: 1 more for "seven").
std::string fakeConcorde(bool wrong_seven) {
  return std::string("[ \"$1\" = -x ] && [ \"$2\" = -o ] && [ \"$3\" = tour.sol ] && [ -s \"$4\" ] || exit 2\n"
                     "grep -q '^EDGE_WEIGHT_SECTION' \"$4\" || exit 3\n"
                     "i=0; while [ $i -lt 30000 ]; do i=$((i+1)); done\n"
                     "case \"$(sed -n 's/^NAME: //p' \"$4\")\" in\n"
                     "  six) len=59 ;;\n"
                     "  seven) len=") +
         (wrong_seven ? "234" : "233") +
         " ;;\n"
         "  *) exit 4 ;;\n"
         "esac\n"
         "echo \"Host: fake  Current process id: $$\"\n"
         "echo \"Optimal Solution: $len.00\"\n"
         "echo \"Total Running Time: 0.01 (seconds)\"\n";
}

const nlohmann::json* row(const nlohmann::json& rows, const std::string& name) {
  for (const auto& r : rows)
    if (r["name"] == name) return &r;
  return nullptr;
}

TEST(TspCli, BenchReportsEveryInstanceWithNullWhereNoOptimumIsKnown) {
  TempDir dir;
  const auto instances = writeInstances(dir, "six 59\nfive 14\n");  // seven has no known optimum
  const CliResult r = runCli("tsp bench '" + instances.string() + "' --json --time-limit 60", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = nlohmann::json::parse(r.out);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0]["name"], "five");  // sorted by size
  EXPECT_EQ(rows[2]["name"], "seven");
  for (const auto& [name, length] : {std::pair{"six", 59}, std::pair{"seven", 233}, std::pair{"five", 14}}) {
    const auto* x = row(rows, name);
    ASSERT_NE(x, nullptr) << name;
    EXPECT_EQ((*x)["length"], length) << name;
    EXPECT_EQ((*x)["lower_bound"], length) << name;
    EXPECT_EQ((*x)["proved"], true) << name;
    EXPECT_TRUE((*x)["concorde"].is_null()) << name;            // no --concorde: nothing measured
    EXPECT_TRUE((*x)["concorde_reference"].is_null()) << name;  // no quoted figure for these names
    EXPECT_GE((*x)["cpu_seconds"].get<double>(), 0.0) << name;
  }
  EXPECT_EQ((*row(rows, "six"))["matches_optimum"], true);
  EXPECT_EQ((*row(rows, "five"))["matches_optimum"], true);
  EXPECT_TRUE((*row(rows, "seven"))["matches_optimum"].is_null());
  EXPECT_TRUE((*row(rows, "seven"))["known_optimum"].is_null());
}

TEST(TspCli, BenchLabelsQuotedConcordeTimesAsReference) {
  TempDir dir;
  const auto instances = writeInstances(dir, "");
  std::ofstream(instances / "kroA100.tsp") << kSix;  // a stand-in named like a quoted instance: only labels matter
  const CliResult r = runCli("tsp bench '" + instances.string() + "' --json", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = nlohmann::json::parse(r.out);
  const auto* x = row(rows, "kroA100");
  ASSERT_NE(x, nullptr);
  EXPECT_TRUE((*x)["concorde"].is_null());
  EXPECT_EQ((*x)["concorde_reference"]["cpu_seconds"], 0.10);
  EXPECT_NE((*x)["concorde_reference"]["source"].get<std::string>().find("not measured in this run"),
            std::string::npos);
  EXPECT_FALSE(x->contains("concorde_cpu_seconds"));
  const CliResult table = runCli("tsp bench '" + instances.string() + "' --quiet --out '" + (dir / "o").string() + "'",
                                 dir.path());
  ASSERT_EQ(table.exit_code, 0) << table.err;
  const std::string md = hnav::testing::slurp(dir / "o" / "tsp_bench.md");
  EXPECT_NE(md.find("Concorde CPU s (reference)"), std::string::npos) << md;
  EXPECT_NE(md.find("Concorde CPU s (measured)"), std::string::npos) << md;
  EXPECT_NE(md.find("Reference column: hnav issue 3"), std::string::npos) << md;
}

TEST(TspCli, BenchExitsFourWhenAProvedLengthDiffersFromTheKnownOptimum) {
  TempDir dir;
  const auto instances = writeInstances(dir, "six 58\nseven 233\nfive 14\n");  // six's optimum is 59
  const CliResult r = runCli("tsp bench '" + instances.string() + "' --json", dir.path());
  EXPECT_EQ(r.exit_code, 4) << r.err;
  const auto rows = nlohmann::json::parse(r.out);  // the results are still printed
  EXPECT_EQ((*row(rows, "six"))["matches_optimum"], false);
  EXPECT_EQ((*row(rows, "seven"))["matches_optimum"], true);
  EXPECT_NE(r.err.find("six: proved length 59 differs from the known optimum 58"), std::string::npos) << r.err;
}

TEST(TspCli, BenchRunsAGivenConcordeRightAfterOurs) {
  TempDir dir;
  const auto instances = writeInstances(dir, "six 59\nseven 233\nfive 14\n");
  const auto concorde = dir / "fake-concorde";
  writeScript(concorde, fakeConcorde(false));
  const CliResult r =
      runCli("tsp bench '" + instances.string() + "' --json --concorde '" + concorde.string() + "'", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = nlohmann::json::parse(r.out);
  for (const char* name : {"six", "seven"}) {
    const auto& c = (*row(rows, name))["concorde"];
    ASSERT_TRUE(c.is_object()) << name;
    EXPECT_EQ(c["length"], (*row(rows, name))["length"]) << name;
    EXPECT_EQ(c["length_matches"], true) << name;
    EXPECT_EQ(c["reported_seconds"], 0.01) << name;
    EXPECT_GT(c["cpu_seconds"].get<double>(), 0.0) << name;  // measured with wait4, not the printed figure
    EXPECT_GT(c["cpu_ratio"].get<double>(), 0.0) << name;
  }
  EXPECT_NE((*row(rows, "five"))["concorde"]["skipped"].get<std::string>().find("symmetric"), std::string::npos);
}

TEST(TspCli, BenchExitsFourWhenConcordeDisagrees) {
  TempDir dir;
  const auto instances = writeInstances(dir, "");
  const auto concorde = dir / "fake-concorde";
  writeScript(concorde, fakeConcorde(true));
  const CliResult r =
      runCli("tsp bench '" + instances.string() + "' --json --concorde '" + concorde.string() + "'", dir.path());
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_EQ((*row(nlohmann::json::parse(r.out), "seven"))["concorde"]["length_matches"], false);
  EXPECT_NE(r.err.find("seven: proved length 233 differs from Concorde's 234.00"), std::string::npos) << r.err;
}

TEST(TspCli, MissingOrFailingConcordeExitsOneNamingThePath) {
  TempDir dir;
  const auto instances = writeInstances(dir, "");
  const auto missing = dir / "no-such-concorde";
  CliResult r = runCli("tsp bench '" + instances.string() + "' --concorde '" + missing.string() + "'", dir.path());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err.rfind("hnav: error: " + missing.string() + ": not an executable file", 0), 0u) << r.err;
  const auto failing = dir / "failing-concorde";
  writeScript(failing, "echo 'cannot read the problem' >&2\nexit 3\n");
  r = runCli("tsp bench '" + instances.string() + "' --concorde '" + failing.string() + "'", dir.path());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(failing.string() + ": exited with status 3: cannot read the problem"), std::string::npos)
      << r.err;
  const auto silent = dir / "silent-concorde";
  writeScript(silent, "echo 'Total Running Time: 0.01 (seconds)'\n");
  r = runCli("tsp bench '" + instances.string() + "' --concorde '" + silent.string() + "'", dir.path());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(silent.string() + ": its output has no 'Optimal Solution"), std::string::npos) << r.err;
}

TEST(TspCli, BadNumericOptionsExitOneNamingTheOption) {
  TempDir dir;
  const auto instances = writeInstances(dir, "");
  const std::string six = "'" + (instances / "six.tsp").string() + "'";
  const std::pair<std::string, std::string> cases[] = {
      {"tsp solve " + six + " --time-limit -1", "--time-limit"},
      {"tsp solve " + six + " --time-limit inf", "--time-limit"},
      {"tsp solve " + six + " --time-limit nan", "--time-limit"},
      {"tsp solve " + six + " --time-limit 1e300", "--time-limit"},
      {"tsp solve " + six + " --threads 0", "--threads"},
      {"tsp solve " + six + " --threads 100000", "--threads"},
      {"tsp solve " + six + " --start 6", "--start"},
      {"tsp solve " + six + " --start -1", "--start"},
      {"tsp solve " + six + " --end 9", "--end"},
      {"tsp bench '" + instances.string() + "' --time-limit 0", "--time-limit"},
      {"tsp bench '" + instances.string() + "' --max-cities 0", "--max-cities"},
  };
  for (const auto& [args, option] : cases) {
    const CliResult r = runCli(args, dir.path());
    EXPECT_EQ(r.exit_code, 1) << args << ": " << r.err;
    EXPECT_EQ(r.err.rfind("hnav: error: " + option + ": ", 0), 0u) << args << ": " << r.err;
  }
}

TEST(TspCli, HugeExplicitWeightIsBadInputNotAnAbort) {
  TempDir dir;
  const auto file = dir / "huge.tsp";
  std::ofstream(file) << "NAME: huge\nTYPE: TSP\nDIMENSION: 4\nEDGE_WEIGHT_TYPE: EXPLICIT\n"
                         "EDGE_WEIGHT_FORMAT: UPPER_ROW\nEDGE_WEIGHT_SECTION\n1 2 3\n4 1e308\n6\nEOF\n";
  const CliResult r = runCli("tsp solve '" + file.string() + "' --exact", dir.path());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find(file.string() + ":8: edge weight 1e+308 between nodes 2 and 4 exceeds 2^50 / DIMENSION"),
            std::string::npos)
      << r.err;
}

}  // namespace
}  // namespace hnav
