# Verification cases: each folder with a CMakeLists.txt adds its CTest tests, labelled "verification"
# (fast, run by make test) or "slow" (run by make verify only).
file(GLOB case_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${case_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
