// MPI is started before GoogleTest runs and stopped after it; only rank 0 reports.
#include <gtest/gtest.h>

#include "parallel/mpi_env.hpp"

// As in tests/parallel/main.cpp: OpenMPI's allocations from MPI_Init are not ours to leak-check.
extern "C" const char* __asan_default_options() { return "detect_leaks=0"; }

int main(int argc, char** argv) {
  freeflight::parallel::MpiSession mpi(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  if (freeflight::parallel::rank() != 0) {
    auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  return RUN_ALL_TESTS();
}
