# covernet_scenario: validating YAML reading, scenario errors, value ranges and sweeps.
covernet_layer(NAME covernet_scenario DIR core/scenario
  SOURCES
    file_readability.cpp
    scenario_sweep.cpp
    value_range.cpp
    yaml_reader.cpp
  DEPS covernet_io
  LIBS yaml-cpp
)
