# Layers, bottom-up (docs/architecture.md): core/ the shared mechanisms (no
# DDS); the mission kinds area/, ropeway/, scatter/ (each with its planner or
# agents, scenario, wiring, outputs, dashboard feed); dds/ the only code that
# includes Fast DDS (knows no mission kind); web/ the dashboard's HTTP server;
# security/ the key material of DDS Security (OpenSSL, no DDS, no mission);
# process/ what every agent process shares; <kind>/process/ each kind's agent
# bodies; kinds/ the one list of kinds an agent process dispatches on.
include(${PROJECT_SOURCE_DIR}/cmake/CovernetLayers.cmake)
add_subdirectory(core)
add_subdirectory(ropeway/planner)
add_subdirectory(scatter/planner)
add_subdirectory(area)
add_subdirectory(ropeway)
add_subdirectory(scatter)
add_subdirectory(security)
add_subdirectory(dds)
add_subdirectory(web)
add_subdirectory(process)
add_subdirectory(area/process)
add_subdirectory(ropeway/process)
add_subdirectory(scatter/process)
add_subdirectory(kinds)
covernet_layers_link()
