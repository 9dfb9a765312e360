# covernet_dashboard: the monitoring page's hub: events, state, SSE framing, client queues, event log, the mission-feed interface.
covernet_layer(NAME covernet_dashboard DIR core/dashboard
  SOURCES
    client_queue.cpp
    dashboard_event.cpp
    dashboard_hub.cpp
    dashboard_json.cpp
    dashboard_state.cpp
    event_log.cpp
    http_address.cpp
    mission_dashboard_feed.cpp
    sse_frame.cpp
  DEPS covernet_step covernet_geometry covernet_scenario
  LIBS nlohmann_json::nlohmann_json Threads::Threads
)
