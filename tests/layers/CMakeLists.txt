# The layers hold (cmake/CovernetLayers.cmake, docs/architecture.md).
#
# layer_probe_*: a one-line file compiled with one layer's include root. The
# allowed probe must build; each upward probe must fail to compile, and the
# test passes only if the compiler names the header it could not find.
set(PROBE_DIR ${CMAKE_CURRENT_BINARY_DIR}/probes)

# layer_probe(<case> <layer> <header> <ALLOWED|FORBIDDEN>)
function(layer_probe case layer header expectation)
  set(probe ${PROBE_DIR}/${case}.cpp)
  file(WRITE ${probe} "#include \"${header}\"\n")
  add_library(layer_probe_${case} OBJECT EXCLUDE_FROM_ALL ${probe})
  target_link_libraries(layer_probe_${case} PRIVATE ${layer})
  add_test(NAME layers_${case}
    COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target layer_probe_${case})
  if(expectation STREQUAL "FORBIDDEN")
    string(REPLACE "." "\\." header_pattern "${header}")
    set_tests_properties(layers_${case} PROPERTIES
      PASS_REGULAR_EXPRESSION "${header_pattern}: No such file or directory")
  endif()
  set_tests_properties(layers_${case} PROPERTIES LABELS "layers" TIMEOUT 300)
endfunction()

layer_probe(dtn_sees_step covernet_dtn core/dtn/dtn_node.hpp ALLOWED)
layer_probe(area_sees_relay covernet_area area/area_mission.hpp ALLOWED)
# The cycle of old (dtn_node.hpp -> agents/agent.hpp -> messages.hpp -> dtn/bundle.hpp) is gone:
# the step protocol sees no DTN.
layer_probe(step_cannot_see_dtn covernet_step core/dtn/dtn_node.hpp FORBIDDEN)
layer_probe(dtn_cannot_see_area covernet_dtn area/area_scenario.hpp FORBIDDEN)
layer_probe(core_mission_cannot_see_area covernet_mission area/area_scenario.hpp FORBIDDEN)
layer_probe(dds_cannot_see_ropeway covernet_dds ropeway/ropeway_mission.hpp FORBIDDEN)
layer_probe(dds_cannot_see_area covernet_dds area/mission_summary.hpp FORBIDDEN)
layer_probe(ropeway_cannot_see_area covernet_ropeway area/area_scenario.hpp FORBIDDEN)
layer_probe(area_cannot_see_its_process covernet_area area/process/area_agent_process.hpp FORBIDDEN)
layer_probe(planner_cannot_see_mission covernet_scatter_planner core/mission/fault.hpp FORBIDDEN)
# The interface every kind implements sees no kind; the registry above them sees each.
layer_probe(process_cannot_see_a_kind covernet_process area/area_scenario.hpp FORBIDDEN)
layer_probe(kinds_see_each_kind covernet_kinds scatter/process/scatter_kind.hpp ALLOWED)
# The key material is OpenSSL only: no Fast DDS header, no mission.
layer_probe(security_cannot_see_dds covernet_security dds/topic_names.hpp FORBIDDEN)
layer_probe(security_cannot_see_area covernet_security area/area_scenario.hpp FORBIDDEN)
# Outside common/dds nothing includes Fast DDS: not the other layers, not the
# thin mains, not the front door, not the tests (a test of what Fast DDS
# accepts goes through dds::Participant, as the processes do).
set(NO_FAST_DDS_DIRS "")
foreach(dir core area ropeway scatter security kinds process web)
  list(APPEND NO_FAST_DDS_DIRS ${PROJECT_SOURCE_DIR}/common/${dir})
endforeach()
foreach(dir agents gateway ground_station deploy tests)
  list(APPEND NO_FAST_DDS_DIRS ${PROJECT_SOURCE_DIR}/${dir})
endforeach()
add_test(NAME layers_only_dds_includes_fast_dds
  COMMAND ${CMAKE_COMMAND} "-DSOURCE=${NO_FAST_DDS_DIRS}" -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_fast_dds.cmake)
set_tests_properties(layers_only_dds_includes_fast_dds PROPERTIES LABELS "layers")

# Every #include "<folder>/..." in common/ names a folder its layer declares
# (also catches header-only uses, and relative paths that would bypass the roots).
add_test(NAME layers_includes_follow_the_graph
  COMMAND ${CMAKE_COMMAND} -DGRAPH=${CMAKE_BINARY_DIR}/layers/graph.txt
          -DSOURCE=${PROJECT_SOURCE_DIR}/common -P ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.cmake)
set_tests_properties(layers_includes_follow_the_graph PROPERTIES LABELS "layers")

# `covernet sim` and `covernet run` reach every kind through the registry: a
# new kind is a folder and a registration, not an edit of the front door.
set(FRONT_DOOR ${PROJECT_SOURCE_DIR}/deploy/cli)
add_test(NAME layers_sim_and_run_name_no_kind
  COMMAND ${CMAKE_COMMAND} -DGRAPH=${CMAKE_BINARY_DIR}/layers/graph.txt
          "-DFILES=${FRONT_DOOR}/commands/sim_command.cpp;${FRONT_DOOR}/commands/run_command.cpp;${FRONT_DOOR}/launch/launch_plan.cpp;${FRONT_DOOR}/launch/launch_plan.hpp;${FRONT_DOOR}/launch/sim_options.cpp;${FRONT_DOOR}/launch/sim_options.hpp"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_front_door.cmake)
set_tests_properties(layers_sim_and_run_name_no_kind PROPERTIES LABELS "layers")
