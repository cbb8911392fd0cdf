# fuzz/: the libFuzzer targets (fuzz/build.sh builds them with clang, ASan and UBSan). Here: each
# new target's seed corpus replayed through its entry point with the project's compiler, and the
# libFuzzer build with a short run of every target (ctest label "fuzz").

function(coral_fuzz_replay target)
  cmake_parse_arguments(F "" "" "LIBS" ${ARGN})
  coral_test(${target}_replay_test SOURCES corpus_replay_test.cc ${target}.cc LIBS ${F_LIBS})
  target_compile_definitions(${target}_replay_test
                             PRIVATE FUZZ_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/corpora/${target}")
endfunction()

coral_fuzz_replay(http_mtp_request_fuzz LIBS coral_transport coral_net)
coral_fuzz_replay(camera_frame_fuzz LIBS coral_robots)
coral_fuzz_replay(sphero_response_fuzz LIBS coral_robots)
coral_fuzz_replay(policy_file_fuzz LIBS coral_policy_team)
coral_fuzz_replay(tls_handshake_fuzz LIBS coral_net coral_net_testing)

find_program(CORAL_CLANGXX clang++)
if(CORAL_CLANGXX)
  add_test(NAME fuzz_targets_build_and_run
           COMMAND sh -c "'${CMAKE_CURRENT_SOURCE_DIR}/build.sh' '${CMAKE_BINARY_DIR}/fuzz-bin' >/dev/null && '${CMAKE_CURRENT_SOURCE_DIR}/run.sh' '${CMAKE_BINARY_DIR}/fuzz-bin' 20000")
  set_tests_properties(fuzz_targets_build_and_run PROPERTIES LABELS fuzz TIMEOUT 900)
endif()
