# The agent processes' shared glue: option parsing in-process, and the real
# agent binaries refusing bad input before they join the bus (no DDS needed).
add_executable(covernet_process_tests test_agent_process_options.cpp test_agent_process_errors.cpp
  test_launcher_death.cpp test_role_topics.cpp)
target_include_directories(covernet_process_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(covernet_process_tests PRIVATE covernet_process GTest::gtest_main GTest::gmock)
target_compile_definitions(covernet_process_tests PRIVATE
  COVERNET_SN_BIN="$<TARGET_FILE:covernet-sn>"
  COVERNET_GROUND_STATION_BIN="$<TARGET_FILE:covernet-ground-station>"
  COVERNET_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/deploy/scenarios"
  COVERNET_TEST_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/tests/integration/scenarios")
add_dependencies(covernet_process_tests covernet-sn covernet-ground-station)
covernet_target_options(covernet_process_tests)
set_target_properties(covernet_process_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
gtest_discover_tests(covernet_process_tests)
