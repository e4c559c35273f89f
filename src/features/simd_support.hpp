#pragma once
// Which instruction-set-specific code hnav::features compiles (private to the module).
//
// HNAV_FEATURES_X86_64: the x86-64 kernels — intrinsics, functions with target attributes and the run-time CPU
// checks that pick them. Off on every other processor (aarch64, 32-bit x86: the kernels use 64-bit intrinsics)
// and in builds with HNAV_PORTABLE (CMake option of the same name), where only portable C++ is compiled.
// HNAV_FEATURES_SSE2: SSE2 intrinsics on any x86 that has them (x86-64 always does), under the same switch.
// Every such path has a portable fallback that gives the same bits (tests/features/test_tiled.cpp).

#if defined(__x86_64__) && defined(__GNUC__) && !defined(HNAV_PORTABLE)
#define HNAV_FEATURES_X86_64 1
#endif
#if (defined(__x86_64__) || defined(__i386__)) && defined(__SSE2__) && !defined(HNAV_PORTABLE)
#define HNAV_FEATURES_SSE2 1
#endif
