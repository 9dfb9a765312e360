# The dashboard's HTTP layer against a real socket on loopback (no DDS).
add_executable(covernet_web_tests test_dashboard_server.cpp)
target_link_libraries(covernet_web_tests PRIVATE covernet_web GTest::gtest_main GTest::gmock)
covernet_target_options(covernet_web_tests)
set_target_properties(covernet_web_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
gtest_discover_tests(covernet_web_tests)
