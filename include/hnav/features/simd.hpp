#pragma once
/// @file
/// The vector instruction sets hnav::features may use.

namespace hnav::features {

/// The widest vector instruction set our descriptor's kernels may use; each is used only where the processor has
/// it (checked at run time). Every level gives the same bits (tested); they differ in speed only.
enum class SimdLevel { kSse2, kAvx2, kAvx512 };

/// The widest of `wanted` and what this processor has.
SimdLevel usableSimd(SimdLevel wanted);

}  // namespace hnav::features
