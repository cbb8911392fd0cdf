add_library(coral_envs gridworld/gridworld.cc coverage/coverage_world.cc multigrid/multigrid.cc
                       arena/arena.cc)
target_link_libraries(coral_envs PUBLIC coral_rl)

coral_test(gridworld_test SOURCES gridworld/gridworld_test.cc LIBS coral_envs coral_rl_conformance)
coral_test(coverage_world_test SOURCES coverage/coverage_world_test.cc LIBS coral_envs coral_rl_conformance)
