# Interoperability: Eclipse Cyclone DDS (nothing of covernet's code but the
# IDL) reads a running plain-mode mission's covernet/mscr_status, guarding the
# wire format (XCDR1, final types, the QoS) against silent changes
# (docs/interoperability.md). deploy/install-deps.sh installs cyclonedds-dev
# and cyclonedds-tools (idlc), so a missing package fails the configure step
# rather than skipping the test; -DCOVERNET_INTEROP=OFF leaves it out on purpose.
option(COVERNET_INTEROP "Build and run the Cyclone DDS interoperability test" ON)
if(NOT COVERNET_INTEROP)
  return()
endif()
enable_language(C)
find_package(CycloneDDS REQUIRED)
# Types are final and unkeyed on covernet's side too; saying so keeps idlc quiet.
idlc_generate(TARGET covernet_cyclone_idl FILES ${PROJECT_SOURCE_DIR}/idl/covernet.idl DEFAULT_EXTENSIBILITY final)
add_executable(covernet-cyclone-mscr-reader cyclone_mscr_reader.c)
target_link_libraries(covernet-cyclone-mscr-reader PRIVATE covernet_cyclone_idl CycloneDDS::ddsc)
add_test(NAME interop_cyclone_reads_mscr_status
  COMMAND ${PROJECT_SOURCE_DIR}/tests/integration/netns_run.sh ${CMAKE_CURRENT_SOURCE_DIR}/cyclone_interop_test.sh
          ${CMAKE_BINARY_DIR}/bin $<TARGET_FILE:covernet-cyclone-mscr-reader>
          ${CMAKE_CURRENT_SOURCE_DIR}/cyclonedds-localhost.xml
          ${PROJECT_SOURCE_DIR}/tests/integration/scenarios/small-eddy-fixed.yaml)
set_tests_properties(interop_cyclone_reads_mscr_status PROPERTIES LABELS "dds;integration;interop" TIMEOUT 180 RUN_SERIAL TRUE)
