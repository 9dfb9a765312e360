# The gateway: relays the field's bundles to the ground station.
add_executable(covernet-gateway gateway_main.cpp)
target_link_libraries(covernet-gateway PRIVATE covernet_kinds)
covernet_target_options(covernet-gateway)
