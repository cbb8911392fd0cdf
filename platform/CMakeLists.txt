# platform: agents, behaviours, scheduler, containers, AMS, DF, MTS, interaction protocols.
add_library(coral_platform
    clock.cc behaviour.cc composite_behaviour.cc scheduler.cc agent.cc container.cc platform.cc
    df_directory.cc df_client.cc df_federation.cc permissions.cc remote_df.cc agent_management.cc ams_agent.cc ams_orders.cc df_agent.cc receiver_behaviour.cc
    protocols/request_initiator.cc protocols/request_responder.cc protocols/contract_net.cc)
target_link_libraries(coral_platform PUBLIC coral_acl coral_core Threads::Threads)
coral_app_link(coral_platform)

coral_test(platform_test CONCURRENT SOURCES agent_test.cc behaviour_test.cc clock_test.cc management_test.cc
           permissions_test.cc protocols/protocols_test.cc LIBS coral_platform)

# Platform benchmark (bench/platform_bench.cc): round trips and idle agents; a plain executable.
add_executable(platform_bench ${PROJECT_SOURCE_DIR}/bench/platform_bench.cc)
target_link_libraries(platform_bench PRIVATE coral_platform)
set_target_properties(platform_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
