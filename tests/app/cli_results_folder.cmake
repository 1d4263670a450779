# What `freeflight run` does to folders and files (DESIGN.md "Users' data"): --force removes only what
# freeflight wrote, bad input writes nothing, file system errors get a plain message. Called by CTest with
# FREEFLIGHT (the program), SOURCE (source tree), WORK (a scratch folder).

set(FAIL_ON_INTERNAL_ERROR ON)  # every failure here must get a plain message
include(${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)

# Every file in results folder `dir` must be listed in its marker (a writer that does not record its
# files would leave them behind on --force, or delete them when freeflight did not write them).
function(expect_all_recorded dir)
  file(STRINGS ${WORK}/${dir}/freeflight-run.txt lines)
  file(GLOB_RECURSE files RELATIVE ${WORK}/${dir} ${WORK}/${dir}/*)
  foreach(f ${files})
    if(f STREQUAL "freeflight-run.txt")
      continue()
    endif()
    list(FIND lines "file ${f}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "${dir}/${f} is not recorded in ${dir}/freeflight-run.txt:\n${lines}")
    endif()
  endforeach()
endfunction()

# An immutable flag survives a failed test; clear it first, or the folder cannot be removed.
if(EXISTS ${WORK})
  execute_process(COMMAND chattr -R -i ${WORK} OUTPUT_QUIET ERROR_QUIET)
endif()
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

# A flow deck that writes every kind of flow output (fields twice, a probe, periodic checkpoints) on a
# rotating grid (whose geometry changes between snapshots).
file(READ ${SOURCE}/tests/app/data/tiny_flow.toml tiny)
string(REPLACE "steps = 5" "steps = 4" tiny "${tiny}")
file(WRITE ${WORK}/flow.toml "${tiny}
[output]
every = 2
checkpoint_every = 1
  [[output.probe]]
  name = \"line\"
  start = [0.1, 0.5, 0.5]
  end = [0.9, 0.5, 0.5]
  count = 5
[block.motion]
rate = 0.1
axis = [0, 0, 1]
point = [0.5, 0.5, 0.5]
")
# A short trajectory (the example's store, 0.05 s).
file(READ ${SOURCE}/examples/mk84-ballistic/mk84.toml mk84)
string(REGEX REPLACE "end_time = [^\n]*" "end_time = \"0.05 s\"" mk84 "${mk84}")
string(REGEX REPLACE "checkpoint_every = [^\n]*" "checkpoint_every = 10" mk84 "${mk84}")
file(WRITE ${WORK}/fly.toml "${mk84}")
file(COPY ${SOURCE}/examples/mk84-ballistic/mk84_aero.csv DESTINATION ${WORK})

# ---- The marker lists every file a run wrote; the run log holds the console and the exit status ----
expect_run(0 ${FREEFLIGHT} run flow.toml)
file(STRINGS ${WORK}/flow-results/freeflight-run.txt marker LIMIT_COUNT 1)
if(NOT marker STREQUAL "freeflight results folder, marker format 2")
  message(FATAL_ERROR "the marker does not start with its signature: ${marker}")
endif()
expect_all_recorded(flow-results)
file(READ ${WORK}/flow-results/run.log log)
string(REGEX REPLACE "\n$" "" shown "${last_out}")
expect_contains("${log}" "${shown}")  # every console line, in order
expect_contains("${log}" "step 4/4")
expect_contains("${log}" "phases (wall s)")
expect_contains("${log}" "results in")
expect_contains("${log}" "exit status 0 (success)")
expect_run(0 ${FREEFLIGHT} --quiet run fly.toml)
if(NOT "${last_out}" STREQUAL "")
  message(FATAL_ERROR "--quiet printed: ${last_out}")
endif()
file(READ ${WORK}/fly-results/run.log log)  # --quiet silences the console, not the log
expect_contains("${log}" "step 50/50")
expect_contains("${log}" "exit status 0 (success)")
expect_all_recorded(fly-results)
expect_run(0 ${FREEFLIGHT} plot fly-results --quiet)
expect_all_recorded(fly-results)  # the plots too

# A run that fails: its log holds the last progress, the failure and the exit status.
string(REGEX REPLACE "stop_at_ground = [^\n]*" "stop_at_ground = false" falls "${mk84}")
string(REGEX REPLACE "end_time = [^\n]*" "end_time = \"120 s\"" falls "${falls}")
file(WRITE ${WORK}/falls.toml "${falls}")  # falls out of the atmosphere model, 11 km below
expect_run(3 ${FREEFLIGHT} --quiet run falls.toml)
file(READ ${WORK}/falls-results/run.log log)
expect_contains("${log}" "run failed: ")
expect_contains("${log}" "exit status 3 (run failed)")
string(FIND "${log}" "\nstep " at_step REVERSE)  # a progress line (the failure names a step too)
string(FIND "${log}" "run failed: " at_failure)
if(at_step GREATER at_failure)
  message(FATAL_ERROR "the run log does not show the last step before the failure:\n${log}")
endif()

# The trajectory progress shows the flight's Mach number from the first step on (not 0.000 between
# telemetry rows).
execute_process(COMMAND ${FREEFLIGHT} run fly.toml --output fly-mach WORKING_DIRECTORY ${WORK}
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
expect_contains("${out}" "step 1/50")
if("${out}" MATCHES "Mach 0\\.000")
  message(FATAL_ERROR "the progress line shows Mach 0.000:\n${out}")
endif()

# ---- --force: files a user added stay, and the run says so ----
file(WRITE ${WORK}/flow-results/my-notes.txt "keep me")
file(MAKE_DIRECTORY ${WORK}/flow-results/mine)
file(WRITE ${WORK}/flow-results/mine/sketch.txt "keep me too")
file(WRITE ${WORK}/flow-results/flow_000002/extra.txt "inside a folder freeflight made")
expect_run(0 ${FREEFLIGHT} run flow.toml --force)
expect_exists(flow-results/my-notes.txt "--force deleted a file the user added")
expect_exists(flow-results/mine/sketch.txt "--force deleted a folder the user added")
expect_exists(flow-results/flow_000002/extra.txt "--force deleted a user file inside a folder freeflight made")
expect_contains("${last_out}" "kept 3 file(s) that freeflight did not write")
expect_contains("${last_out}" "my-notes.txt")
expect_exists(flow-results/residuals.csv "the run after --force")
# What --force removed is what the earlier run wrote: a file of the earlier run that this run does not
# write again is gone.
file(WRITE ${WORK}/flow2.toml "${tiny}")
expect_run(0 ${FREEFLIGHT} run flow2.toml --output flow-results --force)
expect_missing(flow-results/line_000002.csv "--force left a file the earlier run wrote")
expect_missing(flow-results/flow_000002/flow_000002_0.vts "--force left a file the earlier run wrote")
expect_exists(flow-results/flow_000002/extra.txt "--force deleted a user file")
expect_exists(flow-results/my-notes.txt "--force deleted a user file")

# ---- --force refuses when the deck (or an include) lies inside the folder ----
file(MAKE_DIRECTORY ${WORK}/inside)
file(WRITE ${WORK}/inside/flow.toml "${tiny}")
expect_run(0 ${FREEFLIGHT} run inside/flow.toml --output inside/results)
file(RENAME ${WORK}/inside/flow.toml ${WORK}/inside/results/case.toml)  # the deck now lives there
expect_run(2 ${FREEFLIGHT} run inside/results/case.toml --output inside/results --force)
expect_contains("${last_err}" "lies inside the results folder")
expect_exists(inside/results/case.toml "--force deleted the deck")
expect_exists(inside/results/residuals.csv "a refused --force deleted results")
file(WRITE ${WORK}/inside/results/part.toml "# an include\n")
file(WRITE ${WORK}/inside/main.toml "include = \"results/part.toml\"\n${tiny}")
expect_run(2 ${FREEFLIGHT} run inside/main.toml --output inside/results --force)
expect_contains("${last_err}" "part.toml: an input of this run lies inside")
expect_exists(inside/results/part.toml "--force deleted an include")

# ---- --force never clears a folder that merely holds a file named freeflight-run.txt ----
file(MAKE_DIRECTORY ${WORK}/stray)
file(WRITE ${WORK}/stray/freeflight-run.txt "my own notes about freeflight runs\n")
file(WRITE ${WORK}/stray/data.csv "1,2,3\n")
expect_run(2 ${FREEFLIGHT} run flow.toml --output stray --force)
expect_contains("${last_err}" "has no freeflight marker")
expect_exists(stray/data.csv "--force cleared a folder freeflight did not make")
expect_exists(stray/freeflight-run.txt "--force cleared a folder freeflight did not make")

# A results folder of an earlier version (its marker lists no files) is neither cleared nor continued.
file(MAKE_DIRECTORY ${WORK}/old-version)
file(WRITE ${WORK}/old-version/freeflight-run.txt "run of /somewhere/flow.toml at Wed Dec  2 10:00:00 2026\n")
file(WRITE ${WORK}/old-version/residuals.csv "step\n")
expect_run(2 ${FREEFLIGHT} run flow.toml --output old-version --force)
expect_contains("${last_err}" "earlier freeflight version")
expect_exists(old-version/residuals.csv "--force cleared a folder of an earlier version")

# ---- Bad input writes nothing: the grid and the checkpoint are checked before any folder is touched ----
file(READ ${SOURCE}/examples/ramp/ramp.toml ramp)
string(REPLACE "height = 1.0" "height = 0.3" ramp "${ramp}")  # the ramp rises above the top
file(WRITE ${WORK}/ramp.toml "${ramp}")
expect_run(2 ${FREEFLIGHT} check ramp.toml)
expect_run(2 ${FREEFLIGHT} run ramp.toml --output flow-results --force)
expect_exists(flow-results/residuals.csv "a generator error cleared the results first")
expect_exists(flow-results/my-notes.txt "a generator error touched the folder")
expect_run(2 ${FREEFLIGHT} run ramp.toml)
expect_missing(ramp-results "a generator error left a results folder")
# A checkpoint of the wrong kind: a trajectory checkpoint given to a flow case, and the reverse.
expect_run(2 ${FREEFLIGHT} run flow.toml --restart fly-results/checkpoint.bin --output wrong-kind)
expect_contains("${last_err}" "is a trajectory checkpoint, this case is a flow case")
expect_missing(wrong-kind "a refused restart left a folder")
expect_run(2 ${FREEFLIGHT} run fly.toml --restart flow-results/flow.checkpoint --output wrong-kind)
expect_missing(wrong-kind "a refused restart left a folder")
file(SIZE ${WORK}/fly-results/freeflight-run.txt marker_size)
file(SIZE ${WORK}/fly-results/run.log log_size)
expect_run(2 ${FREEFLIGHT} run fly.toml --restart flow-results/flow.checkpoint --output fly-results)
file(SIZE ${WORK}/fly-results/freeflight-run.txt marker_size_after)
file(SIZE ${WORK}/fly-results/run.log log_size_after)
if(NOT marker_size EQUAL marker_size_after OR NOT log_size EQUAL log_size_after)
  message(FATAL_ERROR "a refused restart wrote into the folder it would continue")
endif()
# A folder where a checkpoint file is expected.
expect_run(2 ${FREEFLIGHT} run flow.toml --restart flow-results --output wrong-kind)
expect_contains("${last_err}" "is a folder, expected a checkpoint file")
expect_missing(wrong-kind "a refused restart left a folder")
# A good restart continues in its folder: the marker and the log go on. (The run had finished, and a
# restart of a finished run does nothing: it continues to a later end time, a change a restart allows.)
string(REGEX REPLACE "end_time = [^\n]*" "end_time = \"0.08 s\"" longer "${mk84}")
file(WRITE ${WORK}/fly-longer.toml "${longer}")
expect_run(0 ${FREEFLIGHT} run fly-longer.toml --restart fly-results/checkpoint.bin --output fly-results)
file(READ ${WORK}/fly-results/run.log log)
expect_contains("${log}" "---- restart at")
string(REGEX MATCHALL "exit status 0" exits "${log}")
list(LENGTH exits n)
if(NOT n EQUAL 2)
  message(FATAL_ERROR "the run log of a restarted run holds ${n} exit lines, expected 2:\n${log}")
endif()
expect_all_recorded(fly-results)

# ---- File system errors: a plain message, exit 2 or 3, never "internal error" ----
# A file where a folder is expected (the results folder under a file).
file(WRITE ${WORK}/plain-file "")
expect_run(2 ${FREEFLIGHT} run flow.toml --output plain-file/results)
expect_contains("${last_err}" "plain-file is a file, not a folder")
# A folder nobody may create anything in, whoever asks (sysfs refuses even root).
if(IS_DIRECTORY /sys/kernel)
  expect_run(2 ${FREEFLIGHT} run flow.toml --output /sys/kernel/freeflight-results)
  expect_contains("${last_err}" "cannot make the results folder")
endif()
# Read-only folders: chattr +i stops root too; skipped where the file system has no such flag.
file(MAKE_DIRECTORY ${WORK}/read-only)
execute_process(COMMAND chattr +i ${WORK}/read-only RESULT_VARIABLE chattr_rc OUTPUT_QUIET ERROR_QUIET)
if(chattr_rc EQUAL 0)
  # An empty folder that takes no file.
  expect_run(3 ${FREEFLIGHT} run flow.toml --output read-only)
  expect_contains("${last_err}" "read-only/freeflight-run.txt: cannot open it for writing: Operation not permitted")
  execute_process(COMMAND chattr -i ${WORK}/read-only)
  # Results that --force may not remove: the folder, then one file.
  execute_process(COMMAND chattr +i ${WORK}/fly-results)
  expect_run(3 ${FREEFLIGHT} run fly.toml --force)
  expect_contains("${last_err}" "--force cannot remove it: Operation not permitted")
  execute_process(COMMAND chattr -i ${WORK}/fly-results)
  execute_process(COMMAND chattr +i ${WORK}/fly-results/telemetry_mk84.csv)
  expect_run(3 ${FREEFLIGHT} run fly.toml --force)
  expect_contains("${last_err}" "telemetry_mk84.csv: --force cannot remove it: Operation not permitted")
  execute_process(COMMAND chattr -i ${WORK}/fly-results/telemetry_mk84.csv)
else()
  message(STATUS "chattr +i is not available here: the read-only folder cases are skipped")
endif()
