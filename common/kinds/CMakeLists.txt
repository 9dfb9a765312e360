# covernet_kinds: the one list of mission kinds an agent process can run: picks the kind's body from the scenario.
covernet_layer(NAME covernet_kinds DIR kinds
  SOURCES
    agent_process.cpp
  DEPS covernet_mission covernet_scenario covernet_process covernet_area_process covernet_ropeway_process covernet_scatter_process
  LIBS spdlog::spdlog
)
