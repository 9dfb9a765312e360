# covernet_ropeway: the ropeway mission: rope camera and station agents, scenario, wiring, simulation, output, run output (sim and run), dashboard feed.
covernet_layer(NAME covernet_ropeway DIR ropeway
  SOURCES
    rope_camera_agent.cpp
    ropeway_dashboard_feed.cpp
    ropeway_mission.cpp
    ropeway_output.cpp
    ropeway_run_output.cpp
    ropeway_scenario.cpp
    ropeway_simulation.cpp
    ropeway_station_agent.cpp
  DEPS covernet_step covernet_dtn covernet_coverage covernet_lockstep covernet_mission covernet_relay covernet_scenario covernet_dashboard covernet_ropeway_planner
)
