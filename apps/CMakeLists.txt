# The units the subcommands share (every apps/*.cc that is neither a subcommand, main.cc nor a
# test): a library, so that their tests link them too.
file(GLOB coral_apps_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(FILTER coral_apps_sources EXCLUDE REGEX "(main|_test|_command)\\.cc$")
# The fleet's goal-assigned policy (data/policies/fleet_assigned.json), built into the binary for
# `coral demo --task any` (apps/fleet_policy.h).
set(coral_fleet_policy_cc ${CMAKE_CURRENT_BINARY_DIR}/fleet_policy_embedded.cc)
add_custom_command(
    OUTPUT ${coral_fleet_policy_cc}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${CORAL_DATA_DIR}/policies/fleet_assigned.json
            -DOUTPUT=${coral_fleet_policy_cc} -DFUNCTION=embedded_fleet_policy
            -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
    DEPENDS ${CORAL_DATA_DIR}/policies/fleet_assigned.json
            ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
    COMMENT "Embedding the fleet policy" VERBATIM)
add_library(coral_apps STATIC ${coral_apps_sources} ${coral_fleet_policy_cc})
# Libraries the commands need; a module appends itself with coral_app_link(<target>).
get_property(coral_app_libraries GLOBAL PROPERTY CORAL_APP_LIBRARIES)
target_link_libraries(coral_apps PUBLIC coral_core CLI11::CLI11 ${coral_app_libraries})

# The coral binary: main.cc plus every *_command.cc (each registers its subcommand).
file(GLOB coral_command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_command.cc)
foreach(skipped ${CORAL_SKIP_MODULES})
  list(FILTER coral_command_sources EXCLUDE REGEX "/${skipped}_[a-z_]*\\.cc$")
endforeach()
add_executable(coral main.cc ${coral_command_sources})
target_link_libraries(coral PRIVATE coral_apps)
set_target_properties(coral PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# Unit tests of the shared units.
file(GLOB coral_apps_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
if(coral_apps_tests)
  coral_test(apps_test SOURCES ${coral_apps_tests} LIBS coral_apps)
endif()

# CLI tests: every apps/*_cli_test.py runs the built binary (python3 unittest), one ctest each.
file(GLOB coral_cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_cli_test.py)
foreach(script ${coral_cli_tests})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME ${name} COMMAND python3 ${script} $<TARGET_FILE:coral> ${CORAL_DATA_DIR})
  set_tests_properties(${name} PROPERTIES TIMEOUT 900)
endforeach()
