# web: the dashboard server (arena live view, message sniffer, platform view, learning curves),
# the page embedded into the binary at build time.
# cpp-httplib is only the tests' client: the server is net::HttpServer.
pkg_check_modules(WEB_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

# The page's files (web/page/*) become byte arrays in a generated source, so `coral` needs no
# files at run time.
file(GLOB coral_web_page_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/page/*)
set(coral_web_assets_cc ${CMAKE_CURRENT_BINARY_DIR}/embedded_assets.cc)
string(REPLACE ";" "|" coral_web_page_list "${coral_web_page_files}")
add_custom_command(
    OUTPUT ${coral_web_assets_cc}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${coral_web_assets_cc}
            -DINPUTS=${coral_web_page_list} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
    DEPENDS ${coral_web_page_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
    COMMENT "Embedding the dashboard page" VERBATIM)

add_library(coral_web
    dashboard.cc event_stream.cc message_log.cc arena_snapshot.cc platform_view.cc
    run_curves.cc login.cc ${coral_web_assets_cc})
find_package(OpenSSL REQUIRED)  # the login's random session ids and constant-time compare
target_link_libraries(coral_web PUBLIC coral_platform coral_acl coral_net coral_core
                      PRIVATE OpenSSL::Crypto spdlog::spdlog)
coral_app_link(coral_web)

coral_test(web_test CONCURRENT SOURCES dashboard_test.cc run_curves_test.cc login_test.cc
           LIBS coral_web coral_net_testing PkgConfig::WEB_HTTPLIB)

# The page in headless Chromium (playwright-core from npm, Debian's /usr/bin/chromium) against a
# running `coral web --showcase`; the screenshot goes to build/dashboard.png.
add_test(NAME web_node_setup COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/setup-node)
set_tests_properties(web_node_setup PROPERTIES FIXTURES_SETUP web_node TIMEOUT 300)
add_test(NAME web_browser_test
         COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.mjs $<TARGET_FILE:coral>
                 ${CMAKE_BINARY_DIR}/dashboard.png)
set_tests_properties(web_browser_test PROPERTIES FIXTURES_REQUIRED web_node TIMEOUT 120)

# The same page against a running `coral demo --web` (the mission in real time): the robots move,
# the sniffer shows the broker's request, the robot's agree and inform; the screenshot goes to
# build/demo_dashboard.png.
add_test(NAME web_demo_browser_test
         COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/demo_browser_test.mjs $<TARGET_FILE:coral>
                 ${CMAKE_BINARY_DIR}/demo_dashboard.png)
set_tests_properties(web_demo_browser_test PROPERTIES FIXTURES_REQUIRED web_node TIMEOUT 180)

# The fleet's mission (coral demo --task any): each robot's allocated goal, and an allocation
# round (cfp, propose, accept-proposal, inform) in the sniffer; build/fleet_dashboard.png.
add_test(NAME web_fleet_browser_test
         COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/fleet_browser_test.mjs $<TARGET_FILE:coral>
                 ${CMAKE_BINARY_DIR}/fleet_dashboard.png)
set_tests_properties(web_fleet_browser_test PROPERTIES FIXTURES_REQUIRED web_node TIMEOUT 180)

# The fleet at 32 robots with one killed (issue 26): the killed robot and the one that took its goal
# over marked, the arena sized for the team, the legend of the marks; build/fleet32_dashboard.png.
add_test(NAME web_fleet_kill_browser_test
         COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/fleet_kill_browser_test.mjs $<TARGET_FILE:coral>
                 ${CMAKE_BINARY_DIR}/fleet32_dashboard.png)
set_tests_properties(web_fleet_kill_browser_test PROPERTIES FIXTURES_REQUIRED web_node TIMEOUT 180)

# The dashboard behind a login over HTTPS (issue 33, part 4): only the login page without the
# token, the arena live with it, a wrong token refused and then throttled; build/login_dashboard.png.
add_test(NAME web_login_browser_test
         COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/login_browser_test.mjs $<TARGET_FILE:coral>
                 ${CMAKE_BINARY_DIR}/login_dashboard.png)
set_tests_properties(web_login_browser_test PROPERTIES FIXTURES_REQUIRED web_node TIMEOUT 180)
