#pragma once
/// @file
/// `hnav demo`: a small instance of every system that exists, written as one self-contained HTML page
/// (DIR/index.html) with pictures and numbers, plus the raw outputs beside it. Runs on data hnav makes itself;
/// real data under $HNAV_DATA_DIR is shown too when present.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hnav/core/floor_plan.hpp"
#include "hnav/core/progress.hpp"
#include "hnav/viz/html_report.hpp"

namespace hnav::demo {

/// Options of runDemo().
struct DemoOptions {
  std::filesystem::path out = "demo-out";  ///< output directory (created if missing)
  std::uint64_t seed = 1;                  ///< seed of every random choice
  bool use_data_dir = true;                ///< also show real data from $HNAV_DATA_DIR when present

  /// True when `out` names a directory (non-empty); otherwise false with the reason in *why.
  bool isValid(std::string* why) const;
};

/// What runDemo() did.
struct DemoSummary {
  std::filesystem::path index;                ///< the HTML page
  std::vector<std::string> sections;          ///< section ids, in page order
  nlohmann::json numbers;                     ///< key numbers per section
  double seconds = 0.0;                       ///< wall-clock time

  nlohmann::json toJson() const;
};

/// The explore section: greedy vs TSP-guided exploration of a generated building from a few seeded starts.
/// Writes side files under options.out / "explore".
nlohmann::json addExploreSection(HtmlReport& report, const DemoOptions& options, Progress* progress);

/// The features section: our RGB-D descriptor against BRAND, ORB and SIFT (PR curves, match picture, time per
/// 100 descriptors) on a generated frame and on the TUM fr2/desk frames when present. Side files under
/// options.out / "features".
nlohmann::json addFeaturesSection(HtmlReport& report, const DemoOptions& options, Progress* progress);
/// The slam section: with the scene module, a synthetic humanoid loop walk (generated apartment, ray-cast frames)
/// tracked with FAB-MAP loops closed, its trajectory picture and ATE; ATE/RPE of a generated walk with a drifting
/// estimate; when present the tracker on the 16 fr3 frames and RGBD-SLAM's fr1_xyz estimate. Side files under
/// options.out / "slam".
nlohmann::json addSlamSection(HtmlReport& report, const DemoOptions& options, Progress* progress);

/// The scene section: the cupboard (when present) and a generated kitchen, doors closed and open, rendered with
/// GLES 3.2 and compared with the ray caster (ray caster only when EGL is unavailable). Side files under
/// options.out / "scene".
nlohmann::json addSceneSection(HtmlReport& report, const DemoOptions& options, Progress* progress);
/// The nbv section: a few greedy next-best-view steps (ch. 6.4.6) on the cupboard (or a generated kitchen) at
/// small sizes, with step pictures and a utility map. Side files under options.out / "nbv".
nlohmann::json addNbvSection(HtmlReport& report, const DemoOptions& options, Progress* progress);
/// The coverage section: viewing poses and a tour for a humanoid (ch. 5.6) on a generated kitchen, every door
/// open — the Nao from $HNAV_DATA_DIR when present, else the small humanoid written in code — with the plan's
/// pictures and coverage of the observable ROI. Side files under options.out / "coverage".
nlohmann::json addCoverageSection(HtmlReport& report, const DemoOptions& options, Progress* progress);
/// The directions section: a route described turn by turn and in two learned styles, on a generated street grid
/// and in Monaco when present, plus the reward-recovery curve. Side files under options.out / "directions".
nlohmann::json addDirectionsSection(HtmlReport& report, const DemoOptions& options, Progress* progress);

/// The floor plan every section of the demo shares (30 m × 20 m office floor, wide margin for legends).
FloorPlanOptions demoFloorPlanOptions(std::uint64_t seed);

/// Runs the section of every system that is built (core always; tsp, explore, features, slam, scene and directions
/// when their modules are, HNAV_WITH_<MODULE>; only those add*Section functions exist) and writes DIR/index.html
/// (atomically). Throws InputError when out is not a directory.
DemoSummary runDemo(const DemoOptions& options, Progress* progress = nullptr);

/// The core section: a generated floor plan with inflation, clearance, a shortest path and path statistics,
/// and the Intel map when present. Writes side files under options.out / "core"; returns its key numbers.
nlohmann::json addCoreSection(HtmlReport& report, const DemoOptions& options, Progress* progress);

/// The tsp section: certified optimal tours through a generated building's rooms (real-valued path-length
/// costs), of random points, and of TSPLIB a280 when present. Writes side files under options.out / "tsp".
nlohmann::json addTspSection(HtmlReport& report, const DemoOptions& options, Progress* progress);

}  // namespace hnav::demo
