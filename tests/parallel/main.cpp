// The parallel tests need MPI started before GoogleTest runs and stopped after it: started here on one
// rank too (where freeflight itself starts it only for a flow run or under a launcher), so that these
// tests and verify_mpi's 1-rank runs exercise the MPI paths. tests/app/test_serial_without_mpi.cpp checks
// the same functions on a process that never starts MPI.
#include <gtest/gtest.h>

#include "parallel/mpi_env.hpp"

// OpenMPI keeps allocations from MPI_Init until exit, in plugins it has unloaded by then, so
// LeakSanitizer reports them with no module to suppress them by. This binary alone therefore runs
// without leak checking; address and UB checks stay on, and every other test binary checks leaks.
extern "C" const char* __asan_default_options() { return "detect_leaks=0"; }

int main(int argc, char** argv) {
  freeflight::parallel::MpiSession mpi(argc, argv);
  freeflight::parallel::start_mpi();
  ::testing::InitGoogleTest(&argc, argv);
  // Only rank 0 reports, so two ranks do not interleave their output.
  if (freeflight::parallel::rank() != 0) {
    auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  return RUN_ALL_TESTS();
}
