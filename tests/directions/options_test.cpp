// Options validation in directions: NaN, infinities and absurd sizes are refused with a reason, and a model
// file's weights must stay in the range where rewards do not overflow.

#include <gtest/gtest.h>

#include <fstream>
#include <limits>
#include <string>

#include "hnav/core/error.hpp"
#include "hnav/directions/benchmark.hpp"
#include "hnav/directions/describe.hpp"
#include "hnav/directions/instruction_mdp.hpp"
#include "hnav/directions/max_ent_irl.hpp"
#include "hnav/directions/street_grid.hpp"
#include "options_check.hpp"
#include "test_support.hpp"

namespace hnav::directions {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

using hnav::testing::expectRejected;

TEST(DirectionsOptions, StreetGridIrlAndBench) {
  expectRejected<StreetGridOptions>([](auto& o) { o.spacing_m = kInf; }, "spacing_m");
  expectRejected<StreetGridOptions>([](auto& o) { o.spacing_m = kNan; }, "spacing_m");
  expectRejected<StreetGridOptions>([](auto& o) { o.landmarks = 1 << 30; }, "landmarks");
  EXPECT_THROW(makeStreetGrid([] {
                 StreetGridOptions o;
                 o.spacing_m = kNan;
                 return o;
               }()),
               InputError);
  expectRejected<MaxEntIrl::Options>([](auto& o) { o.lambda = 1e9; }, "lambda");
  expectRejected<MaxEntIrl::Options>([](auto& o) { o.max_iterations = 1 << 30; }, "max_iterations");
  expectRejected<MaxEntIrl::Options>([](auto& o) { o.gradient_tolerance = kInf; }, "tolerances");
  expectRejected<MaxEntIrl::Options>([](auto& o) { o.lbfgs_rank = 100000; }, "lbfgs_rank");
  expectRejected<DirectionsBenchOptions>([](auto& o) { o.train_routes = 1 << 30; }, "train_routes");
  expectRejected<DirectionsBenchOptions>([](auto& o) { o.curve = {1, 1 << 30}; }, "curve");
  expectRejected<DirectionsBenchOptions>([](auto& o) { o.test_samples_per_route = 0; }, "test_samples_per_route");
  expectRejected<DirectionsBenchOptions>([](auto& o) { o.max_route_m = kInf; }, "max_route_m");
}

TEST(DirectionsOptions, InstructionMdpLimits) {
  expectRejected<InstructionMdpOptions>([](auto& o) { o.max_counter = 100000; }, "limits");
  expectRejected<InstructionMdpOptions>([](auto& o) { o.max_passing_landmarks = 5000; }, "limits");
  expectRejected<InstructionMdpOptions>([](auto& o) { o.head_towards_max_m = kInf; }, "finite");
  expectRejected<InstructionMdpOptions>([](auto& o) { o.destination_radius_m = kNan; }, "positive");
}

TEST(DirectionsOptions, ModelWeightsMustStayBounded) {
  hnav::testing::TempDir dir;
  const DirectionsModel base = DirectionsModel::landmarkTeacher();
  for (const double w : {1e6, -1e6}) {
    DirectionsModel m = base;
    m.weights.front() = w;
    m.save(dir / "ok.json");
    EXPECT_NO_THROW(DirectionsModel::load(dir / "ok.json")) << w;
  }
  for (const double w : {1e7, -1e300}) {
    DirectionsModel m = base;
    m.weights.front() = w;
    m.save(dir / "bad.json");
    EXPECT_THROW(DirectionsModel::load(dir / "bad.json"), InputError) << w;
  }
}

}  // namespace
}  // namespace hnav::directions
