# The coral binary: main.cc plus every *_command.cc (each registers its subcommand).
file(GLOB coral_command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(FILTER coral_command_sources EXCLUDE REGEX "(main|_test)\\.cc$")
foreach(skipped ${CORAL_SKIP_MODULES})
  list(FILTER coral_command_sources EXCLUDE REGEX "/${skipped}_[a-z_]*\\.cc$")
endforeach()
add_executable(coral main.cc ${coral_command_sources})
target_link_libraries(coral PRIVATE coral_core CLI11::CLI11)
# Libraries the commands need; a module appends itself with coral_app_link(<target>).
get_property(coral_app_libraries GLOBAL PROPERTY CORAL_APP_LIBRARIES)
target_link_libraries(coral PRIVATE ${coral_app_libraries})
set_target_properties(coral PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# CLI tests: every apps/*_cli_test.py runs the built binary (python3 unittest), one ctest each.
file(GLOB coral_cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_cli_test.py)
foreach(script ${coral_cli_tests})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME ${name} COMMAND python3 ${script} $<TARGET_FILE:coral> ${CORAL_DATA_DIR})
  set_tests_properties(${name} PROPERTIES TIMEOUT 900)
endforeach()
