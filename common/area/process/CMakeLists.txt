# covernet_area_process: the area mission's agent process bodies, its
# MissionKindSupport (area_kind) and the ground station's dashboard.
covernet_layer(NAME covernet_area_process DIR area/process
  SOURCES
    area_agent_process.cpp
    area_kind.cpp
    ground_station_dashboard.cpp
  DEPS covernet_area covernet_process
)
