// The build's instruction set against the CPU (core/cpu_features.hpp): what the compiler may use is
// listed from its target macros, and the machine that built and runs the tests can run the build.
#include <gtest/gtest.h>

#include <string>

#include "core/cpu_features.hpp"

namespace freeflight {
namespace {

bool listed(const cpu::FeatureList& f, const std::string& name) {
  for (int i = 0; i < f.count; ++i)
    if (name == f.names[i]) return true;
  return false;
}

TEST(CpuFeatures, TheListFollowsTheCompilersTargetMacros) {
  const cpu::FeatureList f = cpu::build_features();
#if defined(__x86_64__)
#ifdef __AVX2__
  EXPECT_TRUE(listed(f, "avx2"));
#else
  EXPECT_FALSE(listed(f, "avx2"));
#endif
#ifdef __AVX512F__
  EXPECT_TRUE(listed(f, "avx512f"));
#else
  EXPECT_FALSE(listed(f, "avx512f"));
#endif
#ifdef __SSE4_2__
  EXPECT_TRUE(listed(f, "sse4.2"));
#else
  EXPECT_FALSE(listed(f, "sse4.2"));
#endif
#else
  EXPECT_EQ(f.count, 0);
#endif
  EXPECT_LE(f.count, cpu::max_features);
}

TEST(CpuFeatures, TheMachineThatBuiltTheTestsCanRunThem) {
  // Were anything missing this process would not have got here; the check must agree.
  EXPECT_EQ(cpu::missing_features().count, 0);
}

TEST(CpuFeatures, TheDescriptionNamesTheArchAndItsExtensions) {
  const std::string d = cpu::build_description();
  EXPECT_EQ(d.rfind(std::string("built for ") + cpu::build_arch(), 0), 0u) << d;
  const cpu::FeatureList f = cpu::build_features();
  for (int i = 0; i < f.count; ++i) EXPECT_NE(d.find(f.names[i]), std::string::npos) << f.names[i];
}

}  // namespace
}  // namespace freeflight
