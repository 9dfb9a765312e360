# covernet_scatter: the scatter mission: drone and planner agents, scenario, wiring, simulation, summary, run output (sim and run), map, dashboard feed.
covernet_layer(NAME covernet_scatter DIR scatter
  SOURCES
    scatter_dashboard_feed.cpp
    scatter_drone_agent.cpp
    scatter_map.cpp
    scatter_mission.cpp
    scatter_planner_agent.cpp
    replan_latency.cpp
    scatter_run_output.cpp
    scatter_scenario.cpp
    scatter_simulation.cpp
    scatter_summary.cpp
  DEPS covernet_step covernet_dtn covernet_geometry covernet_lockstep covernet_mission covernet_plot covernet_scenario covernet_dashboard covernet_scatter_planner
)
