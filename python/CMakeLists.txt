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
file(GLOB coral_python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
foreach(test ${coral_python_tests})
  get_filename_component(name ${test} NAME_WE)
  add_test(NAME python_${name}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_${name} PROPERTIES TIMEOUT 900
                       ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;CORAL_DATA_DIR=${CORAL_DATA_DIR};CORAL_BUILD_DIR=${CMAKE_BINARY_DIR}")
endforeach()
