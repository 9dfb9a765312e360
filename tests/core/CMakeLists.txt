add_executable(covernet_core_tests
  test_block_grid.cpp
  test_mscr_accumulator.cpp
)
target_link_libraries(covernet_core_tests PRIVATE covernet_core GTest::gtest_main GTest::gmock)
covernet_target_options(covernet_core_tests)
set_target_properties(covernet_core_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
gtest_discover_tests(covernet_core_tests)
