# cmake -DEXE=verify_mpi -DMPIEXEC=mpiexec -DNP_FLAG=-np -DOUT=folder -P run_mpi_comparison.cmake
#
# 1. verify_mpi on 1 rank (all but the restart tests), 2. on 2 ranks (everything, the restarts continuing
# the 1-rank checkpoints), 3. on 1 rank the restart tests (continuing the 2-rank checkpoints), 4. on 3 ranks
# (oversubscribed) everything, the restarts continuing the 2-rank checkpoints; then every file
# of each 1-rank folder must equal its 2-rank twin byte for byte, and both restarts the straight run.
# Bit for bit, not a tolerance: per-block residual sums are added in block order whoever owns the block,
# and no other arithmetic depends on the rank count.

file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
set(ENV{FF_MPI_OUT} ${OUT})

function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  message(STATUS "${what}: ok")
endfunction()

run_step("1 rank" ${EXE} --gtest_filter=-MpiFlowRestart.*)
run_step("2 ranks" ${MPIEXEC} --oversubscribe ${NP_FLAG} 2 ${EXE})
run_step("1 rank, restart of the 2-rank checkpoint" ${EXE} --gtest_filter=MpiFlowRestart.*)
run_step("3 ranks (oversubscribed), restarts of the 2-rank checkpoints" ${MPIEXEC} --oversubscribe ${NP_FLAG} 3 ${EXE})

function(compare_folders a b)
  file(GLOB_RECURSE fa RELATIVE ${OUT}/${a} ${OUT}/${a}/*)
  file(GLOB_RECURSE fb RELATIVE ${OUT}/${b} ${OUT}/${b}/*)
  list(SORT fa)
  list(SORT fb)
  if(NOT fa STREQUAL fb)
    message(FATAL_ERROR "${a} and ${b} hold different files:\n${fa}\n${fb}")
  endif()
  list(LENGTH fa n)
  if(n EQUAL 0)
    message(FATAL_ERROR "${a} is empty")
  endif()
  foreach(f ${fa})
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}/${a}/${f} ${OUT}/${b}/${f}
                    RESULT_VARIABLE differ)
    if(differ)
      message(FATAL_ERROR "${a}/${f} and ${b}/${f} differ")
    endif()
  endforeach()
  message(STATUS "${a} = ${b}: ${n} files equal byte for byte")
endfunction()

compare_folders(flow_np1 flow_np2)
compare_folders(half_np1 half_np2)
compare_folders(flow_np1 restart_np2)
compare_folders(flow_np1 restart_np1)
compare_folders(fail_np1 fail_np2)
compare_folders(cfl_redo_np1 cfl_redo_np2)
compare_folders(cfl_redo_reuse_np1 cfl_redo_reuse_np2)
compare_folders(flow_reuse_np1 flow_reuse_np2)
compare_folders(trajectory_np1 trajectory_np2)
foreach(name flow fail cfl_redo cfl_redo_reuse flow_reuse trajectory split cylinder overset free_flight)
  compare_folders(${name}_np1 ${name}_np3)
endforeach()
compare_folders(free_flight_np1 free_flight_np2)
compare_folders(split_np1 split_np2)
compare_folders(cylinder_np1 cylinder_np2)
compare_folders(overset_np1 overset_np2)
compare_folders(split_np1 split_restart_np1)
compare_folders(split_np1 split_restart_np2)
compare_folders(split_np1 split_restart_np3)
compare_folders(flow_np1 restart_np3)
compare_folders(trajectory_fail_np1 trajectory_fail_np2)
