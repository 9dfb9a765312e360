# Unit tests of the ropeway mission (common/ropeway/) and its planner (planner/).
add_executable(covernet_ropeway_tests
  planner/test_centre_index.cpp
  planner/test_kmeans_cluster_bound.cpp
  planner/test_kmeans_planner.cpp
  planner/test_monitoring_points_csv.cpp
  planner/test_nearest_point_index.cpp
  planner/test_plan_checker.cpp
  planner/test_plan_metrics.cpp
  planner/test_point_grid.cpp
  planner/test_proposed_planner.cpp
  planner/test_rope_schedule.cpp
  planner/test_seed_distances.cpp
  planner/test_ropeway_maps.cpp
  planner/test_ropeway_pinned_plans.cpp
  planner/test_ropeway_property.cpp
  planner/test_ropeway_reproduction.cpp
  test_rope_camera_agent.cpp
  test_ropeway_dashboard_feed.cpp
  test_ropeway_mission.cpp
)
target_include_directories(covernet_ropeway_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/core)
target_link_libraries(covernet_ropeway_tests PRIVATE covernet_ropeway GTest::gtest_main GTest::gmock)
covernet_target_options(covernet_ropeway_tests)
target_compile_definitions(covernet_ropeway_tests PRIVATE COVERNET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(covernet_ropeway_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
gtest_discover_tests(covernet_ropeway_tests)
