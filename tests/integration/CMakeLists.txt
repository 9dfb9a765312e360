# Multi-process DDS tests. Every test that starts DDS runs inside netns_run.sh (private
# network namespace with only loopback, private /dev/shm), never in the root namespace.
set(NETNS_RUN ${CMAKE_CURRENT_SOURCE_DIR}/netns_run.sh)

add_executable(covernet-dds-probe-writer probe_writer.cpp)
add_executable(covernet-dds-probe-reader probe_reader.cpp)
foreach(probe covernet-dds-probe-writer covernet-dds-probe-reader)
  target_link_libraries(${probe} PRIVATE covernet_dds CLI11::CLI11)
  covernet_target_options(${probe})
endforeach()

foreach(case delivery late_reader sigkill_shm_cleanup)
  add_test(NAME dds_probe_${case}
    COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/dds_probe_test.sh ${case}
            $<TARGET_FILE:covernet-dds-probe-writer> $<TARGET_FILE:covernet-dds-probe-reader>)
  set_tests_properties(dds_probe_${case} PROPERTIES LABELS "dds;integration" TIMEOUT 60)
  if(COVERNET_SANITIZE)
    # libfastrtps 2.9 itself deletes an RTPSReader through the wrong type (not our code).
    set_tests_properties(dds_probe_${case} PROPERTIES ENVIRONMENT "ASAN_OPTIONS=new_delete_type_mismatch=0")
  endif()
endforeach()
