# Unit tests of the scatter mission (common/scatter/) and its planner (planner/).
add_executable(covernet_scatter_tests
  planner/test_scatter_experiment.cpp
  planner/test_cell_expectation.cpp
  planner/test_lattice_rule.cpp
  planner/test_scatter_gp.cpp
  planner/test_scatter_planner.cpp
  planner/test_scatter_repeated_landing.cpp
  planner/test_scatter_target_chooser.cpp
  planner/test_smi_local.cpp
  planner/test_smi_quadrature.cpp
  test_scatter_dashboard_feed.cpp
  test_scatter_drone_agent.cpp
  test_scatter_mission.cpp
  test_scatter_planner_agent.cpp
  test_replan_latency.cpp
)
target_include_directories(covernet_scatter_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/core)
target_link_libraries(covernet_scatter_tests PRIVATE covernet_scatter GTest::gtest_main GTest::gmock)
covernet_target_options(covernet_scatter_tests)
target_compile_definitions(covernet_scatter_tests PRIVATE COVERNET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(covernet_scatter_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
gtest_discover_tests(covernet_scatter_tests)

# plan-scatter's experiment over 200 seeds, and the SMI rules against the
# cell-by-cell expectation (label long: beyond CI's budget; `make test-long`).
add_executable(covernet_scatter_seed_tests planner/test_scatter_every_seed.cpp planner/test_smi_rule_study.cpp)
target_link_libraries(covernet_scatter_seed_tests PRIVATE covernet_scatter GTest::gtest_main)
covernet_target_options(covernet_scatter_seed_tests)
set_target_properties(covernet_scatter_seed_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
gtest_discover_tests(covernet_scatter_seed_tests PROPERTIES LABELS "long" TIMEOUT 1800)
