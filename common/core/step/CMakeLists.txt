# covernet_step: the step protocol every agent speaks: agent, messages, outbox, bundles, step clock.
covernet_layer(NAME covernet_step DIR core/step
  SOURCES
    bundle.cpp
  DEPS covernet_geometry
  LIBS nlohmann_json::nlohmann_json
)
