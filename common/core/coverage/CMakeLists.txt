# covernet_coverage: camera trajectories, exact coverage ratios, H1..H5.
covernet_layer(NAME covernet_coverage DIR core/coverage
  SOURCES
    camera_scenario.cpp
    camera_trajectory.cpp
    coverage_evaluator.cpp
    coverage_functions.cpp
    interval_union.cpp
    quota_coverage.cpp
  DEPS covernet_geometry covernet_scenario
  LIBS nlohmann_json::nlohmann_json
)
