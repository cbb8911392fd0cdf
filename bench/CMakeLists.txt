# Benchmarks: built with the project, run by `make bench` (bench/run and bench/run.d/*.sh).
add_executable(grid_bench grid_bench.cc)
target_link_libraries(grid_bench PRIVATE coral_algos)

add_executable(dqn_bench dqn_bench.cc)
target_link_libraries(dqn_bench PRIVATE coral_algos_approx)
target_compile_definitions(dqn_bench PRIVATE CORAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Issue 19 (bench/hostile_network_bench.cc): the ACC on net::HttpServer beside the previous
# cpp-httplib server under slowloris, idle connections and an oversize request; the camera feed
# with and without the key.
pkg_check_modules(BENCH_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
add_executable(hostile_network_bench hostile_network_bench.cc)
target_link_libraries(hostile_network_bench PRIVATE coral_transport coral_transport_testing
                      coral_net_testing coral_robots PkgConfig::BENCH_HTTPLIB)

# Issue 18 (bench/vision_bench.cc): the LED tracker's speed, latency and accuracy beside the
# straightforward full-frame tracker (bench/vision_baseline.py: the same in Python).
add_executable(vision_bench vision_bench.cc)
target_link_libraries(vision_bench PRIVATE coral_vision)

# Issue 34 (bench/thesis_mission_bench.cc): the thesis' mission for teams of 2 … 64 robots with
# each policy option of `coral demo --policy` (MAAC trained for the team, the shared one).
add_executable(thesis_mission_bench thesis_mission_bench.cc)
target_link_libraries(thesis_mission_bench PRIVATE coral_apps)

# Issue 33 (bench/tls_bench.cc): TLS on the ACC and the dashboard — HTTPS against HTTP round trips,
# the handshake's cost, a request→inform beside a flood of handshakes, the dashboard's event rate.
add_executable(tls_bench tls_bench.cc)
target_link_libraries(tls_bench PRIVATE coral_transport coral_transport_testing coral_net_testing
                      coral_web)
