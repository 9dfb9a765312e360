# The key material of DDS Security (common/security): init's folder, the
# checks of a process's files against each fault, the signed documents
# against the `openssl` command.
find_program(COVERNET_OPENSSL_PROGRAM openssl)
if(NOT COVERNET_OPENSSL_PROGRAM)
  set(COVERNET_OPENSSL_PROGRAM /usr/bin/openssl)  # the test says it is missing
endif()
add_executable(covernet_security_tests
  test_domain_range.cpp
  test_governance_document.cpp
  test_key_material.cpp
  test_new_file.cpp
  test_permissions_document.cpp
  test_process_files.cpp
  test_smime_document.cpp
)
target_link_libraries(covernet_security_tests PRIVATE covernet_security GTest::gtest_main GTest::gmock)
target_compile_definitions(covernet_security_tests PRIVATE COVERNET_OPENSSL_BIN="${COVERNET_OPENSSL_PROGRAM}")
covernet_target_options(covernet_security_tests)
set_target_properties(covernet_security_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
gtest_discover_tests(covernet_security_tests)

# Fast DDS 2.9 takes init's folder through covernet's DDS layer: secure
# participants, granted and refused endpoints. Starts participants, so it
# runs inside netns_run.sh.
add_executable(covernet_security_fastdds_tests test_fastdds_acceptance.cpp)
target_link_libraries(covernet_security_fastdds_tests PRIVATE covernet_dds covernet_security GTest::gtest_main)
covernet_target_options(covernet_security_fastdds_tests)
set_target_properties(covernet_security_fastdds_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
add_test(NAME security_fastdds_acceptance
  COMMAND ${PROJECT_SOURCE_DIR}/tests/integration/netns_run.sh $<TARGET_FILE:covernet_security_fastdds_tests>)
set_tests_properties(security_fastdds_acceptance PROPERTIES LABELS dds TIMEOUT 120)
