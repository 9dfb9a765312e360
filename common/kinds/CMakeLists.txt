# covernet_kinds: the one list of mission kinds (mission_kind_registry), used by the front door and by
# every agent process to hand a scenario to its kind.
covernet_layer(NAME covernet_kinds DIR kinds
  SOURCES
    agent_process.cpp
    mission_kind_registry.cpp
  DEPS covernet_mission covernet_scenario covernet_process covernet_area_process covernet_ropeway_process covernet_scatter_process
  LIBS spdlog::spdlog
)
