#pragma once
/// @file
/// Diagnosis of node noise (Fig. 3.7; `hnav explore bench-suite --noise-oracle`): the TSP-guided strategy runs on
/// a noisy sketch but is given the noise-free one for a single part of its work, so that a suite can tell how much
/// of the loss under noise comes from that part. Not a strategy option: a real robot has no noise-free sketch.

#include <string>

namespace hnav::explore {

/// Which part of TourGuided works from the noise-free sketch (TourGuided::setNoiseOracle).
enum class NoiseOracle {
  kNone,           ///< none: the strategy as it runs on a robot
  kFirstTour,      ///< the start node and the first tour are solved on the noise-free nodes and lines (re-plans not)
  kNodePositions,  ///< the nodes stand at their noise-free positions for the frontier assignment, and so for the start
                   ///< node, the edge checks and the map metric; the lines keep their noisy lengths, and the visit
                   ///< test keeps the noisy positions
};

/// Parses "none", "first-tour" or "positions"; throws InputError("noise oracle", …) otherwise.
NoiseOracle parseNoiseOracle(const std::string& name);
/// The name parseNoiseOracle() accepts.
std::string noiseOracleName(NoiseOracle oracle);

}  // namespace hnav::explore
