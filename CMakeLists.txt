cmake_minimum_required(VERSION 3.25)
project(freeflight VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(FREEFLIGHT_BUILD_TESTS "Build the GoogleTest suites" ON)
option(FREEFLIGHT_BUILD_BENCH "Build the Google Benchmark kernels" ON)
option(FREEFLIGHT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FREEFLIGHT_FUZZ "Build the libFuzzer targets of fuzz/ (clang; the fuzz preset)" OFF)

# MPI is always linked: a serial run is one rank. OpenMP threads work inside a rank.
find_package(MPI REQUIRED COMPONENTS CXX)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(fmt REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
# CGNS grids in, CGNS solutions out (cmake/FindCGNS.cmake).
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
find_package(CGNS REQUIRED)

include(cmake/freeflight_targets.cmake)

add_subdirectory(src)

if(FREEFLIGHT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
  add_subdirectory(verification)
endif()

# The reader fuzz targets: libFuzzer binaries in the fuzz preset, their short replays as tests otherwise.
if(FREEFLIGHT_FUZZ OR FREEFLIGHT_BUILD_TESTS)
  add_subdirectory(fuzz)
endif()

if(FREEFLIGHT_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
