# Field agents, one process each: sensing UAVs (SN), gateway UAVs (GN), scatter drones (UAV),
# rope cameras.
add_executable(covernet-sn sn_main.cpp)
add_executable(covernet-gn gn_main.cpp)
add_executable(covernet-uav uav_main.cpp)
add_executable(covernet-rope-camera rope_camera_main.cpp)
foreach(target covernet-sn covernet-gn covernet-uav covernet-rope-camera)
  target_link_libraries(${target} PRIVATE covernet_kinds)
  covernet_target_options(${target})
endforeach()
