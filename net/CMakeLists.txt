# net: the HTTP/1.1 server that keeps serving on a hostile network (one epoll loop, bounded
# requests, deadlines, a connection cap); the ACC of the HTTP MTP and the dashboard serve on it.
find_package(OpenSSL REQUIRED)
add_library(coral_net http_request_parser.cc http_server.cc tls.cc)
target_link_libraries(coral_net PUBLIC coral_core PRIVATE OpenSSL::SSL)
coral_app_link(coral_net)

# Test helpers: a raw TCP client that can act as a slow or hostile one, a TLS client, a test PKI,
# a flood of TLS handshakes.
add_library(coral_net_testing testing/raw_connection.cc testing/tls_connection.cc
            testing/test_pki.cc testing/handshake_flood.cc)
target_link_libraries(coral_net_testing PUBLIC coral_core coral_net)

coral_test(net_test CONCURRENT SOURCES http_request_parser_test.cc http_server_test.cc
           tls_server_test.cc LIBS coral_net coral_net_testing OpenSSL::SSL)
