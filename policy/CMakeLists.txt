add_library(coral_policy policy_file.cc)
target_link_libraries(coral_policy PUBLIC coral_core)
coral_app_link(coral_policy)

coral_test(policy_test SOURCES policy_file_test.cc LIBS coral_policy)

# Function approximation (issue 3): features, linear and softmax policies, MLP, replay buffer,
# the function-approximation policy kinds and the grid action rule.
add_library(coral_policy_approx features.cc mlp.cc function_policy_file.cc grid_policy.cc
                                shared_actor_file.cc spread_assignment.cc)
target_link_libraries(coral_policy_approx PUBLIC coral_policy coral_core Eigen3::Eigen)
coral_app_link(coral_policy_approx)
coral_test(policy_approx_test SOURCES features_test.cc mlp_test.cc function_policy_file_test.cc
                                      shared_actor_file_test.cc spread_assignment_test.cc
           LIBS coral_policy_approx)

# Multi-agent (issue 4): team features and the team policy file, shared by learning and robots.
add_library(coral_policy_team team_features.cc team_policy.cc team_policy_file.cc fleet_policy.cc)
target_link_libraries(coral_policy_team PUBLIC coral_policy_approx)
coral_app_link(coral_policy_team)
coral_test(policy_team_test SOURCES team_features_test.cc team_policy_file_test.cc fleet_policy_test.cc
           LIBS coral_policy_team)
