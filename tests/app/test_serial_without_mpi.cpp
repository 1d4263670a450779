// A serial freeflight command never starts MPI (parallel/mpi_env.hpp): the parallel layer must then work
// as one rank. This test binary (GoogleTest's own main, no MPI session) is such a process.
#include <gtest/gtest.h>

#include <vector>

#include "core/error.hpp"
#include "parallel/collective_error.hpp"
#include "parallel/mpi_env.hpp"

using namespace freeflight;

TEST(SerialWithoutMpi, OneRankAndReductionsReturnTheirInput) {
  // Another test of this binary run in the same process may have started MPI (a flow run does).
  if (parallel::initialized()) GTEST_SKIP() << "MPI was started by an earlier test in this process";
  EXPECT_EQ(parallel::rank(), 0);
  EXPECT_EQ(parallel::size(), 1);
  EXPECT_TRUE(parallel::is_root());
  parallel::barrier();
  // Exact: on one rank a reduction is the identity, not a sum with zeros.
  EXPECT_EQ(parallel::sum(0.1), 0.1);
  EXPECT_EQ(parallel::max(-2.5), -2.5);
  EXPECT_EQ(parallel::min(3.0), 3.0);
  EXPECT_TRUE(parallel::any(true));
  EXPECT_FALSE(parallel::any(false));
  std::vector<double> v{1e16, 1.0, -0.0};
  parallel::sum(v);
  parallel::min(v);
  parallel::merge_disjoint(v);
  parallel::broadcast(v);
  EXPECT_EQ(v, (std::vector<double>{1e16, 1.0, -0.0}));
  std::vector<char> bytes{'o', 'k'};
  parallel::broadcast(bytes);
  EXPECT_EQ(bytes, (std::vector<char>{'o', 'k'}));
  EXPECT_FALSE(parallel::initialized()) << "a reduction started MPI";
}

TEST(SerialWithoutMpi, ACollectiveFailureReachesTheCallerWithItsKind) {
  if (parallel::initialized()) GTEST_SKIP() << "MPI was started by an earlier test in this process";
  EXPECT_NO_THROW(parallel::collectively([] {}));
  EXPECT_THROW(parallel::collectively([] { throw InputError("bad deck"); }), InputError);
  EXPECT_FALSE(parallel::initialized());
}
