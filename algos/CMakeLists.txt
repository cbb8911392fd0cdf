add_library(coral_algos dp/dp.cc dp/grid_value_iteration.cc)
target_link_libraries(coral_algos PUBLIC coral_envs coral_policy)
coral_app_link(coral_algos)

coral_test(dp_test SOURCES dp/dp_test.cc LIBS coral_algos)
coral_test(td_test SOURCES td/td_test.cc LIBS coral_algos)
coral_test(mc_test SOURCES mc/mc_test.cc LIBS coral_algos)
# The grid sweep vectorises only when NaN, signed-zero and FP-trap semantics may be
# ignored; the values are finite and the result is the same (max is exact and order-free).
set_source_files_properties(dp/grid_value_iteration.cc PROPERTIES COMPILE_OPTIONS
                            "-ffinite-math-only;-fno-signed-zeros;-fno-trapping-math")

# Function approximation (issue 3): linear Sarsa, linear actor-critic, DQN.
add_library(coral_algos_approx linear/linear_sarsa.cc linear/actor_critic.cc deep/dqn.cc)
target_link_libraries(coral_algos_approx PUBLIC coral_envs coral_policy_approx)
coral_app_link(coral_algos_approx)
coral_test(linear_test SOURCES linear/linear_test.cc LIBS coral_algos_approx)
coral_test(dqn_test SOURCES deep/dqn_test.cc LIBS coral_algos_approx)

# Multi-agent learning (issue 4): centralized Q, hysteretic Q, MAAC.
add_library(coral_algos_marl marl/marl.cc)
target_link_libraries(coral_algos_marl PUBLIC coral_envs coral_policy_team)
coral_app_link(coral_algos_marl)
coral_test(marl_test SOURCES marl/marl_test.cc LIBS coral_algos_marl)

# MAPPO and IPPO (issue 15): PPO's pieces and the trainer on the MPE batch.
# PPO's matrix products go to OpenBLAS (Debian's pthread build: kernels picked at run time for the
# processor, so one binary is fast everywhere); its own cblas.h, which has openblas_set_num_threads.
find_path(CORAL_OPENBLAS_INCLUDE cblas.h PATH_SUFFIXES openblas-pthread openblas
          PATHS /usr/include/${CMAKE_LIBRARY_ARCHITECTURE} NO_DEFAULT_PATH REQUIRED)
find_library(CORAL_OPENBLAS openblas
             PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/openblas-pthread REQUIRED)
add_library(coral_algos_ppo marl/ppo.cc marl/dense_net.cc marl/pooled_critic.cc marl/mappo.cc
            marl/fleet_ppo.cc marl/presets.cc marl/qmix_mixer.cc marl/off_policy.cc marl/actor_critic.cc marl/ppo_learner.cc
            marl/value_decomposition.cc)
target_link_libraries(coral_algos_ppo PUBLIC coral_envs coral_policy_approx coral_policy_team
                      PRIVATE ${CORAL_OPENBLAS})
target_include_directories(coral_algos_ppo PRIVATE ${CORAL_OPENBLAS_INCLUDE})
coral_app_link(coral_algos_ppo)
coral_test(ppo_test CONCURRENT SOURCES marl/ppo_test.cc marl/dense_net_test.cc marl/pooled_critic_test.cc
           marl/mappo_test.cc marl/fleet_ppo_test.cc marl/presets_test.cc marl/qmix_mixer_test.cc
           marl/value_decomposition_test.cc marl/actor_critic_test.cc marl/ppo_learner_test.cc
           LIBS coral_algos_ppo coral_policy_team)
