# python: the pybind11 module `coral` (issue 17). `make build` puts the package in
# build/python/coral/ (the Python files copied from python/coral/, the compiled _coral beside
# them), so that `PYTHONPATH=build/python python3 -c "import coral"` works; `pip install .`
# builds the same through scikit-build-core (pyproject.toml), which installs what is below.
#
# The interpreter: Debian's /usr/bin/python3 (it has python3-numpy and python3-pytest; the
# `python3` on PATH may be another one without numpy), unless Python3_EXECUTABLE is given (as
# scikit-build-core gives it, for the Python that runs pip).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
# numpy is needed at run time only (pybind11 reaches its arrays through its C API at import).
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
# Debian's pybind11-dev, or (pip install .) the pybind11 of the build environment.
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  execute_process(COMMAND ${Python3_EXECUTABLE} -m pybind11 --cmakedir
                  OUTPUT_VARIABLE pybind11_DIR OUTPUT_STRIP_TRAILING_WHITESPACE)
  find_package(pybind11 2.6 CONFIG REQUIRED)
endif()

# The libraries the module links are built position-independent so that they can go into a
# shared object; without semantic interposition GCC optimizes them as it does for executables
# (calls within a unit stay direct and inlinable), so the coral binary is as fast as before.
set(coral_python_libraries coral_core coral_envs coral_policy coral_policy_approx coral_policy_team
                           coral_acl coral_viz)
set_target_properties(${coral_python_libraries} PROPERTIES POSITION_INDEPENDENT_CODE ON)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  foreach(library ${coral_python_libraries})
    target_compile_options(${library} PRIVATE -fno-semantic-interposition)
  endforeach()
endif()

set(coral_python_dir ${CMAKE_BINARY_DIR}/python/coral)
pybind11_add_module(_coral NO_EXTRAS module.cc json_convert.cc numpy_support.cc mpe_bindings.cc mpe_vector_bindings.cc
                    grid_bindings.cc
                    coverage_bindings.cc policy_bindings.cc acl_bindings.cc)
target_link_libraries(_coral PRIVATE ${coral_python_libraries})
set_target_properties(_coral PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${coral_python_dir})
# The module tells Python which sanitizer it was built with (`coral._coral.sanitizer`: "address",
# "thread" or ""), so that tests of resident memory, which a sanitizer's shadow memory and
# quarantine make meaningless, skip themselves and say why.
if(CORAL_SANITIZE)
  target_compile_definitions(_coral PRIVATE CORAL_SANITIZER="address")
elseif(CORAL_TSAN)
  target_compile_definitions(_coral PRIVATE CORAL_SANITIZER="thread")
endif()

# The package's Python files, copied into the build tree (a changed file re-runs the copy).
file(GLOB_RECURSE coral_python_sources CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/coral
     ${CMAKE_CURRENT_SOURCE_DIR}/coral/*.py)
foreach(source ${coral_python_sources})
  configure_file(coral/${source} ${coral_python_dir}/${source} COPYONLY)
endforeach()

# pip install . (scikit-build-core): the extension into the package; its Python files are the
# wheel's own (pyproject.toml: wheel.packages).
if(SKBUILD)
  install(TARGETS _coral LIBRARY DESTINATION coral)
endif()

# The pytest suites, one ctest entry per file, with the interpreter found above and the
# package of this build first on the path.
set(coral_python_test_environment "PYTHONPATH=${CMAKE_BINARY_DIR}/python"
                                  "CORAL_DATA_DIR=${CORAL_DATA_DIR}" "CORAL_BUILD_DIR=${CMAKE_BINARY_DIR}")
# Under a sanitizer the interpreter, which is not instrumented, loads the sanitizer's runtime
# first (LD_PRELOAD), as an instrumented executable would, from the compiler that built the
# module. ASan also needs libstdc++ preloaded: its interceptor of __cxa_throw finds the real one
# when the runtime starts, before the module would bring libstdc++ in, and without it the first
# C++ exception aborts. Python's objects come from malloc (PYTHONMALLOC=malloc), where
# LeakSanitizer sees them. The interpreter leaves much of its memory behind at exit by design,
# so its check at exit is off (":leak_check_at_exit=0", python/tests/conftest.py knows it):
# instead the session ends with LeakSanitizer's check kept to the leaks that coral's code
# allocated (conftest.py), while the interpreter still holds what it uses.
if(CORAL_SANITIZE OR CORAL_TSAN)
  if(CORAL_SANITIZE)
    set(coral_sanitizer_runtimes libasan.so libstdc++.so)
  else()
    set(coral_sanitizer_runtimes libtsan.so)
  endif()
  set(coral_preload "")
  foreach(runtime ${coral_sanitizer_runtimes})
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=${runtime}
                    OUTPUT_VARIABLE runtime_path OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(NOT IS_ABSOLUTE "${runtime_path}" OR NOT EXISTS "${runtime_path}")
      message(FATAL_ERROR "python: ${CMAKE_CXX_COMPILER} -print-file-name=${runtime} finds no "
                          "${runtime} for the sanitized Python tests; install the compiler's "
                          "sanitizer runtime (Debian: the gcc package's libasan8/libtsan2)")
    endif()
    list(APPEND coral_preload "${runtime_path}")
  endforeach()
  list(JOIN coral_preload " " coral_preload)
  list(APPEND coral_python_test_environment "LD_PRELOAD=${coral_preload}")
  if(CORAL_SANITIZE)
    list(APPEND coral_python_test_environment "PYTHONMALLOC=malloc")
  endif()
endif()
file(GLOB coral_python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
foreach(test ${coral_python_tests})
  get_filename_component(name ${test} NAME_WE)
  add_test(NAME python_${name}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_${name} PROPERTIES TIMEOUT 900
                       ENVIRONMENT "${coral_python_test_environment}")
  if(CORAL_SANITIZE)
    # The interpreter's memory left at exit is not coral's (above); the value starts with ':'.
    set_tests_properties(python_${name} PROPERTIES
                         ENVIRONMENT_MODIFICATION "LSAN_OPTIONS=string_append::leak_check_at_exit=0")
  endif()
endforeach()
# vector_env(threads=2) steps the batch on two threads: under ThreadSanitizer with the others.
if(TEST python_test_mpe_vector)
  set_tests_properties(python_test_mpe_vector PROPERTIES LABELS concurrent)
  coral_concurrent(_coral)
endif()
