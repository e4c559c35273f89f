#pragma once
/// @file
/// Pictures of a descriptor evaluation: the precision–recall plot in the style of Fig. 4.5/4.6 (x = 1 −
/// precision, y = recall, one curve per descriptor) and the matches of one frame pair side by side.

#include <filesystem>
#include <string>
#include <vector>

#include "hnav/features/evaluation.hpp"
#include "hnav/viz/plot.hpp"

namespace hnav::features {

/// The precision–recall plot of an evaluation (points with nothing returned are left out).
Plot precisionRecallPlot(const EvaluationSummary& summary, const std::string& title);

/// PNG bytes: image 1 left, image 2 right, each returned match (mutual + ratio, distance ≤ max_distance) as a
/// line — green when correct, red when wrong — with a caption line of counts.
std::string matchPicturePng(const RgbdFrame& frame1, const RgbdFrame& frame2, const FrameMatches& matches,
                            const std::string& caption, double max_distance);

/// The pictures of `hnav features eval` in `dir`: pr.svg and pr.png (precisionRecallPlot of the summary) and one
/// matches-<descriptor>.png per descriptor on `first` and its transformed copy, at the threshold of the best
/// recall at precision ≥ 0.95 (the largest threshold when none reaches it). Returns the files written.
std::vector<std::filesystem::path> writeEvaluationPictures(const EvaluationSummary& summary, const RgbdFrame& first,
                                                           const ImageTransform& transform,
                                                           const std::filesystem::path& dir);

}  // namespace hnav::features
