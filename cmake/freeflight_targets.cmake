# Helpers that give every layer the same warnings, sanitizers and layout.

add_library(freeflight_options INTERFACE)
target_compile_options(freeflight_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
# The instruction set every layer may use. `native`, the default, is the build machine's own: on this
# project's machines AVX-512 gives the SIMD lanes of the flow kernels 8 doubles against SSE2's 2, and a
# sub-iteration 0.33-0.37 us per cell at 64^3 against 0.48 (README "flow speed"). A binary for a cluster
# whose nodes are older than the machine that builds it: -DFREEFLIGHT_ARCH=x86-64-v2 (any x86-64 since
# 2009) or x86-64-v3 (AVX2). main refuses to start on a CPU that lacks what the build uses
# (core/cpu_features.hpp). Empty: the compiler's default.
set(FREEFLIGHT_ARCH "native" CACHE STRING "instruction set of the build (-march=): native, x86-64-v2, x86-64-v3, x86-64-v4, or empty")
if(FREEFLIGHT_ARCH)
  target_compile_options(freeflight_options INTERFACE -march=${FREEFLIGHT_ARCH})
endif()

# No fused multiply-adds made by the compiler: the SIMD lanes of the flow kernels and their one-face path
# (flow/lanes.hpp) then agree to the bit on any target, so results do not depend on how a block's lines
# split into registers and tails (ranks, pieces). Measured to cost nothing with x86-64-v3
# (README "flow speed"): the answers are then those of any FREEFLIGHT_ARCH, bit for bit.
target_compile_options(freeflight_options INTERFACE -ffp-contract=off)
if(FREEFLIGHT_SANITIZE)
  target_compile_options(freeflight_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                      -fno-sanitize-recover=undefined)
  target_link_options(freeflight_options INTERFACE -fsanitize=address,undefined)
endif()
# The fuzz build: every layer instrumented for libFuzzer's coverage and checked by ASan and UBSan.
if(FREEFLIGHT_FUZZ)
  target_compile_options(freeflight_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                                                      -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(freeflight_options INTERFACE -fsanitize=address,undefined)
endif()

# freeflight_layer(NAME DEPS ...): a static library from every .cpp in src/NAME (one CMake target per
# layer, DESIGN.md "Layers"). Headers are included as "NAME/file.hpp" from src/.
function(freeflight_layer name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(sources)
    add_library(ff_${name} STATIC ${sources})
    target_include_directories(ff_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(ff_${name} PUBLIC freeflight_options ${ARG_DEPS})
  else()
    add_library(ff_${name} INTERFACE)
    target_include_directories(ff_${name} INTERFACE ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(ff_${name} INTERFACE freeflight_options ${ARG_DEPS})
  endif()
  add_library(freeflight::${name} ALIAS ff_${name})
endfunction()

# freeflight_tests(LAYER DEPS ...): one GoogleTest executable test_LAYER from tests/LAYER/*.cpp,
# each test registered with CTest under the label "unit".
function(freeflight_tests layer)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(test_${layer} ${sources})
  target_link_libraries(test_${layer} PRIVATE freeflight::${layer} ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(test_${layer} PRIVATE FREEFLIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                   FREEFLIGHT_REFERENCE_DIR="${PROJECT_SOURCE_DIR}/verification/reference")
  gtest_discover_tests(test_${layer} PROPERTIES LABELS unit WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                       DISCOVERY_TIMEOUT 60)
endfunction()
