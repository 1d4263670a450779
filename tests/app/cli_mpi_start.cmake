# MPI starts only where it is needed (src/parallel/mpi_env.hpp): `--version`, `check`, `grid`, a trajectory
# run and a flow run started without a launcher never call MPI_Init; every command that mpirun starts does.
# FREEFLIGHT_REPORT_MPI makes the program say at exit whether it started MPI. Then the same serial commands
# in an environment where MPI_Init cannot succeed (OpenMPI told to use a point-to-point layer that does not
# exist) must still work, and a command under mpirun must fail there: proof that the environment does stop
# MPI, so that the serial commands passing means they never started it.
# The report also says whether the process executed itself to make idle OpenMP threads sleep
# (src/app/passive_waiting.hpp): only a flow run and `grid` need it, a trajectory run and `check` do not.
# Called by CTest with FREEFLIGHT, SOURCE (the source tree), DATA (tests/app/data), WORK, MPIEXEC.

include(${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)

file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
file(COPY ${SOURCE}/examples/mk84-ballistic/mk84.toml ${SOURCE}/examples/mk84-ballistic/mk84_aero.csv
     ${DATA}/tiny_flow.toml DESTINATION ${WORK})
# A launcher's variables in the environment CTest was started from would change every answer below.
foreach(v OMPI_COMM_WORLD_SIZE PMIX_RANK PMI_RANK PMI_SIZE PMI_FD MPI_LOCALNRANKS MV2_COMM_WORLD_RANK
          PALS_RANKID ALPS_APP_PE SLURM_STEP_ID)
  unset(ENV{${v}})
endforeach()
set(ENV{FREEFLIGHT_REPORT_MPI} 1)
unset(ENV{OMP_WAIT_POLICY})

function(expect_mpi started)
  if(started)
    expect_contains("${last_err}" "freeflight: MPI started")
  else()
    expect_contains("${last_err}" "freeflight: MPI not started")
  endif()
endfunction()

function(expect_wait_policy policy)
  expect_contains("${last_err}" "OMP_WAIT_POLICY ${policy}")
endfunction()

expect_run(0 ${FREEFLIGHT} --version)
expect_mpi(FALSE)
expect_run(0 ${FREEFLIGHT} --help)
expect_mpi(FALSE)
expect_run(0 ${FREEFLIGHT} check mk84.toml)
expect_mpi(FALSE)
expect_wait_policy(unset)
expect_run(2 ${FREEFLIGHT} check nowhere.toml)
expect_mpi(FALSE)
expect_run(0 ${FREEFLIGHT} run mk84.toml --output trajectory)
expect_mpi(FALSE)
expect_wait_policy(unset)
expect_contains("${last_out}" "memory: peak resident")
expect_run(0 ${FREEFLIGHT} grid tiny_flow.toml --output grid)
expect_mpi(FALSE)
expect_wait_policy(passive)
expect_run(0 ${FREEFLIGHT} run tiny_flow.toml --output flow)
expect_mpi(FALSE)
expect_wait_policy(passive)
# A flow run's log ends with its memory: peak RSS and bytes per interior cell.
file(READ ${WORK}/flow/run.log log)
if(NOT log MATCHES "memory: peak resident [0-9.]+ MiB, [0-9,]+ B per interior cell \\([0-9,]+ cells\\)")
  message(FATAL_ERROR "no memory line with bytes per cell in the flow run's log:\n${log}")
endif()

if(MPIEXEC)
  set(ENV{OMPI_ALLOW_RUN_AS_ROOT} 1)
  set(ENV{OMPI_ALLOW_RUN_AS_ROOT_CONFIRM} 1)
  expect_run(0 ${MPIEXEC} -np 1 ${FREEFLIGHT} check mk84.toml)
  expect_mpi(TRUE)
  expect_run(0 ${MPIEXEC} -np 1 ${FREEFLIGHT} run mk84.toml --output trajectory-one-rank)
  expect_mpi(TRUE)
  expect_wait_policy(passive)
  expect_run(0 ${MPIEXEC} --oversubscribe -np 2 ${FREEFLIGHT} run tiny_flow.toml --output flow-two-ranks)
  file(READ ${WORK}/flow-two-ranks/run.log log)
  if(NOT log MATCHES "on rank 0 \\([0-9,]+ B per interior cell of its [0-9,]+\\), [0-9.]+ MiB on rank 1")
    message(FATAL_ERROR "no memory line per rank in the 2-rank flow run's log:\n${log}")
  endif()
endif()

# OpenMPI's MPI_Init aborts when no point-to-point layer can be opened.
set(ENV{OMPI_MCA_pml} no_such_pml)
expect_run(0 ${FREEFLIGHT} --version)
expect_run(0 ${FREEFLIGHT} check mk84.toml)
expect_run(0 ${FREEFLIGHT} run mk84.toml --output trajectory-no-mpi)
expect_run(0 ${FREEFLIGHT} run tiny_flow.toml --output flow-no-mpi)
if(MPIEXEC)
  execute_process(COMMAND ${MPIEXEC} -np 1 ${FREEFLIGHT} check mk84.toml WORKING_DIRECTORY ${WORK}
                  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
  if(rc EQUAL 0)
    message(FATAL_ERROR "a command under mpirun worked with OMPI_MCA_pml=no_such_pml: the environment does "
                        "not stop MPI, so the serial commands above prove nothing")
  endif()
else()
  message(WARNING "no mpiexec: the serial commands' passing under OMPI_MCA_pml=no_such_pml is not proof")
endif()
