# net: the HTTP/1.1 server that keeps serving on a hostile network (one epoll loop, bounded
# requests, deadlines, a connection cap); the ACC of the HTTP MTP and the dashboard serve on it.
add_library(coral_net http_request_parser.cc http_server.cc)
target_link_libraries(coral_net PUBLIC coral_core)
coral_app_link(coral_net)

# Test helper: a raw TCP client that can act as a slow or hostile one.
add_library(coral_net_testing testing/raw_connection.cc)
target_link_libraries(coral_net_testing PUBLIC coral_core)

coral_test(net_test CONCURRENT SOURCES http_request_parser_test.cc http_server_test.cc
           LIBS coral_net coral_net_testing)
