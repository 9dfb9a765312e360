add_executable(covernet_core_tests
  test_area_mission.cpp
  test_area_reproduction.cpp
  test_area_scenario.cpp
  test_block_grid.cpp
  test_camera_scenario.cpp
  test_camera_trajectory.cpp
  test_contact_model.cpp
  test_coverage_evaluator.cpp
  test_coverage_functions.cpp
  test_dtn_node.cpp
  test_gateway_uav_agent.cpp
  test_ground_station_agent.cpp
  test_interval_union.cpp
  test_lockstep_scheduler.cpp
  test_memory_bundle_store.cpp
  test_mscr_accumulator.cpp
  test_mscr_timeline.cpp
  test_report_log.cpp
  test_scatter_experiment.cpp
  test_scatter_gp.cpp
  test_scatter_drone_agent.cpp
  test_scatter_mission.cpp
  test_scatter_planner.cpp
  test_scatter_planner_agent.cpp
  test_scenario_error.cpp
  test_sensing_plan.cpp
  test_sensing_uav_agent.cpp
  test_sqlite_bundle_store.cpp
  test_svg_chart.cpp
  test_value_range.cpp
  test_yaml_reader.cpp
)
target_link_libraries(covernet_core_tests PRIVATE covernet_core GTest::gtest_main GTest::gmock)
covernet_target_options(covernet_core_tests)
target_compile_definitions(covernet_core_tests PRIVATE COVERNET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(covernet_core_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
gtest_discover_tests(covernet_core_tests)
