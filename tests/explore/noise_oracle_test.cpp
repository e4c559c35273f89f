#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <vector>

#include "hnav/core/error.hpp"
#include "hnav/core/occupancy_grid.hpp"
#include "hnav/explore/benchmark.hpp"
#include "hnav/explore/laser.hpp"
#include "hnav/explore/noise_oracle.hpp"
#include "hnav/explore/strategy.hpp"

namespace hnav::explore {
namespace {

// A 20 × 7 m hall seen from (2, 1.5), with ten door nodes sketched along both long walls (a zigzag of lines).
struct OracleHall {
  OccupancyGrid truth;
  LogOddsMap map;
  TopoMetricGraph sketch;

  OracleHall() : truth(makeTruth()), map(truth) {
    map.integrateScan(truth.obstacleMask(), {2.0, 1.5}, LaserOptions{});
    for (int i = 0; i < 5; ++i) {
      sketch.addNode({2 * i, {2.0 + 4.0 * i, 5.5}, NodeLabel::kExplore, ""});
      sketch.addNode({2 * i + 1, {2.0 + 4.0 * i, 1.5}, NodeLabel::kExplore, ""});
    }
    for (int v = 1; v < 10; ++v) sketch.addEdge(v - 1, v);
  }
  static OccupancyGrid makeTruth() {
    MapMetadata md;
    md.resolution = 0.1;
    OccupancyGrid t(200, 70, md, OccupancyGrid::kFree);
    for (int x = 0; x < 200; ++x) t.cells()(x, 0) = t.cells()(x, 69) = OccupancyGrid::kOccupied;
    for (int y = 0; y < 70; ++y) t.cells()(0, y) = t.cells()(199, y) = OccupancyGrid::kOccupied;
    return t;
  }
  DecisionInput input() const { return {map, {2.0, 1.5}, *truth.worldToCell({2.0, 1.5}), 0.0, 0.0, nullptr}; }
};

constexpr double kOracleTestSigma = 2.0;
constexpr std::uint64_t kOracleTestSeed = 7;

// A TourGuided on `graph` after begin() in the hall, with the hall's sketch as the reference of `oracle`.
std::unique_ptr<TourGuided> begunInHall(const OracleHall& hall, const TopoMetricGraph& graph, NoiseOracle oracle) {
  auto strategy = std::make_unique<TourGuided>(graph, TourGuidedOptions{});
  if (oracle != NoiseOracle::kNone) strategy->setNoiseOracle(hall.sketch, oracle);
  strategy->begin(hall.input());
  return strategy;
}

// The hall's strategy on the noise-free sketch, on the noisy one, and on the noisy one with `oracle`.
struct OracleTrio {
  std::unique_ptr<TourGuided> clean, plain, oracle;
};
OracleTrio trioInHall(const OracleHall& hall, NoiseOracle oracle) {
  const TopoMetricGraph noisy = perturbGraph(hall.sketch, kOracleTestSigma, kOracleTestSeed);
  return {begunInHall(hall, hall.sketch, NoiseOracle::kNone), begunInHall(hall, noisy, NoiseOracle::kNone),
          begunInHall(hall, noisy, oracle)};
}

TEST(NoiseOracle, FirstTourIsSolvedOnTheNoiseFreeSketch) {
  const OracleHall hall;
  const auto [clean, plain, oracle] = trioInHall(hall, NoiseOracle::kFirstTour);
  // The noise changes the first tour; the oracle gives the noise-free one back, start node included.
  ASSERT_NE(plain->initialTour().order, clean->initialTour().order);
  EXPECT_EQ(oracle->initialTour().order, clean->initialTour().order);
  EXPECT_EQ(oracle->startNode(), clean->startNode());
  EXPECT_NEAR(oracle->initialTour().length_m, clean->initialTour().length_m, 1e-9);
  // The rest of the run keeps the noisy nodes: the frontier assignment places them where the noise put them.
  EXPECT_EQ(oracle->assigner()->nodeCells(), plain->assigner()->nodeCells());
}

TEST(NoiseOracle, PositionsPlaceTheAssignmentsNodesAtTheirNoiseFreeCells) {
  const OracleHall hall;
  const auto [clean, plain, oracle] = trioInHall(hall, NoiseOracle::kNodePositions);
  ASSERT_NE(plain->assigner()->nodeCells(), clean->assigner()->nodeCells());
  EXPECT_EQ(oracle->assigner()->nodeCells(), clean->assigner()->nodeCells());
  EXPECT_EQ(oracle->startNode(), clean->startNode());
  // The lines keep the noisy lengths: the graph the strategy corrects is the noisy one.
  EXPECT_EQ(oracle->graph().nodes()[3].position, plain->graph().nodes()[3].position);
}

TEST(NoiseOracle, NamesParseAndAMismatchedReferenceIsRefused) {
  for (const NoiseOracle o : {NoiseOracle::kNone, NoiseOracle::kFirstTour, NoiseOracle::kNodePositions}) {
    EXPECT_EQ(parseNoiseOracle(noiseOracleName(o)), o);
  }
  EXPECT_THROW(parseNoiseOracle("tour"), InputError);
  const OracleHall hall;
  TopoMetricGraph fewer;
  fewer.addNode({0, {1.0, 1.0}, NodeLabel::kExplore, ""});
  TourGuided strategy(hall.sketch, TourGuidedOptions{});
  EXPECT_THROW(strategy.setNoiseOracle(fewer, NoiseOracle::kFirstTour), std::logic_error);
  BenchmarkOptions defaults;
  EXPECT_EQ(defaults.noise_oracle, NoiseOracle::kNone);
}

}  // namespace
}  // namespace hnav::explore
