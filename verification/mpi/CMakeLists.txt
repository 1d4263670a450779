# Flow and trajectory runs on 1 and on 2 ranks must write the same files, byte for byte (DESIGN.md
# "Parallelism"): residual histories, fields (.vts, Plot3D), probes, checkpoints, telemetry, and the
# message of a failed run. run_mpi_comparison.cmake runs verify_mpi on 1 rank, on 2 ranks, then on 1
# rank again (to continue the 2-rank checkpoint), and compares the output folders (an overset case among
# them: donors and receivers on different ranks).
# The MPI-aware GoogleTest main of tests/parallel (MPI around the tests, rank 0 reports).
add_executable(verify_mpi ${PROJECT_SOURCE_DIR}/tests/parallel/main.cpp mpi_runs.cpp)
target_link_libraries(verify_mpi PRIVATE freeflight::coupling GTest::gtest)

add_test(NAME verification.mpi.one_and_two_ranks
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:verify_mpi> -DMPIEXEC=${MPIEXEC_EXECUTABLE}
                 -DNP_FLAG=${MPIEXEC_NUMPROC_FLAG} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/runs
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_mpi_comparison.cmake)
set_tests_properties(verification.mpi.one_and_two_ranks PROPERTIES
                     LABELS "mpi;verification" TIMEOUT 400
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMP_NUM_THREADS=1")
