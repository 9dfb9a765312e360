# Unit tests of the area mission (common/area/).
add_executable(covernet_area_tests
  test_area_dashboard_feed.cpp
  test_area_mission.cpp
  test_area_reproduction.cpp
  test_area_scenario.cpp
  test_area_sim_dashboard.cpp
  test_experiment_table.cpp
  test_gateway_uav_agent.cpp
  test_gn_partition.cpp
  test_ground_station_agent.cpp
  test_mission_summary.cpp
  test_peer_tracker.cpp
  test_sensing_plan.cpp
  test_sensing_uav_agent.cpp
  test_wire_validation.cpp
)
target_include_directories(covernet_area_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/core)
target_link_libraries(covernet_area_tests PRIVATE covernet_area GTest::gtest_main GTest::gmock)
covernet_target_options(covernet_area_tests)
target_compile_definitions(covernet_area_tests PRIVATE COVERNET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(covernet_area_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
gtest_discover_tests(covernet_area_tests)
