# covernet_scatter_process: the scatter mission's agent process bodies, its
# MissionKindSupport (scatter_kind) and the station's dashboard.
covernet_layer(NAME covernet_scatter_process DIR scatter/process
  SOURCES
    scatter_agent_process.cpp
    scatter_kind.cpp
    scatter_station_dashboard.cpp
  DEPS covernet_scatter covernet_process
)
