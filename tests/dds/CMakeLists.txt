# DDS-layer tests (in-process). They start participants, so the whole binary runs
# inside netns_run.sh (private network namespace and /dev/shm), never in the root one.
add_executable(covernet_dds_tests test_agent_liveliness.cpp test_dds.cpp test_envelope_conversion.cpp
  test_clock_message_auth.cpp test_envelope_inbox.cpp test_envelope_writers.cpp test_impaired_outbox.cpp
  test_lockstep_commit_window.cpp test_lockstep_restart.cpp test_sender_check.cpp test_step_barrier.cpp
  test_undecided_samples.cpp)
target_link_libraries(covernet_dds_tests PRIVATE covernet_dds GTest::gtest)
covernet_target_options(covernet_dds_tests)
set_target_properties(covernet_dds_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
add_test(NAME dds_layer_tests
  COMMAND ${PROJECT_SOURCE_DIR}/tests/integration/netns_run.sh $<TARGET_FILE:covernet_dds_tests>)
set_tests_properties(dds_layer_tests PROPERTIES LABELS dds TIMEOUT 120)
if(COVERNET_SANITIZE)
  # libfastrtps 2.9 itself deletes an RTPSReader through the wrong type (not our code).
  set_tests_properties(dds_layer_tests PROPERTIES ENVIRONMENT "ASAN_OPTIONS=new_delete_type_mismatch=0")
endif()
