#pragma once
/// \file
/// Included by every MPE unit that computes the world's numbers: refuses to compile them with
/// fast-math (which may reorder sums, drop signed zeros, flush denormals). envs/CMakeLists.txt
/// gives these units -ffp-contract=off -fno-fast-math after every other flag, so a build with
/// CMAKE_CXX_FLAGS="-ffast-math -march=native" still compiles them exactly; the test
/// mpe_exact_fp compiles them with such flags and checks that no fused multiply-add is emitted.

#if defined(__FAST_MATH__)
#error "envs/mpe must be compiled without -ffast-math: MPE2's numbers are reproduced bit for bit"
#endif
