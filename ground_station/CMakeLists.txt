# The ground station: MSCR online, report log, timeline.
add_executable(covernet-ground-station ground_station_main.cpp)
target_link_libraries(covernet-ground-station PRIVATE covernet_kinds)
covernet_target_options(covernet-ground-station)
