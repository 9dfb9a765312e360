# covernet_area: seed 003, the area mission: SN, GN and ground-station agents, sensing plan, connection modes, scenario, wiring, simulation (and its event log), host links, run output (sim and run), summary and its printout, figure, experiment table, dashboard feed.
covernet_layer(NAME covernet_area DIR area
  SOURCES
    area_dashboard_feed.cpp
    area_figure.cpp
    area_figure_chart.cpp
    area_figure_output.cpp
    area_host_links.cpp
    area_mission.cpp
    area_run_output.cpp
    area_scenario.cpp
    area_shape.cpp
    area_sim_dashboard.cpp
    area_simulation.cpp
    area_summary_printer.cpp
    area_thresholds.cpp
    connection_mode.cpp
    experiment_chart.cpp
    experiment_table.cpp
    gateway_uav_agent.cpp
    gn_partition.cpp
    ground_station_agent.cpp
    mission_summary.cpp
    peer_tracker.cpp
    report_plausibility.cpp
    sensing_plan.cpp
    sensing_uav_agent.cpp
  DEPS covernet_step covernet_dtn covernet_geometry covernet_lockstep covernet_mission covernet_mscr covernet_plot covernet_relay covernet_scenario covernet_dashboard
)
