# covernet_ropeway_process: the ropeway mission's agent process bodies and the station's dashboard.
covernet_layer(NAME covernet_ropeway_process DIR ropeway/process
  SOURCES
    ropeway_agent_process.cpp
    ropeway_station_dashboard.cpp
  DEPS covernet_ropeway covernet_process
)
