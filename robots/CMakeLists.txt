# robots/: Sphero v1 protocol and links, the rolling-robot simulator, the camera feed (SPEC §6).
# GCC 12 reports false -Wmaybe-uninitialized on moved std::optional<std::variant<...>> (GCC bug 105562).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-maybe-uninitialized)
endif()

add_library(coral_robots
  sphero/packet.cc sphero/commands.cc sphero/describe.cc
  sphero/sphero_link.cc sphero/robot_responder.cc sphero/simulated_link.cc sphero/udp_link.cc
  sim/clock.cc sim/robot_simulator.cc
  camera/camera_key.cc camera/frame_codec.cc camera/udp.cc camera/feed_receiver.cc
  camera/simulated_camera.cc vision/led_color.cc)
find_package(OpenSSL REQUIRED)  # HMAC-SHA256 of the camera key
target_link_libraries(coral_robots PUBLIC coral_core PRIVATE OpenSSL::Crypto)
coral_app_link(coral_robots)

coral_test(sphero_test SOURCES sphero/packet_test.cc LIBS coral_robots)
coral_test(robot_simulator_test CONCURRENT SOURCES sim/robot_simulator_test.cc LIBS coral_robots)
coral_test(simulated_link_test SOURCES sphero/simulated_link_test.cc LIBS coral_robots)
coral_test(udp_link_test CONCURRENT SOURCES sphero/udp_link_test.cc LIBS coral_robots)
coral_test(camera_test SOURCES camera/camera_test.cc LIBS coral_robots)

# The BLE link needs sdbus-c++ (Debian libsdbus-c++-dev); without it the rest of robots/ builds.
find_package(sdbus-c++ QUIET)
if(sdbus-c++_FOUND)
  add_library(coral_robots_ble sphero/ble_link.cc)
  target_link_libraries(coral_robots_ble PUBLIC coral_robots SDBusCpp::sdbus-c++)
  coral_app_link(coral_robots_ble)
  add_library(coral_robots_ble_testing sphero/ble_standin.cc)
  target_link_libraries(coral_robots_ble_testing PUBLIC coral_robots_ble)
  coral_test(ble_link_test SOURCES sphero/ble_link_test.cc LIBS coral_robots_ble_testing)
else()
  message(STATUS "robots: sdbus-c++ not found, the BLE link is left out (install libsdbus-c++-dev)")
endif()

# robots/agents: the broker and robot agents of SPEC §6.1 and the whole mission (issue 7).
add_library(coral_robot_agents
  agents/platform_time.cc agents/feed_pump.cc agents/showcase.cc agents/mission_content.cc agents/robot_agent.cc agents/broker_agent.cc
  agents/goal_driver.cc agents/task_motion.cc agents/fleet_content.cc agents/fleet_robot_agent.cc agents/fleet_broker_agent.cc
  agents/mission.cc agents/simulated_robot.cc)
target_link_libraries(coral_robot_agents PUBLIC coral_robots coral_platform coral_policy_team)
coral_app_link(coral_robot_agents)
coral_test(robot_agents_test CONCURRENT SOURCES agents/agents_test.cc agents/fleet_test.cc LIBS coral_robot_agents)

# Fleet benchmark (bench/mission_bench.cc): the mission with many robot agents in virtual time.
add_executable(mission_bench ${PROJECT_SOURCE_DIR}/bench/mission_bench.cc)
target_link_libraries(mission_bench PRIVATE coral_robot_agents)
set_target_properties(mission_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
# The fleet (issue 16): missions by Contract Net and one round's time (bench/fleet_bench.cc).
add_executable(fleet_bench ${PROJECT_SOURCE_DIR}/bench/fleet_bench.cc)
target_link_libraries(fleet_bench PRIVATE coral_robot_agents)
set_target_properties(fleet_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)

# robots/vision (issue 18): the camera PC's LED tracker, its calibration and rendered footage, on
# OpenCV (Debian libopencv-dev; ArUco from its contrib modules).
if(CORAL_ROBOT_ONLY)
  return()  # the camera PC's vision is not the robot's
endif()
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc calib3d videoio imgcodecs highgui aruco)
add_library(coral_vision
  vision/calibration.cc vision/aruco_calibration.cc vision/kalman.cc
  vision/led_tracker.cc vision/camera_model.cc vision/footage.cc vision/footage_clip.cc
  vision/vision_camera.cc vision/clip_score.cc vision/video_source.cc)
target_include_directories(coral_vision SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(coral_vision PUBLIC coral_robots Eigen3::Eigen ${OpenCV_LIBS})
# Not in coral_app_link: OpenCV goes only into coral-vision (apps/CMakeLists.txt, issue 26).
coral_test(vision_test SOURCES vision/vision_test.cc LIBS coral_vision)
