# Donor search of the overset assembly (issue 9 "Performance": stencil walks <= 0.3 us per receiver).
add_executable(bench_donor_search bench_donor_search.cpp)
target_link_libraries(bench_donor_search PRIVATE freeflight::overset benchmark::benchmark benchmark::benchmark_main)
