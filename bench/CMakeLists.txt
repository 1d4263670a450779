# Google Benchmark programs: each folder with a CMakeLists.txt adds its bench_* executables.
file(GLOB bench_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${bench_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
# Donor search of the overset assembly (issue 9 "Performance": stencil walks <= 0.3 us per receiver).
add_executable(bench_donor_search bench_donor_search.cpp)
target_link_libraries(bench_donor_search PRIVATE freeflight::overset benchmark::benchmark benchmark::benchmark_main)
