// The default OpenMP thread count of a run: one unless OMP_NUM_THREADS asks for a count.
#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>
#include <string>

#include "flow/thread_count.hpp"

namespace freeflight::flow {
namespace {

// Sets OMP_NUM_THREADS (or unsets it) for one test and puts the old value back.
class ScopedEnv {
 public:
  explicit ScopedEnv(const char* value) {
    if (const char* old = std::getenv("OMP_NUM_THREADS")) m_old = old;
    if (value)
      setenv("OMP_NUM_THREADS", value, 1);
    else
      unsetenv("OMP_NUM_THREADS");
  }
  ~ScopedEnv() {
    if (m_old)
      setenv("OMP_NUM_THREADS", m_old->c_str(), 1);
    else
      unsetenv("OMP_NUM_THREADS");
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  std::optional<std::string> m_old;
};

TEST(ThreadCount, OneThreadUnlessAsked) {
  const ScopedEnv env(nullptr);
  EXPECT_EQ(default_thread_count(), 1);
}

TEST(ThreadCount, OmpNumThreadsIsHonoured) {
  const ScopedEnv env("3");
  EXPECT_EQ(default_thread_count(), 3);
}

TEST(ThreadCount, AnythingButOneCountMeansOne) {
  for (const char* v : {"0", "-2", "2,1", "two", ""}) {
    const ScopedEnv env(v);
    EXPECT_EQ(default_thread_count(), 1) << "OMP_NUM_THREADS=" << v;
  }
}

// The user's wait policy stands: with OMP_WAIT_POLICY set the call returns (it does not execute the
// program again) and leaves the variable as it was.
TEST(ThreadCount, AWaitPolicyTheUserSetIsKept) {
  const char* old = std::getenv("OMP_WAIT_POLICY");
  const std::optional<std::string> saved = old ? std::optional<std::string>(old) : std::nullopt;
  setenv("OMP_WAIT_POLICY", "active", 1);
  char name[] = "test_flow";
  char* argv[] = {name, nullptr};
  restart_with_passive_waiting(argv);
  EXPECT_STREQ(std::getenv("OMP_WAIT_POLICY"), "active");
  if (saved)
    setenv("OMP_WAIT_POLICY", saved->c_str(), 1);
  else
    unsetenv("OMP_WAIT_POLICY");
}

TEST(ThreadCount, UseThreadsSetsTheCount) {
  const int saved = thread_count();
  use_threads(1);
  EXPECT_EQ(thread_count(), 1);
  use_threads(saved);
}

}  // namespace
}  // namespace freeflight::flow
