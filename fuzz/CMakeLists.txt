# Fuzz targets for the readers of user files (fuzz/README.md). One source per reader, fuzz/NAME.cpp,
# defining LLVMFuzzerTestOneInput. Built two ways:
#  - FREEFLIGHT_FUZZ (the `fuzz` preset, clang): fuzz_NAME, libFuzzer with ASan and UBSan (`make fuzz`);
#  - with the tests (g++): replay_NAME, the same source with fuzz/replay_main.cpp, which runs the seed
#    corpus and a few thousand deterministic mutations of it as the CTest test fuzz.NAME (`make test`).

file(STRINGS targets.txt target_lines REGEX "^[a-z0-9_]+ [0-9]+$")

add_library(ff_fuzz_support STATIC scratch_dir.cpp)
target_link_libraries(ff_fuzz_support PUBLIC freeflight_options)

if(FREEFLIGHT_FUZZ)
  add_custom_target(fuzzers)
endif()

foreach(line ${target_lines})
  string(REPLACE " " ";" fields "${line}")
  list(GET fields 0 name)
  list(GET fields 1 max_len)
  if(FREEFLIGHT_FUZZ)
    add_executable(fuzz_${name} ${name}.cpp)
    target_link_libraries(fuzz_${name} PRIVATE ff_fuzz_support freeflight::case)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    add_dependencies(fuzzers fuzz_${name})
  elseif(FREEFLIGHT_BUILD_TESTS)
    add_executable(replay_${name} ${name}.cpp replay_main.cpp)
    target_link_libraries(replay_${name} PRIVATE ff_fuzz_support freeflight::case)
    # 3000 mutations: a few seconds per target in the release build, well under 10 s on a busy CI core.
    add_test(NAME fuzz.${name}
             COMMAND replay_${name} --mutations 3000 --max-len ${max_len} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    set_tests_properties(fuzz.${name} PROPERTIES LABELS "fuzz" TIMEOUT 120)
  endif()
endforeach()
