# Unit tests of the shared mechanisms, one folder per common/core/ folder.
# test_quota_coverage plays rope schedules (ropeway/planner); test_fault and
# test_scenario_sweep read area scenarios: tests may use any layer.
add_executable(covernet_core_tests
  coverage/test_camera_scenario.cpp
  coverage/test_camera_trajectory.cpp
  coverage/test_coverage_evaluator.cpp
  coverage/test_coverage_functions.cpp
  coverage/test_interval_union.cpp
  coverage/test_quota_coverage.cpp
  dashboard/test_client_queue.cpp
  dashboard/test_dashboard_event.cpp
  dashboard/test_dashboard_hub.cpp
  dashboard/test_dashboard_state.cpp
  dashboard/test_http_address.cpp
  dashboard/test_link_quality_tracker.cpp
  dashboard/test_sse_frame.cpp
  dtn/test_contact_model.cpp
  dtn/test_dtn_node.cpp
  dtn/test_memory_bundle_store.cpp
  dtn/test_report_log.cpp
  dtn/test_retransmission_timer.cpp
  dtn/test_rtt_estimator.cpp
  dtn/test_sqlite_bundle_store.cpp
  dtn/test_store_seal.cpp
  io/test_atomic_file.cpp
  io/test_xml_escape.cpp
  lockstep/test_lockstep_scheduler.cpp
  lockstep/test_loss_announcer.cpp
  lockstep/test_published_steps_log.cpp
  lockstep/test_realtime_completion.cpp
  lockstep/test_realtime_pace.cpp
  lockstep/test_schedule_lag.cpp
  lockstep/test_transport_delay.cpp
  mission/test_fault.cpp
  mission/test_fault_schedule.cpp
  mission/test_run_folder.cpp
  mscr/test_block_grid.cpp
  mscr/test_mscr_accumulator.cpp
  mscr/test_mscr_timeline.cpp
  plot/test_svg_chart.cpp
  relay/test_gateway_agent.cpp
  scenario/test_scenario_error.cpp
  scenario/test_scenario_sweep.cpp
  scenario/test_value_range.cpp
  scenario/test_yaml_reader.cpp
)
target_include_directories(covernet_core_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/core)
target_link_libraries(covernet_core_tests PRIVATE covernet_io covernet_step covernet_dtn covernet_lockstep covernet_mscr covernet_coverage covernet_dashboard covernet_mission covernet_scenario covernet_plot covernet_ropeway_planner covernet_relay covernet_area GTest::gtest_main GTest::gmock)
covernet_target_options(covernet_core_tests)
target_compile_definitions(covernet_core_tests PRIVATE COVERNET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(covernet_core_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
gtest_discover_tests(covernet_core_tests)
