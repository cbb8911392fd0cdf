add_library(coral_core assignment.cc endpoint.cc json.cc log.cc progress.cc worker_pool.cc)
target_include_directories(coral_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(coral_core PUBLIC nlohmann_json::nlohmann_json spdlog::spdlog fmt::fmt
                                        Threads::Threads)

coral_test(core_test CONCURRENT SOURCES assignment_test.cc endpoint_test.cc rng_test.cc json_test.cc progress_test.cc
                              worker_pool_test.cc LIBS coral_core)
