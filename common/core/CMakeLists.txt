# covernet_core: the domain logic, pure C++ with no DDS. One folder per concern:
#   geometry/  points and straight-line motion
#   mscr/      block grid, incremental MSCR, the ground station's timeline
#   coverage/  camera trajectories, exact coverage ratios, H1..H5
#   dtn/       bundles, custody stores, the per-hop store-and-forward node, links
#   agents/    each agent's behaviour as a step function (SN, GN, gateway, ground station)
#   mission/   scenarios to agents, the lockstep scheduler, in-process simulation, run outputs
#   scenario/  validating YAML reading
#   plot/      SVG charts
#   dashboard/ what the monitoring page shows: events, state, SSE framing, client queues
#   ropeway/   seed 001: rope placement for rope cameras (proposed, k-means), checker, Tables 2-3
#   scatter/   seed 002: GP sensor scattering by drone (SMI, MI greedy), Fig. 5 experiment
add_library(covernet_core STATIC
  agents/connection_mode.cpp
  agents/gateway_agent.cpp
  agents/gateway_uav_agent.cpp
  agents/ground_station_agent.cpp
  agents/peer_tracker.cpp
  agents/rope_camera_agent.cpp
  agents/ropeway_station_agent.cpp
  agents/scatter_drone_agent.cpp
  agents/scatter_planner_agent.cpp
  agents/sensing_plan.cpp
  agents/sensing_uav_agent.cpp
  coverage/camera_scenario.cpp
  coverage/camera_trajectory.cpp
  coverage/coverage_evaluator.cpp
  coverage/coverage_functions.cpp
  coverage/interval_union.cpp
  coverage/quota_coverage.cpp
  dashboard/area_dashboard_feed.cpp
  dashboard/client_queue.cpp
  dashboard/dashboard_event.cpp
  dashboard/dashboard_hub.cpp
  dashboard/dashboard_json.cpp
  dashboard/dashboard_state.cpp
  dashboard/event_log.cpp
  dashboard/http_address.cpp
  dashboard/mission_dashboard_feed.cpp
  dashboard/ropeway_dashboard_feed.cpp
  dashboard/scatter_dashboard_feed.cpp
  dashboard/sse_frame.cpp
  dtn/ack_timeout.cpp
  dtn/bundle.cpp
  dtn/bundle_store.cpp
  dtn/contact_model.cpp
  dtn/dtn_node.cpp
  dtn/memory_bundle_store.cpp
  dtn/published_steps_log.cpp
  dtn/transport_delay.cpp
  dtn/report_log.cpp
  dtn/retransmission_timer.cpp
  dtn/rtt_estimator.cpp
  dtn/sqlite_bundle_store.cpp
  dtn/sqlite_database.cpp
  mission/area_figure.cpp
  mission/area_figure_chart.cpp
  mission/area_figure_output.cpp
  mission/area_mission.cpp
  mission/area_scenario.cpp
  mission/area_shape.cpp
  mission/area_simulation.cpp
  mission/area_thresholds.cpp
  mission/experiment_chart.cpp
  mission/experiment_table.cpp
  mission/fault.cpp
  mission/fault_schedule.cpp
  mission/field_gateway.cpp
  mission/in_process_runner.cpp
  mission/link_spec_reader.cpp
  mission/lockstep_scheduler.cpp
  mission/loss_announcer.cpp
  mission/mission_kind.cpp
  mission/mission_summary.cpp
  mission/realtime_completion.cpp
  mission/realtime_pace.cpp
  mission/ropeway_mission.cpp
  mission/ropeway_output.cpp
  mission/ropeway_scenario.cpp
  mission/ropeway_simulation.cpp
  mission/run_end.cpp
  mission/scatter_map.cpp
  mission/schedule_lag.cpp
  mission/scatter_mission.cpp
  mission/scatter_scenario.cpp
  mission/scatter_simulation.cpp
  mission/simulated_agents.cpp
  mission/scatter_summary.cpp
  mscr/block_grid.cpp
  mscr/mscr_accumulator.cpp
  mscr/mscr_timeline.cpp
  plot/svg_chart.cpp
  ropeway/kmeans_planner.cpp
  ropeway/merge_phase.cpp
  ropeway/monitoring_points_csv.cpp
  ropeway/nearest_point_index.cpp
  ropeway/plan_checker.cpp
  ropeway/plan_completion.cpp
  ropeway/plan_json.cpp
  ropeway/plan_metrics.cpp
  ropeway/plan_svg.cpp
  ropeway/point_grid.cpp
  ropeway/proposed_planner.cpp
  ropeway/rope_parameters.cpp
  ropeway/rope_schedule.cpp
  ropeway/rope_plan.cpp
  ropeway/ropeway_figure.cpp
  ropeway/ropeway_maps.cpp
  scatter/gauss_hermite.cpp
  scatter/incremental_cholesky.cpp
  scatter/landing_model.cpp
  scatter/mi_greedy.cpp
  scatter/rbf_kernel.cpp
  scatter/scatter_drop.cpp
  scatter/scatter_experiment.cpp
  scatter/scatter_gp.cpp
  scatter/scatter_output.cpp
  scatter/scatter_random.cpp
  scatter/scatter_target_chooser.cpp
  scatter/smi_planner.cpp
  scenario/scenario_sweep.cpp
  scenario/value_range.cpp
  scenario/yaml_reader.cpp
)
target_include_directories(covernet_core PUBLIC ${PROJECT_SOURCE_DIR}/common)
target_link_libraries(covernet_core PUBLIC yaml-cpp nlohmann_json::nlohmann_json Eigen3::Eigen
  SQLite::SQLite3 Threads::Threads)
covernet_target_options(covernet_core)
