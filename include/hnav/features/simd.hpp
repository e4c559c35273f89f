#pragma once
/// @file
/// The vector instruction sets hnav::features may use.

namespace hnav::features {

/// The widest vector instruction set our descriptor's kernels may use; each is used only where the processor has
/// it (checked at run time). Every level gives the same bits (tested); they differ in speed only. kPortable: no
/// intrinsics at all (plain C++ and GCC's generic vectors) — the only level on processors other than x86-64 and
/// in builds with the CMake option HNAV_PORTABLE.
enum class SimdLevel { kPortable, kSse2, kAvx2, kAvx512 };

/// The narrower of `wanted` and the widest level this processor and build have.
SimdLevel usableSimd(SimdLevel wanted);

}  // namespace hnav::features
