set(CORAL_MPE_SCENARIOS mpe/simple.cc mpe/simple_adversary.cc mpe/simple_crypto.cc
                        mpe/simple_push.cc mpe/simple_reference.cc mpe/simple_speaker_listener.cc
                        mpe/simple_spread.cc mpe/simple_tag.cc mpe/simple_world_comm.cc
                        mpe/collect_treasure.cc mpe/simple_formation.cc mpe/simple_line.cc)
set(CORAL_MPE_SOURCES mpe/world.cc mpe/scenario.cc mpe/neighbours.cc mpe/options.cc mpe/registry.cc
                      mpe/env.cc mpe/batch.cc mpe/team_batch.cc ${CORAL_MPE_SCENARIOS} mpe/targets.cc mpe/reference.cc mpe/play.cc mpe/scripted.cc
                      mpe/spread_env.cc mpe/speed.cc mpe/assignment_baseline.cc)
add_library(coral_envs gridworld/gridworld.cc coverage/coverage_world.cc multigrid/multigrid.cc
                       arena/arena.cc fleet/fleet.cc fleet/fleet_agents.cc coverage/coverage_batch.cc ${CORAL_MPE_SOURCES})
target_link_libraries(coral_envs PUBLIC coral_rl coral_core)
# MPE is reproduced bit for bit: no fused multiply-add and no fast-math in its unit, whatever
# the flags elsewhere (MPE2 evaluates every product and sum separately).
# (The test computes reference values by the formulas too: the same for it.) -fno-math-errno
# changes no number (errno is not read) but lets sqrt be one instruction, vectorized.
set(CORAL_MPE_EXACT "-ffp-contract=off;-fno-fast-math;-fno-math-errno")
# Every mpe/*_test.cc (a scenario's own tests beside the replays of data/mpe).
file(GLOB CORAL_MPE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mpe/*_test.cc)
set_source_files_properties(${CORAL_MPE_SOURCES} ${CORAL_MPE_TESTS} PROPERTIES COMPILE_OPTIONS
                            "${CORAL_MPE_EXACT}")
list(TRANSFORM CORAL_MPE_SCENARIOS PREPEND envs/ OUTPUT_VARIABLE CORAL_MPE_SCENARIO_PATHS)
# The units that compute the world's numbers, compiled with hostile flags before their own: no
# x86-64 FMA instruction (the check's hostile flags are -march=haswell); a cross-build's
# exactness is its own replay of the MPE2 episodes (mpe_test under qemu).
if(NOT CMAKE_CROSSCOMPILING)
  add_test(NAME mpe_exact_fp
           COMMAND python3 ${PROJECT_SOURCE_DIR}/tools/check_exact_fp.py ${CMAKE_CXX_COMPILER}
                   ${PROJECT_SOURCE_DIR} "${CORAL_MPE_EXACT}" envs/mpe/world.cc envs/mpe/neighbours.cc envs/mpe/targets.cc
                   ${CORAL_MPE_SCENARIO_PATHS})
endif()

coral_test(gridworld_test SOURCES gridworld/gridworld_test.cc LIBS coral_envs coral_rl_conformance)
coral_test(coverage_world_test SOURCES coverage/coverage_world_test.cc LIBS coral_envs coral_rl_conformance)
coral_test(fleet_test SOURCES fleet/fleet_test.cc LIBS coral_envs)
coral_test(mpe_test CONCURRENT SOURCES ${CORAL_MPE_TESTS} LIBS coral_envs coral_rl_conformance)
