# Benchmarks: built with the project, run by `make bench` (bench/run).
add_executable(grid_bench grid_bench.cc)
target_link_libraries(grid_bench PRIVATE coral_algos)
