#include "core/cpu_features.hpp"

#ifndef FREEFLIGHT_ARCH_NAME
#define FREEFLIGHT_ARCH_NAME "default"
#endif

// Every extension the build's target macros say the compiler may use, each with the question
// __builtin_cpu_supports asks of the CPU (its argument must be a literal, hence the macro). The
// preprocessor sees this file's own -march, the build's; only the code is compiled for the baseline.
// These are what tell the x86-64-v2, v3 and v4 levels and the AVX-512 families apart; the rest of a
// level's extensions (lzcnt, movbe, f16c, ...) come with them on every CPU that has them.
#if defined(__x86_64__) && defined(__GNUC__)
#define FREEFLIGHT_X86_FEATURES(X)    \
  X(__SSE3__, "sse3")                 \
  X(__SSSE3__, "ssse3")               \
  X(__SSE4_1__, "sse4.1")             \
  X(__SSE4_2__, "sse4.2")             \
  X(__POPCNT__, "popcnt")             \
  X(__AVX__, "avx")                   \
  X(__AVX2__, "avx2")                 \
  X(__FMA__, "fma")                   \
  X(__BMI__, "bmi")                   \
  X(__BMI2__, "bmi2")                 \
  X(__AES__, "aes")                   \
  X(__PCLMUL__, "pclmul")             \
  X(__GFNI__, "gfni")                 \
  X(__VPCLMULQDQ__, "vpclmulqdq")     \
  X(__AVX512F__, "avx512f")           \
  X(__AVX512VL__, "avx512vl")         \
  X(__AVX512BW__, "avx512bw")         \
  X(__AVX512DQ__, "avx512dq")         \
  X(__AVX512CD__, "avx512cd")         \
  X(__AVX512VBMI__, "avx512vbmi")     \
  X(__AVX512VBMI2__, "avx512vbmi2")   \
  X(__AVX512IFMA__, "avx512ifma")     \
  X(__AVX512VNNI__, "avx512vnni")     \
  X(__AVX512BF16__, "avx512bf16")     \
  X(__AVX512BITALG__, "avx512bitalg") \
  X(__AVX512VPOPCNTDQ__, "avx512vpopcntdq")
#endif

// Whether a target macro is defined: "defined" cannot be asked in code a macro builds, but a defined one
// expands to 1 and an undefined one stays its own name, so the spelling after expansion tells.
#define FREEFLIGHT_SPELLING(x) #x
#define FREEFLIGHT_EXPANDED(x) FREEFLIGHT_SPELLING(x)
#define FREEFLIGHT_IS_DEFINED(macro) (FREEFLIGHT_EXPANDED(macro)[0] == '1')

namespace freeflight::cpu {

FeatureList build_features() {
  FeatureList out;
#ifdef FREEFLIGHT_X86_FEATURES
#define FREEFLIGHT_ADD_BUILT(macro, name) \
  if (FREEFLIGHT_IS_DEFINED(macro)) out.names[out.count++] = name;
  FREEFLIGHT_X86_FEATURES(FREEFLIGHT_ADD_BUILT)
#undef FREEFLIGHT_ADD_BUILT
#endif
  return out;
}

#ifdef FREEFLIGHT_X86_FEATURES
[[gnu::target("arch=x86-64")]]
#endif
FeatureList
missing_features() {
  FeatureList out;
#ifdef FREEFLIGHT_X86_FEATURES
  __builtin_cpu_init();
#define FREEFLIGHT_ADD_MISSING(macro, name) \
  if (FREEFLIGHT_IS_DEFINED(macro) && !__builtin_cpu_supports(name)) out.names[out.count++] = name;
  FREEFLIGHT_X86_FEATURES(FREEFLIGHT_ADD_MISSING)
#undef FREEFLIGHT_ADD_MISSING
#endif
  return out;
}

const char* build_arch() { return FREEFLIGHT_ARCH_NAME; }

std::string build_description() {
  std::string s = "built for " FREEFLIGHT_ARCH_NAME;
  const FeatureList f = build_features();
  if (f.count > 0) {
    s += " (";
    for (int i = 0; i < f.count; ++i) s += std::string(i ? " " : "") + f.names[i];
    s += ")";
  }
  return s;
}

}  // namespace freeflight::cpu
