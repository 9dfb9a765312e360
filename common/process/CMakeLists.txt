# Process glue shared by the thin agent mains: options, stores, hosting on the
# bus, the station dashboard. Each kind's own bodies are in common/<kind>/process/.
covernet_layer(NAME covernet_process DIR process
  SOURCES
    agent_process_options.cpp
    hosted_agent.cpp
    launcher_death.cpp
    link_packets_watcher.cpp
    role_topics.cpp
    station_dashboard.cpp
    stop_signal.cpp
  DEPS covernet_step covernet_dtn covernet_lockstep covernet_mission covernet_dashboard covernet_dds covernet_web
  LIBS CLI11::CLI11 spdlog::spdlog
)
