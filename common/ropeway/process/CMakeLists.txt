# covernet_ropeway_process: the ropeway mission's agent process bodies, its
# MissionKindSupport (ropeway_kind) and the station's dashboard.
covernet_layer(NAME covernet_ropeway_process DIR ropeway/process
  SOURCES
    ropeway_agent_process.cpp
    ropeway_kind.cpp
    ropeway_station_dashboard.cpp
  DEPS covernet_ropeway covernet_process
)
