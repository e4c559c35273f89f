#pragma once
/// @file
/// What `hnav nbv plan` does: a scene file → the greedy next-best-view plan (planner.hpp) with its observable
/// texels, coverage over the steps, a picture per step and the utility maps, optionally the exhaustive
/// ground-truth utility map (Fig. 6.5) of the first step's candidate with the largest estimated gains, with its
/// rank correlation and top-k overlap.

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "hnav/gl/context.hpp"
#include "hnav/nbv/observable.hpp"
#include "hnav/nbv/planner.hpp"

namespace hnav::nbv {

/// One plan run.
struct PlanJob {
  std::filesystem::path scene_file;  ///< any format loadScene reads
  NbvOptions options;
  ObservableOptions observable;      ///< sampling of the observable texels
  int ground_truth_stride = 0;       ///< > 0: the exhaustive utility map of step 1 at every n-th cell
  int top_k = 20;                    ///< k of the ground truth's top-k overlap
  int picture_width = 480;           ///< pixels of the step pictures (overview camera)
  std::filesystem::path out;         ///< plan.json, step_NN.png, utility_NN.png (+ ground_truth.png)

  /// False (with the reason) for an empty scene path or output directory, or invalid options.
  bool isValid(std::string* why) const;
};

/// "A:B" or "A" (metres) into the camera-height range of `options`; throws InputError("--camera-height", …).
void parseCameraHeights(const std::string& text, NbvOptions& options);

/// Runs the job on `context` (the GL kernels; null: the CPU references). Pictures: the scene from in front of and
/// above the regions (on the start's side) with region-of-interest texels red, observed ones green, the step's camera a white
/// dot; utility maps with north up: obstacles black, off the camera surfaces dark grey, U from blue (lowest) to
/// white, cells with an estimated gain yellow to red, the chosen cell white. Returns what plan.json holds.
/// Throws InputError for a bad scene file or options.
nlohmann::json runPlanJob(const PlanJob& job, gl::Context* context);

}  // namespace hnav::nbv
