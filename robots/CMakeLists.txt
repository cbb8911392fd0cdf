# robots/: Sphero v1 protocol and links, the rolling-robot simulator, the camera feed (SPEC §6).
add_library(coral_robots
  sphero/packet.cc sphero/commands.cc sphero/describe.cc
  sim/clock.cc sim/robot_simulator.cc)
target_link_libraries(coral_robots PUBLIC coral_core)
coral_app_link(coral_robots)

coral_test(sphero_test SOURCES sphero/packet_test.cc LIBS coral_robots)
coral_test(robot_simulator_test SOURCES sim/robot_simulator_test.cc LIBS coral_robots)
