# covernet_mission: what every mission kind shares: kind, faults, link specs, agent specs, run end, run folder, simulation options.
covernet_layer(NAME covernet_mission DIR core/mission
  SOURCES
    fault.cpp
    fault_schedule.cpp
    link_spec_reader.cpp
    mission_kind.cpp
    run_end.cpp
    run_folder.cpp
    simulated_agents.cpp
  DEPS covernet_step covernet_dtn covernet_lockstep covernet_scenario
  LIBS nlohmann_json::nlohmann_json
)
