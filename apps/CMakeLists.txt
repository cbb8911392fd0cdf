# Three executables beside each other (issue 26; apps/main.cc): coral, every command but the
# camera's and the robot's, with no OpenCV; coral-vision, coral with the camera commands and
# `demo --camera vision` on OpenCV; coral-robot, the robot's own process (`coral robot`), linking
# only what a robot agent needs. Each runs the others' commands by exec.
#
# The units the robot's process needs: a library of their own (coral_apps_robot), so that what it
# links stays small. The fleet's goal-assigned policy (data/policies/fleet_assigned.json) is built
# into it for `coral demo --task any` and `--policy shared` (apps/fleet_task.h).
set(coral_fleet_policy_cc ${CMAKE_CURRENT_BINARY_DIR}/fleet_policy_embedded.cc)
add_custom_command(
    OUTPUT ${coral_fleet_policy_cc}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${CORAL_DATA_DIR}/policies/fleet_assigned.json
            -DOUTPUT=${coral_fleet_policy_cc} -DFUNCTION=embedded_fleet_policy
            -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
    DEPENDS ${CORAL_DATA_DIR}/policies/fleet_assigned.json
            ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
    COMMENT "Embedding the fleet policy" VERBATIM)
set(coral_robot_units fleet_task.cc mqtt_link.cc robot_protocol.cc)
add_library(coral_apps_robot STATIC ${coral_robot_units} ${coral_fleet_policy_cc})
target_link_libraries(coral_apps_robot PUBLIC coral_core CLI11::CLI11 coral_robot_agents
                                              coral_transport coral_envs coral_policy)
add_library(coral_main OBJECT main.cc)
target_link_libraries(coral_main PRIVATE coral_core CLI11::CLI11)
add_executable(coral-robot $<TARGET_OBJECTS:coral_main> robot_command.cc)
target_link_libraries(coral-robot PRIVATE coral_apps_robot)
# Shared libraries a binary does not use are left out of what it needs (the robot's process
# loads no more than it calls).
target_link_options(coral-robot PRIVATE -Wl,--as-needed)
set_target_properties(coral-robot PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
if(CORAL_ROBOT_ONLY)  # the robot's process alone (make robot-arm64), and the tests of its units
  coral_test(robot_units_test SOURCES robot_protocol_test.cc LIBS coral_apps_robot)
  return()
endif()

# The units the other subcommands share (every apps/*.cc that is neither a subcommand, main.cc,
# a test, the robot's units nor the vision's): a library, so that their tests link them too.
file(GLOB coral_apps_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(FILTER coral_apps_sources EXCLUDE REGEX "(main|_test|_command|demo_vision)\\.cc$")
foreach(unit ${coral_robot_units})
  list(FILTER coral_apps_sources EXCLUDE REGEX "/${unit}$")
endforeach()
add_library(coral_apps STATIC ${coral_apps_sources})
# Libraries the commands need; a module appends itself with coral_app_link(<target>).
get_property(coral_app_libraries GLOBAL PROPERTY CORAL_APP_LIBRARIES)
target_link_libraries(coral_apps PUBLIC coral_apps_robot coral_core CLI11::CLI11
                                        ${coral_app_libraries})

# The subcommands: every *_command.cc registers its own. Object libraries, so that coral and
# coral-vision share the compiled commands.
file(GLOB coral_command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_command.cc)
foreach(skipped ${CORAL_SKIP_MODULES})
  list(FILTER coral_command_sources EXCLUDE REGEX "/${skipped}_[a-z_]*\\.cc$")
endforeach()
set(coral_camera_commands ${coral_command_sources})
list(FILTER coral_camera_commands INCLUDE REGEX "/camera_[a-z_]*_command\\.cc$")
list(FILTER coral_command_sources EXCLUDE REGEX "/(camera_[a-z_]*|robot)_command\\.cc$")
add_library(coral_commands OBJECT ${coral_command_sources})
target_link_libraries(coral_commands PRIVATE coral_apps)

add_executable(coral $<TARGET_OBJECTS:coral_main> $<TARGET_OBJECTS:coral_commands>)
target_link_libraries(coral PRIVATE coral_apps)
add_executable(coral-vision $<TARGET_OBJECTS:coral_main> $<TARGET_OBJECTS:coral_commands>
                            ${coral_camera_commands} demo_vision.cc)
target_link_libraries(coral-vision PRIVATE coral_apps coral_vision)
set_target_properties(coral coral-vision PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                                                ${CMAKE_BINARY_DIR})
# `coral` runs coral-vision's and coral-robot's commands: build them with it.
add_dependencies(coral coral-vision coral-robot)

# Unit tests of the shared units.
file(GLOB coral_apps_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
list(FILTER coral_apps_tests EXCLUDE REGEX "/remote_broker_test\\.cc$")
if(coral_apps_tests)
  coral_test(apps_test SOURCES ${coral_apps_tests} LIBS coral_apps)
endif()
# coral's broker with the robots of another platform's directory, over the HTTP MTP (issue 29).
coral_test(remote_broker_test CONCURRENT SOURCES remote_broker_test.cc
           LIBS coral_robot_agents coral_transport coral_transport_testing)

# CLI tests: every apps/*_cli_test.py runs the built binary (python3 unittest), one ctest each.
# Those of the missions (one process and over MQTT, and beside CPU hogs), of the platform's
# containers over MQTT and HTTP, of the ACC and of the dashboard run the threaded parts end to
# end: label "concurrent" (ThreadSanitizer runs them, CMakeLists.txt).
set(coral_concurrent_cli_tests demo_cli_test fleet_demo_cli_test mission_robustness_cli_test
                               platform_cli_test acl_cli_test web_cli_test robot_jade_cli_test
                               tls_cli_test)
# Under ThreadSanitizer (several times slower) the missions with many robot processes over MQTT
# need the machine to themselves: beside other tests, robot processes miss their MQTT
# keep-alives, the broker declares them dead, and the mission fails for lack of time.
set(coral_tsan_serial_cli_tests demo_cli_test fleet_demo_cli_test)
# Each CLI test knows the sanitizer of the build it runs (CORAL_SANITIZER: address, thread or
# empty; cli_support.SANITIZER), so that a mission test can scale its load to ThreadSanitizer's
# speed and say so.
if(CORAL_SANITIZE)
  set(coral_sanitizer address)
elseif(CORAL_TSAN)
  set(coral_sanitizer thread)
else()
  set(coral_sanitizer "")
endif()
file(GLOB coral_cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_cli_test.py)
foreach(script ${coral_cli_tests})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME ${name} COMMAND python3 ${script} $<TARGET_FILE:coral> ${CORAL_DATA_DIR})
  set_tests_properties(${name} PROPERTIES TIMEOUT 900 ENVIRONMENT "CORAL_SANITIZER=${coral_sanitizer}")
  if(name IN_LIST coral_concurrent_cli_tests)
    set_tests_properties(${name} PROPERTIES LABELS concurrent)
  endif()
  if(CORAL_TSAN AND name IN_LIST coral_tsan_serial_cli_tests)
    set_tests_properties(${name} PROPERTIES RUN_SERIAL TRUE)
  endif()
endforeach()
coral_concurrent(coral coral-vision coral-robot)
