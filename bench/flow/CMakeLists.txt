# One Newton sub-iteration of the flow solver on a 64^3-cell block, Roe and Steger-Warming, 1 and 2
# OpenMP threads: microseconds per cell per sub-iteration.
add_executable(bench_flow bench_flow.cpp)
target_link_libraries(bench_flow PRIVATE freeflight::flow freeflight::grid benchmark::benchmark
                                         OpenMP::OpenMP_CXX)
# Steps to converge the steady ramp with each Gauss-Seidel ordering (a counter, not a Google Benchmark).
add_executable(ramp_steps ramp_steps.cpp)
target_link_libraries(ramp_steps PRIVATE freeflight::flow freeflight::grid OpenMP::OpenMP_CXX)
# Instructions per cell per phase, counted by callgrind (bench/flow/instructions-per-cell runs it).
add_executable(phase_instructions phase_instructions.cpp)
target_link_libraries(phase_instructions PRIVATE freeflight::flow freeflight::grid OpenMP::OpenMP_CXX)
# Newton sub-iterations' convergence and wall time with the implicit operator built every sub-iteration or
# once a step (flow/operator_reuse.hpp), the isentropic vortex with BDF2 (a counter, not a Google Benchmark).
add_executable(newton_reuse newton_reuse.cpp)
target_link_libraries(newton_reuse PRIVATE freeflight::flow freeflight::grid OpenMP::OpenMP_CXX)
