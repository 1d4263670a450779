# (6+)DOF benchmarks (issue 4 "Performance"): multibody steps per second with four hinged fins, and the
# wall time of a 135 s trajectory at 1 ms steps on aerodynamic tables.
add_executable(bench_motion bench_motion.cpp)
target_link_libraries(bench_motion PRIVATE freeflight::case freeflight::coupling benchmark::benchmark
                                           benchmark::benchmark_main)
target_compile_definitions(bench_motion PRIVATE FREEFLIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
