# Coupled free flight (issue 11): decks of this folder and of examples/ run by freeflight, their CSVs
# checked by Python scripts (/usr/bin/python3 with numpy; ffcheck.py). CI (label verification): pinned vs
# translating with the symmetry of a body of revolution, and the momentum bookkeeping against the
# trajectory mode. make verify (label slow): the mirror image, a kill and restart, and the full
# pinned-vs-translating comparisons of the examples against the thesis's Tables 9-14 and 17-19.
# docs/verification-free-flight.md has the figures.
set(FREEFLIGHT_FF_PYTHON /usr/bin/python3)
set(ff_dir ${CMAKE_CURRENT_SOURCE_DIR})

function(free_flight_test name script label timeout)
  add_test(NAME verification.free_flight.${name}
           COMMAND ${FREEFLIGHT_FF_PYTHON} ${ff_dir}/${script} $<TARGET_FILE:freeflight>
                   ${CMAKE_CURRENT_BINARY_DIR}/${name} ${ARGN})
  set_tests_properties(verification.free_flight.${name} PROPERTIES LABELS ${label} TIMEOUT ${timeout}
                       ENVIRONMENT OMP_NUM_THREADS=1)
endfunction()

free_flight_test(pinned_translating check_pinned_translating.py verification 600)
free_flight_test(momentum check_momentum.py verification 300)
free_flight_test(mirror check_mirror.py slow 1200)
free_flight_test(restart check_restart.py slow 1200)
# The examples (coarse grids, 1.4-2.3 s of flight, a converged captive phase): hours each on two cores.
free_flight_test(mk84_m06 check_examples.py slow 43200 mk84-m06)
free_flight_test(mk84_m09 check_examples.py slow 43200 mk84-m09)
free_flight_test(generic_store_fins check_examples.py slow 43200 generic-store)
# The extended flights of examples/mk84-extended: 135 s from sea level on the refined fins, killed once and
# continued (about 1.5 h on one core; it flies the 135 s but holds about 3 deg of incidence to the end, so
# its stability and heading checks fail until that is understood: docs/verification-free-flight.md), and
# 20 s from 20,000 ft on the ci fins in the 1976 and the constant atmosphere (about 40 min on one core).
free_flight_test(mk84_extended check_extended.py slow 21600 mk84-extended)
free_flight_test(mk84_20kft check_extended.py slow 14400 mk84-20kft)
