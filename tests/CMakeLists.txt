# Unit tests, one executable per layer (tests/LAYER/*.cpp).
freeflight_tests(core)
freeflight_tests(parallel)
# The same reductions on two ranks must give the same, rank-order results.
add_test(NAME parallel.two_ranks COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe ${MPIEXEC_NUMPROC_FLAG} 2
                                         $<TARGET_FILE:test_parallel>)
set_tests_properties(parallel.two_ranks PROPERTIES LABELS "mpi"
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
# The multi-block flow step on 1, 2 and 3 ranks equals one rank stepping every block, bit for bit.
add_executable(test_flow_ranks parallel/main.cpp parallel/ranks/test_flow_ranks.cpp)
target_link_libraries(test_flow_ranks PRIVATE freeflight::flow freeflight::parallel GTest::gtest)
foreach(np 1 2 3)
  add_test(NAME parallel.flow_ranks_${np} COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe ${MPIEXEC_NUMPROC_FLAG} ${np}
                                                  $<TARGET_FILE:test_flow_ranks>)
  set_tests_properties(parallel.flow_ranks_${np} PROPERTIES LABELS "mpi" ENVIRONMENT
                       "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMP_NUM_THREADS=1")
endforeach()
# The overset fill's packed messages on 1 and 2 ranks equal one rank stepping both blocks, bit for bit.
add_executable(test_overset_fill_ranks parallel/main.cpp parallel/ranks/test_overset_fill_ranks.cpp)
target_link_libraries(test_overset_fill_ranks PRIVATE freeflight::flow freeflight::parallel GTest::gtest)
foreach(np 1 2)
  add_test(NAME parallel.overset_fill_ranks_${np} COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe ${MPIEXEC_NUMPROC_FLAG} ${np}
                                                          $<TARGET_FILE:test_overset_fill_ranks>)
  set_tests_properties(parallel.overset_fill_ranks_${np} PROPERTIES LABELS "mpi" ENVIRONMENT
                       "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMP_NUM_THREADS=1")
endforeach()
# The body loads reduced over 1, 2 and 3 ranks equal one rank's, bit for bit.
add_executable(test_body_loads_ranks parallel/main.cpp parallel/ranks/test_body_loads_ranks.cpp)
target_link_libraries(test_body_loads_ranks PRIVATE freeflight::coupling GTest::gtest)
foreach(np 1 2 3)
  add_test(NAME parallel.body_loads_ranks_${np} COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe ${MPIEXEC_NUMPROC_FLAG} ${np}
                                                        $<TARGET_FILE:test_body_loads_ranks>)
  set_tests_properties(parallel.body_loads_ranks_${np} PROPERTIES LABELS "mpi" ENVIRONMENT
                       "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMP_NUM_THREADS=1")
endforeach()
freeflight_tests(io)
freeflight_tests(grid)
freeflight_tests(motion)
freeflight_tests(flow)
freeflight_tests(overset)
freeflight_tests(coupling)
freeflight_tests(case)
# The wall surface .vtp read back by VTK's own reader (Debian's python3-vtk9, in /usr/bin); skipped when
# that Python has no VTK.
add_test(NAME coupling.surface_vtp_reader
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/coupling/check_surface_vtp.py $<TARGET_FILE:test_coupling>
                 ${CMAKE_CURRENT_BINARY_DIR}/surface_vtp_work)
set_tests_properties(coupling.surface_vtp_reader PROPERTIES LABELS unit SKIP_RETURN_CODE 77)
freeflight_tests(app)
# The regression tier: real runs against stored reference fields, within tolerances (regression/README.md).
add_subdirectory(regression)

# Each bad deck under tests/case/bad/ must be refused by `freeflight check` with its expected message.
file(GLOB bad_decks CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/case/bad/*.toml)
foreach(deck ${bad_decks})
  get_filename_component(stem ${deck} NAME_WE)
  add_test(NAME bad_deck.${stem}
           COMMAND ${CMAKE_COMMAND} -DFREEFLIGHT=$<TARGET_FILE:freeflight> -DDECK=${deck}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/case/check_bad_deck.cmake)
  set_tests_properties(bad_deck.${stem} PROPERTIES LABELS "cli")
endforeach()

# Command-line behaviour: exit codes, results-folder protection, MPI ranks.
add_test(NAME cli.behaviour
         COMMAND ${CMAKE_COMMAND} -DFREEFLIGHT=$<TARGET_FILE:freeflight> -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_work -DMPIEXEC=${MPIEXEC_EXECUTABLE}
                 -DRUN_DECK=${CMAKE_CURRENT_SOURCE_DIR}/app/data/tiny_flow.toml
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/app/cli_behaviour.cmake)
set_tests_properties(cli.behaviour PROPERTIES LABELS "cli")
# MPI starts only where it is needed: serial commands never call MPI_Init, flow runs and mpirun's ranks do.
add_test(NAME cli.mpi_start
         COMMAND ${CMAKE_COMMAND} -DFREEFLIGHT=$<TARGET_FILE:freeflight> -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DDATA=${CMAKE_CURRENT_SOURCE_DIR}/app/data -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_mpi_start_work
                 -DMPIEXEC=${MPIEXEC_EXECUTABLE} -P ${CMAKE_CURRENT_SOURCE_DIR}/app/cli_mpi_start.cmake)
set_tests_properties(cli.mpi_start PROPERTIES LABELS "cli;mpi")
# Results folders: --force removes only freeflight's files, bad input writes nothing, file system errors.
add_test(NAME cli.results_folder
         COMMAND ${CMAKE_COMMAND} -DFREEFLIGHT=$<TARGET_FILE:freeflight> -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_results_work -P ${CMAKE_CURRENT_SOURCE_DIR}/app/cli_results_folder.cmake)
set_tests_properties(cli.results_folder PROPERTIES LABELS "cli")
# `freeflight grid`: every deck's grids, quality and deck fragment, the overset assembly; exit codes 0 / 2 / 3, the folder rules.
add_test(NAME cli.grid
         COMMAND ${CMAKE_COMMAND} -DFREEFLIGHT=$<TARGET_FILE:freeflight> -DDATA=${CMAKE_CURRENT_SOURCE_DIR}/app/data
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_grid_work -DPYTHON=/usr/bin/python3 -P ${CMAKE_CURRENT_SOURCE_DIR}/app/cli_grid.cmake)
set_tests_properties(cli.grid PROPERTIES LABELS "cli")
# The plot script's convergence plot: the meaningful curves, each distinct (Debian's python3 has matplotlib).
add_test(NAME plot.convergence COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/app/test_plot_convergence.py
                                       ${PROJECT_SOURCE_DIR}/scripts/freeflight_plot.py)
set_tests_properties(plot.convergence PROPERTIES LABELS "cli")
# The forced-oscillation derivatives script on a loads history with a known answer.
add_test(NAME script.oscillation_derivatives COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/app/test_oscillation_script.py
                                                  ${PROJECT_SOURCE_DIR}/scripts/oscillation_derivatives.py)
set_tests_properties(script.oscillation_derivatives PROPERTIES LABELS "cli")

# Every example deck users are pointed at must stay valid.
file(GLOB example_decks CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*/*.toml)
foreach(deck ${example_decks})
  get_filename_component(stem ${deck} NAME_WE)
  get_filename_component(dir ${deck} DIRECTORY)
  add_test(NAME example.${stem} COMMAND $<TARGET_FILE:freeflight> check ${deck} WORKING_DIRECTORY ${dir})
  set_tests_properties(example.${stem} PROPERTIES LABELS "cli")
endforeach()

# The layer order of DESIGN.md in the code and in CMake, and a repository that stands alone (no path to
# the team's reading room). The second test proves the check can fail: a tree that breaks the rules.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME repo.layers COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check-layers
                                  ${PROJECT_SOURCE_DIR})
add_test(NAME repo.layers_catch COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check-layers
                                        ${CMAKE_CURRENT_SOURCE_DIR}/repo/bad_layers)
set_tests_properties(repo.layers_catch PROPERTIES PASS_REGULAR_EXPRESSION
                     "src/flow/flux.hpp:4: includes motion/body.hpp.*motion declares a dependency on grid")
set_tests_properties(repo.layers repo.layers_catch PROPERTIES LABELS "repo")

# Run robustness from the command line: restarts that must write nothing, a full disk, stop reasons.
add_test(NAME cli.run_safety
         COMMAND ${CMAKE_COMMAND} -DFREEFLIGHT=$<TARGET_FILE:freeflight> -DDATA=${CMAKE_CURRENT_SOURCE_DIR}/app/data
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/run_safety_work -P ${CMAKE_CURRENT_SOURCE_DIR}/app/run_safety.cmake)
set_tests_properties(cli.run_safety PROPERTIES LABELS "cli")

# Runs killed (SIGKILL) at random moments, and stopped by SIGINT / SIGTERM, restart to the same final
# answer bit for bit.
find_program(PYTHON3_EXECUTABLE python3)
if(PYTHON3_EXECUTABLE)
  add_test(NAME cli.kill_restart
           COMMAND ${PYTHON3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/app/kill_restart.py $<TARGET_FILE:freeflight>
                   ${CMAKE_CURRENT_SOURCE_DIR}/app/data ${CMAKE_CURRENT_BINARY_DIR}/kill_work)
  set_tests_properties(cli.kill_restart PROPERTIES LABELS "cli" TIMEOUT 180)
endif()

# `freeflight grid` on the CI-sized decks of generated stores (examples/mk84-grids, generic-store-grids).
add_test(NAME cli.store_grids
         COMMAND ${CMAKE_COMMAND} -DFREEFLIGHT=$<TARGET_FILE:freeflight> -DEXAMPLES=${PROJECT_SOURCE_DIR}/examples
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_store_grids_work -DPYTHON=/usr/bin/python3
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/app/cli_store_grids.cmake)
set_tests_properties(cli.store_grids PROPERTIES LABELS "cli")

# `freeflight plot` on free-flight results and `freeflight compare`: two synthetic results folders (CSV
# histories written by the test, a field snapshot by freeflight's own VTK writer), the pages, the Mach cut
# and the compare tables against their known answers, the folder rules and the exit codes.
add_executable(write_test_snapshot app/snapshot/write_test_snapshot.cpp)
target_link_libraries(write_test_snapshot PRIVATE freeflight::io)
add_test(NAME cli.free_flight_plots
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/app/test_free_flight_plots.py $<TARGET_FILE:freeflight>
                 $<TARGET_FILE:write_test_snapshot> ${PROJECT_SOURCE_DIR}/scripts ${CMAKE_CURRENT_BINARY_DIR}/free_flight_plots_work)
set_tests_properties(cli.free_flight_plots PROPERTIES LABELS "cli" TIMEOUT 300)
