# covernet_relay: the field gateway agent, shared by the area and ropeway missions.
covernet_layer(NAME covernet_relay DIR core/relay
  SOURCES
    field_gateway.cpp
    gateway_agent.cpp
  DEPS covernet_step covernet_dtn covernet_mission
)
