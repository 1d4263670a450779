# `freeflight grid`: the overset assembly without a solve. Exit codes (0 assembled, 2 bad input or no
# [overset], 3 more orphans than max_orphans, files still written), the files, the results-folder rules.
# Called by CTest with FREEFLIGHT, DATA (tests/app/data) and WORK (a scratch folder).

include(${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
set(FAIL_ON_INTERNAL_ERROR ON)

file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
foreach(deck overset_grid.toml overset_grid_orphans.toml not_overset.toml overset_cylinder_grid.toml
             overset_cylinder_moved.toml overset_cylinder_pose.csv)
  file(COPY ${DATA}/${deck} DESTINATION ${WORK})
endforeach()

expect_run(0 ${FREEFLIGHT} grid --help)
expect_contains("${last_out}" "--output")

# A deck without [overset] is refused and nothing is written.
expect_run(2 ${FREEFLIGHT} grid not_overset.toml)
expect_contains("${last_err}" "not overset")
expect_missing(not_overset-results "by a refused deck")

# The assembly: every grid's .vts, the .vtm and the orphans table, and a summary per grid.
expect_run(0 ${FREEFLIGHT} grid overset_grid.toml)
expect_contains("${last_out}" "background")
expect_contains("${last_out}" "receivers")
expect_contains("${last_out}" "hole cut")
# The finer inner box wins the overlap: 8 background cells (2 x 2 x 2) under its deep field receive.
if(NOT "${last_out}" MATCHES "background +128 +0 +8 +0")
  message(FATAL_ERROR "expected 128 cells, 0 holes, 8 receivers, 0 orphans for the background in:\n${last_out}")
endif()
expect_exists(overset_grid-results/assembly.vtm "the multiblock file")
expect_exists(overset_grid-results/assembly/assembly_0.vts "the background grid")
expect_exists(overset_grid-results/assembly/assembly_1.vts "the inner grid")
expect_exists(overset_grid-results/assembly_orphans.csv "the orphans table")
file(STRINGS ${WORK}/overset_grid-results/assembly_orphans.csv rows)
list(LENGTH rows n)
if(NOT n EQUAL 1)
  message(FATAL_ERROR "a case without orphans lists ${n} lines (expected only the header)")
endif()

# As for run: a second assembly refuses the folder without --force, and takes it with --force.
expect_run(2 ${FREEFLIGHT} grid overset_grid.toml)
expect_run(0 ${FREEFLIGHT} grid overset_grid.toml --force)
# --output puts the results elsewhere.
expect_run(0 ${FREEFLIGHT} grid overset_grid.toml --output elsewhere)
expect_exists(elsewhere/assembly.vtm "the multiblock file under --output")

# Orphans beyond max_orphans: exit 3, with the files written so that the user can look.
expect_run(3 ${FREEFLIGHT} grid overset_grid_orphans.toml)
expect_contains("${last_err}" "orphan")
expect_exists(overset_grid_orphans-results/assembly.vtm "the multiblock file of a case with orphans")
file(STRINGS ${WORK}/overset_grid_orphans-results/assembly_orphans.csv rows)
list(LENGTH rows n)
if(n LESS 2)
  message(FATAL_ERROR "the orphans table of a case with orphans lists none")
endif()

# A wall cuts holes: the background cells inside the cylinder are blanked, and every receiver has a donor.
expect_run(0 ${FREEFLIGHT} grid overset_cylinder_grid.toml)
if(NOT "${last_out}" MATCHES "background +1024 +[1-9][0-9]* +[1-9][0-9]* +0")
  message(FATAL_ERROR "expected holes and receivers, no orphans, in the background:\n${last_out}")
endif()

# The grids at their poses at t = 0: a body's pose table places the O-grid, and the holes follow it.
expect_run(0 ${FREEFLIGHT} grid overset_cylinder_moved.toml)
expect_run(0 ${PYTHON} ${CMAKE_CURRENT_LIST_DIR}/check_grid_pose.py overset_cylinder_moved-results)

# A run of the case with orphans stops before its first step: exit 3, the message names the first
# orphan and the checkpoint kept, orphans.csv locates every orphan.
expect_run(3 ${FREEFLIGHT} run overset_grid_orphans.toml --output orphan_run)
expect_contains("${last_err}" "orphan(s), more than [overset] max_orphans = 0")
expect_contains("${last_err}" "checkpoint")
expect_exists(orphan_run/flow.checkpoint "the checkpoint of a run stopped by orphans")
expect_exists(orphan_run/orphans.csv "the orphan history")
file(STRINGS ${WORK}/orphan_run/orphans.csv rows)
list(LENGTH rows n)
if(n LESS 2)
  message(FATAL_ERROR "the orphan history of a run stopped by orphans lists none")
endif()
