# The mission-kind registry (common/kinds/): every kind registered once, each
# shipped scenario handed to the kind it names, each kind's plan.
add_executable(covernet_kinds_tests test_mission_kind_registry.cpp)
target_include_directories(covernet_kinds_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/core)
target_link_libraries(covernet_kinds_tests PRIVATE covernet_kinds GTest::gtest_main)
target_compile_definitions(covernet_kinds_tests PRIVATE COVERNET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
covernet_target_options(covernet_kinds_tests)
set_target_properties(covernet_kinds_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
gtest_discover_tests(covernet_kinds_tests)
