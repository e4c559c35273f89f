// Options validation in core: checkRange/requireValid, MapMetadata, FloorPlanOptions and MapPathOptions, and
// the entry points that throw InputError for invalid options.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "hnav/core/error.hpp"
#include "hnav/core/floor_plan.hpp"
#include "hnav/core/map_path.hpp"
#include "hnav/core/occupancy_grid.hpp"

namespace hnav {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInfValue = std::numeric_limits<double>::infinity();

TEST(CheckRange, AcceptsTheClosedRangeAndNamesTheField) {
  std::string why;
  EXPECT_TRUE(checkRange(0.0, 0.0, 1.0, "x", &why));
  EXPECT_TRUE(checkRange(1.0, 0.0, 1.0, "x", &why));
  EXPECT_FALSE(checkRange(0.0, 0.0, 1.0, "x", &why, true));  // open at lo
  EXPECT_EQ(why, "x must be a finite number in (0, 1], not 0");
  for (const double bad : {kNan, kInfValue, -kInfValue, 1.0000001, -1e-300, 1e308}) {
    EXPECT_FALSE(checkRange(bad, 0.0, 1.0, "speed", &why)) << bad;
    EXPECT_EQ(why.rfind("speed must be a finite number in [0, 1]", 0), 0u) << why;
  }
  EXPECT_FALSE(checkRange(kNan, 0.0, 1.0, "x", nullptr));  // no reason wanted
}

TEST(CheckRange, RequireValidThrowsInputErrorWithTheSource) {
  MapPathOptions bad;
  bad.robot_radius_m = -1;
  try {
    requireValid(bad, "--robot-radius");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "--robot-radius");
    EXPECT_NE(e.detail().find("robot_radius_m"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(requireValid(MapPathOptions{}, "x"));
}

TEST(MapMetadataOptions, RangesOfEveryField) {
  MapMetadata m;
  std::string why;
  EXPECT_TRUE(m.isValid(&why)) << why;
  auto rejects = [&](auto change, const char* field) {
    MapMetadata c;
    change(c);
    std::string reason;
    EXPECT_FALSE(c.isValid(&reason)) << field;
    EXPECT_NE(reason.find(field), std::string::npos) << reason;
  };
  rejects([](MapMetadata& c) { c.resolution = 0; }, "resolution");
  rejects([](MapMetadata& c) { c.resolution = kNan; }, "resolution");
  rejects([](MapMetadata& c) { c.resolution = 1e5; }, "resolution");
  rejects([](MapMetadata& c) { c.origin.x = 1e308; }, "origin x");
  rejects([](MapMetadata& c) { c.origin.y = -kInfValue; }, "origin y");
  rejects([](MapMetadata& c) { c.origin.theta = kNan; }, "origin yaw");
  rejects([](MapMetadata& c) { c.free_thresh = -0.1; }, "free_thresh");
  rejects([](MapMetadata& c) { c.occupied_thresh = 1.5; }, "occupied_thresh");
  rejects([](MapMetadata& c) { c.free_thresh = 0.7; }, "free_thresh");  // not below occupied_thresh
  MapMetadata far;
  far.origin.x = 1e300;
  EXPECT_THROW(OccupancyGrid(2, 2, far), InputError);
}

TEST(MapMetadataOptions, WorldToCellSaturatesInsteadOfOverflowing) {
  MapMetadata m;
  m.resolution = 1e-3;
  const OccupancyGrid grid(4, 4, m, OccupancyGrid::kFree);
  const Cell far = grid.worldToCellUnchecked({1e30, -1e30});
  EXPECT_GT(far.x, 1 << 29);
  EXPECT_LT(far.y, -(1 << 29));
  EXPECT_FALSE(grid.inBounds(grid.worldToCellUnchecked({kNan, 0.0})));
  EXPECT_FALSE(grid.worldToCell({1e30, 0.0}).has_value());
}

TEST(FloorPlanOptionsValidation, RejectsPlansTooLargeToAllocate) {
  FloorPlanOptions o;
  std::string why;
  EXPECT_TRUE(o.isValid(&why)) << why;
  o.width_m = o.height_m = 5000.0;  // 100000 cells a side at 0.05 m
  EXPECT_FALSE(o.isValid(&why));
  EXPECT_NE(why.find("cells"), std::string::npos) << why;
  o.resolution = 1.0;
  o.width_m = o.height_m = 15000.0;  // 15000² = 2.25e8 cells: each side fits, the total does not
  EXPECT_FALSE(o.isValid(&why));
  FloorPlanOptions margin;
  margin.margin_m = 1e6;
  EXPECT_FALSE(margin.isValid(&why));
  FloorPlanOptions nan;
  nan.extra_door_probability = kNan;
  EXPECT_FALSE(nan.isValid(&why));
  EXPECT_THROW(generateFloorPlan(nan), InputError);
}

TEST(MapPathOptionsValidation, PlannerThrowsInputError) {
  const OccupancyGrid grid(8, 8, MapMetadata{}, OccupancyGrid::kFree);
  for (const double r : {-1.0, kNan, kInfValue}) {
    MapPathOptions o;
    o.robot_radius_m = r;
    EXPECT_THROW(MapPathPlanner(grid, o), InputError) << r;
  }
}

}  // namespace
}  // namespace hnav
