add_library(coral_policy policy_file.cc)
target_link_libraries(coral_policy PUBLIC coral_core)
coral_app_link(coral_policy)

coral_test(policy_test SOURCES policy_file_test.cc LIBS coral_policy)
