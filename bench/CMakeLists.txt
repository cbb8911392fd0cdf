# Benchmarks: built with the project, run by `make bench` (bench/run and bench/run.d/*.sh).
add_executable(grid_bench grid_bench.cc)
target_link_libraries(grid_bench PRIVATE coral_algos)

add_executable(dqn_bench dqn_bench.cc)
target_link_libraries(dqn_bench PRIVATE coral_algos_approx)
target_compile_definitions(dqn_bench PRIVATE CORAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
