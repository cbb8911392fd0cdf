# acl: ACL messages, AIDs, the SC00070 string codec, fipa-sl S-expressions, message templates.
set(coral_acl_codec_sources
    ${CMAKE_CURRENT_SOURCE_DIR}/performative.cc ${CMAKE_CURRENT_SOURCE_DIR}/agent_id.cc
    ${CMAKE_CURRENT_SOURCE_DIR}/date_time.cc ${CMAKE_CURRENT_SOURCE_DIR}/acl_message.cc
    ${CMAKE_CURRENT_SOURCE_DIR}/lexer.cc ${CMAKE_CURRENT_SOURCE_DIR}/string_codec.cc
    ${CMAKE_CURRENT_SOURCE_DIR}/sl_expression.cc ${CMAKE_CURRENT_SOURCE_DIR}/message_template.cc
    ${CMAKE_CURRENT_SOURCE_DIR}/codec_benchmark.cc
    CACHE INTERNAL "acl sources without JSON (the fuzz build compiles these)")
add_library(coral_acl ${coral_acl_codec_sources} acl_json.cc)
target_link_libraries(coral_acl PUBLIC coral_core)
coral_app_link(coral_acl)

coral_test(acl_test SOURCES string_codec_test.cc acl_json_test.cc malformed_test.cc date_time_test.cc
           message_template_test.cc sl_expression_test.cc LIBS coral_acl)

# Codec throughput benchmark (bench/acl_bench.cc); a plain executable, run by hand or bench/run.
add_executable(acl_bench ${PROJECT_SOURCE_DIR}/bench/acl_bench.cc)
target_link_libraries(acl_bench PRIVATE coral_acl)
set_target_properties(acl_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)

# The fuzz target's properties on its seed corpus, in every normal test run (no libFuzzer).
coral_test(acl_fuzz_corpus_test SOURCES fuzz_corpus_test.cc ${PROJECT_SOURCE_DIR}/fuzz/acl_codec_fuzz.cc
           LIBS coral_acl)
