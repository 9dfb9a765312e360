# Process glue shared by the thin agent mains: options, stores, hosting on the bus.
add_library(covernet_process STATIC
  agent_process.cpp
  agent_process_options.cpp
  area_agent_process.cpp
  ground_station_dashboard.cpp
  link_packets_watcher.cpp
  hosted_agent.cpp
  ropeway_agent_process.cpp
  ropeway_station_dashboard.cpp
  scatter_agent_process.cpp
  scatter_station_dashboard.cpp
  station_dashboard.cpp
  stop_signal.cpp
)
target_include_directories(covernet_process PUBLIC ${PROJECT_SOURCE_DIR}/common)
target_link_libraries(covernet_process PUBLIC covernet_core covernet_dds covernet_web CLI11::CLI11 spdlog::spdlog)
covernet_target_options(covernet_process)
