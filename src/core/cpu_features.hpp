#pragma once
// The instruction set a build may use (CMake's FREEFLIGHT_ARCH, by default `native`: the build machine's
// own) against the CPU the process runs on. A binary built on one machine and started on an older one
// (a cluster's login node and its compute nodes) would otherwise die of SIGILL somewhere in a kernel;
// app::main asks first and refuses with a message naming what is missing and how to rebuild.

#include <string>

namespace freeflight::cpu {

// Up to this many extensions are checked (the x86-64-v2 to v4 levels and the AVX-512 families).
inline constexpr int max_features = 32;

struct FeatureList {
  const char* names[max_features];
  int count = 0;
};

// The extensions the compiler was allowed to use, by their GCC names ("avx2", "avx512f", ...); empty on
// a target other than x86-64.
FeatureList build_features();

// Those of build_features() this CPU lacks; empty when it can run the build. Compiled for the baseline
// x86-64 itself and free of library calls, so it is safe to call first on any x86-64 CPU.
FeatureList missing_features();

// FREEFLIGHT_ARCH as the build was configured ("native", "x86-64-v2", ...).
const char* build_arch();

// One line for --version and the run log: "built for native (avx2 fma avx512f ...)".
std::string build_description();

}  // namespace freeflight::cpu
