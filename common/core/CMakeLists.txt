# The shared mechanisms, pure C++ with no DDS: one static library per folder,
# each seeing only the folders it declares (cmake/CovernetLayers.cmake).
# Bottom-up: a folder may use only those added before it.
add_subdirectory(io)
add_subdirectory(geometry)
add_subdirectory(scenario)
add_subdirectory(plot)
add_subdirectory(mscr)
add_subdirectory(step)
add_subdirectory(dtn)
add_subdirectory(coverage)
add_subdirectory(lockstep)
add_subdirectory(mission)
add_subdirectory(relay)
add_subdirectory(dashboard)
