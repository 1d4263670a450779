# Bytes per interior cell of each array of a flow block (bench-memory prints it beside the measured slope
# of peak RSS over cells); a plain program, not a Google Benchmark.
add_executable(block_bytes block_bytes.cpp)
target_link_libraries(block_bytes PRIVATE freeflight::case freeflight::flow freeflight::grid)
