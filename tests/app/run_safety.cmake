# Run robustness at the command line (issue 7): a restart with a checkpoint of the wrong kind exits 2 and
# writes nothing; a restart of a finished run does nothing; a full disk exits 3 naming the reason and the
# checkpoint still good; every run's last line says how it stopped, and the run log holds it.
# Called by CTest with FREEFLIGHT, DATA (tests/app/data) and WORK (a scratch folder).

include(${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)

file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
file(COPY ${DATA}/tiny_flow.toml ${DATA}/kill_trajectory.toml ${DATA}/kill_aero.csv DESTINATION ${WORK})

# A short trajectory (0.05 s) and the tiny flow case.
file(READ ${WORK}/kill_trajectory.toml traj)
string(REPLACE "end_time = \"1 s\"" "end_time = \"0.05 s\"" short "${traj}")
file(WRITE ${WORK}/short.toml "${short}")
expect_run(0 ${FREEFLIGHT} run short.toml)
expect_contains("${last_out}" "stopped at the end time: t = 0.05 s (step 1000); results in")
file(READ ${WORK}/short-results/run.log log)
expect_contains("${log}" "stopped at the end time")
expect_contains("${log}" "exit status 0 (success)")
expect_run(0 ${FREEFLIGHT} run tiny_flow.toml)
expect_contains("${last_out}" "finished 5 steps")

# A residual target the run misses is said in its last line and in the run log.
file(READ ${WORK}/tiny_flow.toml tiny)
string(REPLACE "steps = 5" "steps = 3\nresidual_orders = 12" missed "${tiny}")
file(WRITE ${WORK}/missed.toml "${missed}")
expect_run(0 ${FREEFLIGHT} run missed.toml)
expect_contains("${last_out}" "residual target missed: the residual dropped")
expect_contains("${last_out}" "of 12 orders in the 3 steps allowed; results in")
file(READ ${WORK}/missed-results/run.log log)
expect_contains("${log}" "residual target missed")
expect_contains("${log}" "phases (wall s)")

# A flow checkpoint given to a trajectory deck: exit 2, and no folder is made.
expect_run(2 ${FREEFLIGHT} run short.toml --restart tiny_flow-results/flow.checkpoint --output fresh)
expect_contains("${last_err}" "is a flow checkpoint, this case is a trajectory case")
if(EXISTS ${WORK}/fresh)
  message(FATAL_ERROR "a refused restart left a folder")
endif()

# A restart of a finished run does nothing and says so.
file(READ ${WORK}/short-results/telemetry_store.csv before)
expect_run(0 ${FREEFLIGHT} run short.toml --restart short-results/checkpoint.bin)
expect_contains("${last_out}" "already finished")
file(READ ${WORK}/short-results/telemetry_store.csv after)
if(NOT before STREQUAL after)
  message(FATAL_ERROR "a restart of a finished run changed its telemetry")
endif()

# A full disk: the next checkpoint's temporary file is /dev/full. Exit 3, the system's reason, and the
# checkpoint of step 1000 stays good: without /dev/full the same restart then finishes.
if(EXISTS /dev/full)
  string(REPLACE "end_time = \"1 s\"" "end_time = \"0.3 s\"" longer "${traj}")
  file(WRITE ${WORK}/short.toml "${longer}")
  file(CREATE_LINK /dev/full ${WORK}/short-results/checkpoint.bin.tmp SYMBOLIC)
  expect_run(3 ${FREEFLIGHT} run short.toml --restart short-results/checkpoint.bin)
  expect_contains("${last_err}" "No space left on device")
  expect_contains("${last_err}" "the checkpoint of step 1000 in short-results/checkpoint.bin is still good")
  file(READ ${WORK}/short-results/run.log log)
  expect_contains("${log}" "exit status 3 (run failed)")
  file(REMOVE ${WORK}/short-results/checkpoint.bin.tmp)
  expect_run(0 ${FREEFLIGHT} run short.toml --restart short-results/checkpoint.bin)
  expect_contains("${last_out}" "stopped at the end time: t = 0.3 s (step 6000)")
endif()
