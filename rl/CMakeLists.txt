add_library(coral_rl INTERFACE)
target_link_libraries(coral_rl INTERFACE coral_core)

# The shared conformance checks, for environment tests.
add_library(coral_rl_conformance INTERFACE)
target_link_libraries(coral_rl_conformance INTERFACE coral_rl GTest::gtest)
