add_library(coral_algos dp/dp.cc dp/grid_value_iteration.cc)
target_link_libraries(coral_algos PUBLIC coral_envs coral_policy)
coral_app_link(coral_algos)

coral_test(dp_test SOURCES dp/dp_test.cc LIBS coral_algos)
coral_test(td_test SOURCES td/td_test.cc LIBS coral_algos)
coral_test(mc_test SOURCES mc/mc_test.cc LIBS coral_algos)
