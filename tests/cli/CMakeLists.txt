# Front-door tests: run the real `covernet` binary and check its output and exit codes.
add_executable(covernet_cli_tests
  test_coverage_command.cpp
  test_experiment_command.cpp
  test_figure_command.cpp
  test_plan_ropes_command.cpp
  test_plan_scatter_command.cpp
  test_replay_command.cpp
  test_run_command.cpp
  test_scatter_sim_command.cpp
)
target_link_libraries(covernet_cli_tests PRIVATE GTest::gtest_main GTest::gmock
  nlohmann_json::nlohmann_json)
target_compile_definitions(covernet_cli_tests PRIVATE
  COVERNET_BIN="$<TARGET_FILE:covernet>"
  COVERNET_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/deploy/scenarios"
  COVERNET_TEST_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/tests/integration/scenarios")
add_dependencies(covernet_cli_tests covernet)
covernet_target_options(covernet_cli_tests)
set_target_properties(covernet_cli_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
gtest_discover_tests(covernet_cli_tests)

# The parts of `covernet run` that need no DDS (--netns addresses, nft rules,
# Fast DDS profile; the process group), in-process.
add_executable(covernet_cli_netns_tests
  test_link_heartbeat.cpp
  test_netns_plan.cpp
  test_packet_loss_rules.cpp
  test_process_group.cpp
  test_run_supervisor.cpp
)
target_link_libraries(covernet_cli_netns_tests PRIVATE covernet_cli_netns GTest::gtest_main)
covernet_target_options(covernet_cli_netns_tests)
set_target_properties(covernet_cli_netns_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
gtest_discover_tests(covernet_cli_netns_tests)
