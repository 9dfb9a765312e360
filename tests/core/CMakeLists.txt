add_executable(covernet_core_tests
  test_area_dashboard_feed.cpp
  test_area_mission.cpp
  test_area_reproduction.cpp
  test_area_scenario.cpp
  test_block_grid.cpp
  test_camera_scenario.cpp
  test_camera_trajectory.cpp
  test_client_queue.cpp
  test_contact_model.cpp
  test_coverage_evaluator.cpp
  test_coverage_functions.cpp
  test_dashboard_event.cpp
  test_dashboard_hub.cpp
  test_dashboard_state.cpp
  test_dtn_node.cpp
  test_experiment_table.cpp
  test_mission_summary.cpp
  test_fault.cpp
  test_fault_schedule.cpp
  test_gateway_agent.cpp
  test_gateway_uav_agent.cpp
  test_ground_station_agent.cpp
  test_http_address.cpp
  test_interval_union.cpp
  test_lockstep_scheduler.cpp
  test_loss_announcer.cpp
  test_memory_bundle_store.cpp
  test_mscr_accumulator.cpp
  test_mscr_timeline.cpp
  test_peer_tracker.cpp
  test_quota_coverage.cpp
  test_published_steps_log.cpp
  test_transport_delay.cpp
  test_report_log.cpp
  test_rope_camera_agent.cpp
  test_rope_schedule.cpp
  test_ropeway_dashboard_feed.cpp
  test_ropeway_mission.cpp
  ropeway/test_kmeans_planner.cpp
  ropeway/test_monitoring_points_csv.cpp
  ropeway/test_nearest_point_index.cpp
  ropeway/test_plan_checker.cpp
  ropeway/test_plan_metrics.cpp
  ropeway/test_point_grid.cpp
  ropeway/test_proposed_planner.cpp
  ropeway/test_ropeway_maps.cpp
  ropeway/test_ropeway_property.cpp
  ropeway/test_ropeway_reproduction.cpp
  test_scatter_dashboard_feed.cpp
  test_scatter_experiment.cpp
  test_scatter_gp.cpp
  test_scatter_drone_agent.cpp
  test_scatter_mission.cpp
  test_scatter_planner.cpp
  test_scatter_planner_agent.cpp
  test_scatter_repeated_landing.cpp
  test_scatter_target_chooser.cpp
  test_scenario_error.cpp
  test_scenario_sweep.cpp
  test_sensing_plan.cpp
  test_sensing_uav_agent.cpp
  test_sqlite_bundle_store.cpp
  test_sse_frame.cpp
  test_svg_chart.cpp
  test_value_range.cpp
  test_yaml_reader.cpp
)
target_link_libraries(covernet_core_tests PRIVATE covernet_core GTest::gtest_main GTest::gmock)
covernet_target_options(covernet_core_tests)
target_compile_definitions(covernet_core_tests PRIVATE COVERNET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(covernet_core_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
gtest_discover_tests(covernet_core_tests)

# plan-scatter over 200 seeds x 1,000 trials, both paper settings and 25
# sensors: every run completes. 80 shards of 10 seeds; labelled `long` (see
# docs/testing.md for its cost and whether CI runs it).
add_executable(covernet_scatter_seed_tests test_scatter_every_seed.cpp)
target_link_libraries(covernet_scatter_seed_tests PRIVATE covernet_core GTest::gtest_main)
covernet_target_options(covernet_scatter_seed_tests)
set_target_properties(covernet_scatter_seed_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
gtest_discover_tests(covernet_scatter_seed_tests PROPERTIES LABELS "long" TIMEOUT 1800)
