# Field agents, one process each: sensing UAVs (SN) and gateway UAVs (GN).
add_executable(covernet-sn sn_main.cpp)
add_executable(covernet-gn gn_main.cpp)
foreach(target covernet-sn covernet-gn)
  target_link_libraries(${target} PRIVATE covernet_process)
  covernet_target_options(${target})
endforeach()
