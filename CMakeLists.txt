cmake_minimum_required(VERSION 3.25)
project(coral VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# Release keeps assertions off but stays IEEE-exact: no -ffast-math, so results are bit-identical
# across builds and thread counts.
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
add_compile_options(-Wall -Wextra -Wpedantic)
# GCC 12's -Wrestrict false positive on `"literal" + std::string&&` inlined at -O2/-O3 (GCC bugs
# 105329 and 105651, fixed in GCC 13): libstdc++'s own code, not ours.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
# No contraction of a*b+c into FMA: a clone compiled for a processor with FMA must give the
# same bits as the baseline build, so runs are reproducible on every machine.
add_compile_options(-ffp-contract=off)

option(CORAL_SANITIZE "Build with ASan+UBSan" OFF)
option(CORAL_TSAN "Build with TSan" OFF)
if(CORAL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(CORAL_TSAN)
  add_compile_options(-fsanitize=thread)
  add_link_options(-fsanitize=thread)
endif()

# Only the Python module and the libraries it links (what `pip install .` builds through
# pyproject.toml): no command line, no tests, so neither CLI11 nor GoogleTest is needed.
option(CORAL_PYTHON_ONLY "Build only the Python module coral (python/)" OFF)
# Only the robot's process (coral-robot) and the unit tests of the modules it is made of: what
# `make robot-arm64` cross-builds for the robot's own computer (cmake/aarch64-linux-gnu.cmake).
# No OpenCV, BLAS, cairo or Python.
option(CORAL_ROBOT_ONLY "Build only coral-robot and the tests of its modules" OFF)

find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
if(NOT CORAL_PYTHON_ONLY)
  find_package(CLI11 REQUIRED)
  find_package(GTest REQUIRED)
  enable_testing()
  include(GoogleTest)
endif()

# The tests of the parts that run threads carry the ctest label "concurrent" (coral_test's
# CONCURRENT; the CLI and Python tests that run them set it themselves); `make test-sanitize` runs
# them under ThreadSanitizer (`ctest -L concurrent` in build-tsan/). The target concurrent_tests
# builds everything they run, and only that.
if(NOT CORAL_PYTHON_ONLY)
  add_custom_target(concurrent_tests)
endif()
# coral_concurrent(TARGET...): what a test labelled "concurrent" runs, built by concurrent_tests.
function(coral_concurrent)
  if(NOT CORAL_PYTHON_ONLY)
    add_dependencies(concurrent_tests ${ARGN})
  endif()
endfunction()

# coral_test(NAME [CONCURRENT] SOURCES... LIBS ...): one GoogleTest binary beside the code it
# tests; CONCURRENT labels its tests "concurrent" (above).
function(coral_test name)
  if(CORAL_PYTHON_ONLY)
    return()
  endif()
  cmake_parse_arguments(T "CONCURRENT" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE CORAL_DATA_DIR="${CORAL_DATA_DIR}"
                                             CORAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set(properties TIMEOUT 600)
  if(T_CONCURRENT)
    list(APPEND properties LABELS concurrent)
    coral_concurrent(${name})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${properties})
endfunction()

# coral_app_link(TARGET...): libraries linked into the coral binary.
function(coral_app_link)
  set_property(GLOBAL APPEND PROPERTY CORAL_APP_LIBRARIES ${ARGN})
endfunction()

# data/: the reference files the tests read (see data/README.md); the repository stands alone.
set(CORAL_DATA_DIR "${PROJECT_SOURCE_DIR}/data")

# Modules, in dependency order (DESIGN.md). A module folder exists only once it has code; the glob
# makes the build re-configure when a module's CMakeLists.txt appears.
file(GLOB coral_module_lists CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/*/CMakeLists.txt)
set(CORAL_SKIP_MODULES "" CACHE STRING "Modules to leave out of this build (for partial builds)")
if(CORAL_PYTHON_ONLY)
  list(APPEND CORAL_SKIP_MODULES algos platform net transport robots web apps bench fuzz)
endif()
if(CORAL_ROBOT_ONLY)
  list(APPEND CORAL_SKIP_MODULES algos viz web python bench fuzz)
endif()
foreach(module core rl envs policy algos viz acl platform net transport robots web python apps bench fuzz)
  if(module IN_LIST CORAL_SKIP_MODULES)
    continue()
  endif()
  if(EXISTS "${PROJECT_SOURCE_DIR}/${module}/CMakeLists.txt")
    add_subdirectory(${module})
  endif()
endforeach()

if(CORAL_ROBOT_ONLY)
  return()  # the checks of the sources below run in the host's build
endif()

# Every C++ source as .clang-format says (`make format` fixes them).
add_test(NAME formatted
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tools/check_format.py ${PROJECT_SOURCE_DIR})

# The repository stands alone: nothing refers to files outside it.
add_test(NAME stands_alone
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tools/check_standalone.py ${PROJECT_SOURCE_DIR})

# The module dependency rule of DESIGN.md, checked on every test run.
add_test(NAME module_dependencies
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tools/check_includes.py ${PROJECT_SOURCE_DIR})
