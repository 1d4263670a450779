# The flow run's Plot3D output read back by VTK's own reader (issue 7): make verify only ("slow"); skipped
# when the Python that has VTK (Debian's python3-vtk9, in /usr/bin) is missing.
find_program(FREEFLIGHT_VTK_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT FREEFLIGHT_VTK_PYTHON)
  set(FREEFLIGHT_VTK_PYTHON python3)
endif()
add_test(NAME verification.plot3d_vtk.reader
         COMMAND ${FREEFLIGHT_VTK_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_vtk_reader.py $<TARGET_FILE:freeflight>
                 ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(verification.plot3d_vtk.reader PROPERTIES LABELS slow SKIP_RETURN_CODE 77
                     ENVIRONMENT OMP_NUM_THREADS=1)
