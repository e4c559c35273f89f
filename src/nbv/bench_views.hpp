#pragma once
// Private: the rows of Table 6.2 for the view kernels (Alg. 6.4–6.6), GL and CPU factories on the bench kitchen.

#include "hnav/nbv/bench.hpp"

namespace hnav::nbv::detail {

/// Alg. 6.4: the kitchen (every object open) seen by its overview camera at 1280 × 960 into 1024² texel grids,
/// an uncommitted evaluation with the read-back of its count; the check compares GL and Embree counts.
PreparedKernel glInformationGainKernel(BenchInput& in);
PreparedKernel cpuInformationGainKernel(BenchInput& in);
/// Alg. 6.5: six 1024² cube faces → 1024 × 512 at the loop's panorama centre (an opening or a region) whose
/// utility map has the most cells with a gain (the first region's centre pulled 0.3 m towards the camera if none).
PreparedKernel glPanoramaKernel(BenchInput& in);
PreparedKernel cpuPanoramaKernel(BenchInput& in);
/// Alg. 6.6: the n × n utility map of that panorama on the bench cost map, with the read-back.
PreparedKernel glUtilityMapKernel(BenchInput& in);
PreparedKernel cpuUtilityMapKernel(BenchInput& in);

}  // namespace hnav::nbv::detail
