add_library(covernet_core STATIC
  block_grid.cpp
  bundle.cpp
  bundle_store.cpp
  memory_bundle_store.cpp
  report_log.cpp
  sqlite_bundle_store.cpp
  sqlite_database.cpp
  area_mission.cpp
  area_simulation.cpp
  area_scenario.cpp
  connection_mode.cpp
  contact_model.cpp
  dtn_node.cpp
  gateway_agent.cpp
  gateway_uav_agent.cpp
  ground_station_agent.cpp
  in_process_runner.cpp
  lockstep_scheduler.cpp
  mission_summary.cpp
  mscr_timeline.cpp
  peer_tracker.cpp
  sensing_uav_agent.cpp
  camera_scenario.cpp
  camera_trajectory.cpp
  coverage_evaluator.cpp
  coverage_functions.cpp
  interval_union.cpp
  mscr_accumulator.cpp
  sensing_plan.cpp
  svg_chart.cpp
  value_range.cpp
  yaml_reader.cpp
)
target_include_directories(covernet_core PUBLIC ${PROJECT_SOURCE_DIR}/common)
target_link_libraries(covernet_core PUBLIC yaml-cpp nlohmann_json::nlohmann_json Eigen3::Eigen
  SQLite::SQLite3)
covernet_target_options(covernet_core)
