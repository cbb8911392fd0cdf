# transport: MQTT v5 containers on several hosts (Eclipse Paho MQTT C++ + a Mosquitto broker) and
# the FIPA HTTP MTP with the XML envelope (its ACC served by net::HttpServer), plus the ping agent of
# every main container. cpp-httplib remains only as the tests' plain HTTP client.
find_package(PahoMqttCpp REQUIRED)
find_package(OpenSSL REQUIRED)  # explains a refused TLS connection to the broker
pkg_check_modules(CPP_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

add_library(coral_transport
    ping_agent.cc
    mqtt/mqtt_frame.cc mqtt/mqtt_container.cc mqtt/mqtt_container_routing.cc mqtt/socket_options.cc
    mqtt/tls_diagnosis.cc
    mqtt/remote_agent_proxy.cc
    http_mtp/envelope.cc http_mtp/multipart.cc http_mtp/acc_request.cc http_mtp/http_client.cc
    http_mtp/http_mtp.cc
    http_mtp/send_once.cc)
target_link_libraries(coral_transport PUBLIC coral_platform coral_acl coral_net coral_core
                      PRIVATE PahoMqttCpp::paho-mqttpp3 OpenSSL::SSL spdlog::spdlog)
coral_app_link(coral_transport)

# Test helpers: a private Mosquitto broker on a free port (tests and benchmarks), HTTP peers that
# speak exactly as JADE does.
add_library(coral_transport_testing testing/mosquitto_broker.cc testing/jade_peer.cc)
target_link_libraries(coral_transport_testing PUBLIC coral_core PRIVATE coral_net_testing)

coral_test(transport_test CONCURRENT SOURCES mqtt/mqtt_frame_test.cc mqtt/mqtt_container_test.cc
           http_mtp/http_mtp_test.cc http_mtp/http_client_test.cc http_mtp/remote_df_test.cc
           http_mtp/df_federation_test.cc http_mtp/acc_permissions_test.cc http_mtp/https_mtp_test.cc
           LIBS coral_transport coral_transport_testing coral_net_testing PahoMqttCpp::paho-mqttpp3
                PkgConfig::CPP_HTTPLIB)

# Benchmark (bench/transport_bench.cc): MQTT containers and HTTP MTP round trips, throughput.
add_executable(transport_bench ${PROJECT_SOURCE_DIR}/bench/transport_bench.cc)
target_link_libraries(transport_bench PRIVATE coral_transport coral_transport_testing)
set_target_properties(transport_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)

# Benchmark (bench/http_ping_bench.cc): request→inform round trips to any platform's ping agent
# over HTTP (tools/jade_interop.sh runs it against JADE).
add_executable(http_ping_bench ${PROJECT_SOURCE_DIR}/bench/http_ping_bench.cc)
target_link_libraries(http_ping_bench PRIVATE coral_transport)
set_target_properties(http_ping_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
# The ACC's permission check (bench/permissions_bench.cc; issue 33): per message, and round trips
# with and without it.
add_executable(permissions_bench ${PROJECT_SOURCE_DIR}/bench/permissions_bench.cc)
target_link_libraries(permissions_bench PRIVATE coral_transport coral_transport_testing)
set_target_properties(permissions_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
# DF register / search / deregister round trips to any platform's DF (bench/remote_df_bench.cc,
# tools/jade_thesis.py; issue 29).
add_executable(remote_df_bench ${PROJECT_SOURCE_DIR}/bench/remote_df_bench.cc)
target_link_libraries(remote_df_bench PRIVATE coral_transport coral_transport_testing)
set_target_properties(remote_df_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
