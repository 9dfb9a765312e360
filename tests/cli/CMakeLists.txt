# Front-door tests: run the real `covernet` binary and check its output and exit codes.
add_executable(covernet_cli_tests
  commands/test_coverage_command.cpp
  commands/test_experiment_command.cpp
  commands/test_figure_command.cpp
  commands/test_hostile_inputs.cpp
  commands/test_plan_ropes_command.cpp
  commands/test_plan_scatter_command.cpp
  commands/test_replay_command.cpp
  commands/test_run_command.cpp
  commands/test_scatter_sim_command.cpp
  commands/test_security_command.cpp
  commands/test_unreadable_files.cpp
)
target_link_libraries(covernet_cli_tests PRIVATE GTest::gtest_main GTest::gmock
  nlohmann_json::nlohmann_json)
target_compile_definitions(covernet_cli_tests PRIVATE
  COVERNET_BIN="$<TARGET_FILE:covernet>"
  COVERNET_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/deploy/scenarios"
  COVERNET_TEST_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/tests/integration/scenarios")
add_dependencies(covernet_cli_tests covernet covernet-sn)
target_include_directories(covernet_cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
covernet_target_options(covernet_cli_tests)
set_target_properties(covernet_cli_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
gtest_discover_tests(covernet_cli_tests)

# The parts of `covernet run` that need no DDS (--netns addresses, nft rules,
# Fast DDS profile; child processes and the process group; the one-host limit), in-process.
add_executable(covernet_cli_netns_tests
  netns/test_link_heartbeat.cpp
  netns/test_netns_plan.cpp
  netns/test_packet_loss_rules.cpp
  netns/test_planned_host_links.cpp
  launch/test_dashboard_relay.cpp
  launch/test_child_process.cpp
  launch/test_fault_injector.cpp
  launch/test_host_plan.cpp
  launch/test_local_discovery_server.cpp
  launch/test_one_host_limit.cpp
  launch/test_process_group.cpp
  launch/test_run_supervisor.cpp
)
target_link_libraries(covernet_cli_netns_tests PRIVATE covernet_cli_netns GTest::gtest_main GTest::gmock)
target_compile_definitions(covernet_cli_netns_tests PRIVATE COVERNET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
covernet_target_options(covernet_cli_netns_tests)
set_target_properties(covernet_cli_netns_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
gtest_discover_tests(covernet_cli_netns_tests)

# NetnsSession creates namespaces, veths and nftables tables: the binary runs
# inside netns_run.sh (private network, mount and /run/netns), never in the root ones.
add_executable(covernet_cli_netns_session_tests netns/test_netns_session.cpp)
target_link_libraries(covernet_cli_netns_session_tests PRIVATE covernet_cli_netns GTest::gtest_main)
covernet_target_options(covernet_cli_netns_session_tests)
set_target_properties(covernet_cli_netns_session_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
add_test(NAME netns_session_tests
  COMMAND ${PROJECT_SOURCE_DIR}/tests/integration/netns_run.sh $<TARGET_FILE:covernet_cli_netns_session_tests>)
set_tests_properties(netns_session_tests PROPERTIES LABELS netns TIMEOUT 120)
