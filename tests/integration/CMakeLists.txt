# Multi-process DDS tests. Every test that starts DDS runs inside netns_run.sh (private
# network namespace with only loopback, private /dev/shm), never in the root namespace.
set(NETNS_RUN ${CMAKE_CURRENT_SOURCE_DIR}/netns_run.sh)

add_executable(covernet-dds-probe-writer probe_writer.cpp)
add_executable(covernet-dds-probe-reader probe_reader.cpp)
add_executable(covernet-rogue-clock rogue_clock.cpp)
add_executable(covernet-rogue-participant rogue_participant.cpp)
add_executable(covernet-rogue-sender rogue_sender.cpp)
foreach(probe covernet-dds-probe-writer covernet-dds-probe-reader covernet-rogue-clock covernet-rogue-participant
        covernet-rogue-sender)
  target_link_libraries(${probe} PRIVATE covernet_dds CLI11::CLI11)
  covernet_target_options(${probe})
endforeach()

foreach(case delivery late_reader killed_reader sigkill_shm_cleanup)
  add_test(NAME dds_probe_${case}
    COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/dds_probe_test.sh ${case}
            $<TARGET_FILE:covernet-dds-probe-writer> $<TARGET_FILE:covernet-dds-probe-reader>)
  set_tests_properties(dds_probe_${case} PROPERTIES LABELS "dds;integration" TIMEOUT 60 RUN_SERIAL TRUE)
  if(COVERNET_SANITIZE)
    # libfastrtps 2.9 itself deletes an RTPSReader through the wrong type (not our code).
    set_tests_properties(dds_probe_${case} PROPERTIES ENVIRONMENT "ASAN_OPTIONS=new_delete_type_mismatch=0")
  endif()
endforeach()

# Area missions over DDS: `run` equals `sim` byte for byte (the correctness anchor),
# on three of the paper's nine scenarios and on small ones, one with 30 % emulated
# loss on the links, one whose GN has a new leg every step (it must still end
# when every report is in).
set(AREA_SCENARIOS ${CMAKE_CURRENT_SOURCE_DIR}/scenarios)
add_test(NAME area_run_equals_sim
  COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/area_run_test.sh equals-sim ${CMAKE_BINARY_DIR}/bin
          ${PROJECT_SOURCE_DIR}/deploy/scenarios/area-xy-full.yaml
          ${PROJECT_SOURCE_DIR}/deploy/scenarios/area-bfs-mobile.yaml
          ${PROJECT_SOURCE_DIR}/deploy/scenarios/area-eddy-fixed.yaml
          ${AREA_SCENARIOS}/small-bfs-mobile.yaml
          ${AREA_SCENARIOS}/small-eddy-fixed.yaml
          ${AREA_SCENARIOS}/small-xy-mobile-loss30.yaml
          ${AREA_SCENARIOS}/tiny-side1-mobile.yaml)
# gn.count > 1 (covernet's multi-GN extension): 16 SNs and 2 GNs, 20 agent processes.
add_test(NAME area_run_gn_count_equals_sim
  COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/area_run_test.sh gn-count ${CMAKE_BINARY_DIR}/bin
          ${PROJECT_SOURCE_DIR}/deploy/scenarios/area-swarm-16sn-2gn.yaml)
add_test(NAME area_run_realtime
  COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/area_run_test.sh realtime ${CMAKE_BINARY_DIR}/bin
          ${AREA_SCENARIOS}/small-xy-mobile-loss30.yaml)
# Links' packet_loss and bandwidth without --netns: modelled delays, run = sim.
add_test(NAME area_run_transport_model
  COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/area_run_test.sh transport-model ${CMAKE_BINARY_DIR}/bin
          ${AREA_SCENARIOS}/small-xy-mobile-packet-loss30.yaml
          ${AREA_SCENARIOS}/small-xy-mobile-outage-bandwidth.yaml)
add_test(NAME area_run_child_dies
  COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/area_run_test.sh child-dies ${CMAKE_BINARY_DIR}/bin
          ${PROJECT_SOURCE_DIR}/deploy/scenarios/area-bfs-fixed.yaml)
add_test(NAME area_run_damaged_store
  COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/area_run_test.sh damaged-store ${CMAKE_BINARY_DIR}/bin
          ${PROJECT_SOURCE_DIR}/deploy/scenarios/area-xy-mobile.yaml)
add_test(NAME area_run_restart
  COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/area_run_test.sh restart ${CMAKE_BINARY_DIR}/bin
          ${PROJECT_SOURCE_DIR}/deploy/scenarios/area-xy-mobile.yaml)
# Scatter missions over DDS: every drop recorded, and run equals sim, with two drones,
# also when a drone and the ground station are killed and restarted (faults).
add_test(NAME scatter_run_equals_sim
  COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/scatter_run_test.sh ${CMAKE_BINARY_DIR}/bin
          ${AREA_SCENARIOS}/small-scatter-two-drones.yaml
          ${PROJECT_SOURCE_DIR}/deploy/scenarios/scatter-two-drones.yaml
          ${AREA_SCENARIOS}/small-scatter-faults.yaml)
set_tests_properties(scatter_run_equals_sim PROPERTIES LABELS "dds;integration" TIMEOUT 120 RUN_SERIAL TRUE)
if(COVERNET_SANITIZE)
  set_tests_properties(scatter_run_equals_sim PROPERTIES ENVIRONMENT "ASAN_OPTIONS=new_delete_type_mismatch=0")
endif()
# Ropeway missions over DDS: one covernet-rope-camera per rope, run equals sim;
# a camera killed for good is detected by DDS liveliness and its points stay covered.
add_test(NAME ropeway_run_equals_sim
  COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/ropeway_run_test.sh ${CMAKE_BINARY_DIR}/bin
          ${AREA_SCENARIOS}/small-ropeway.yaml)
add_test(NAME ropeway_run_camera_killed
  COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/ropeway_run_test.sh ${CMAKE_BINARY_DIR}/bin
          ${AREA_SCENARIOS}/small-ropeway-kill.yaml)
# Both kinds with one network namespace per process (`covernet run --netns`).
add_test(NAME ropeway_run_netns
  COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/ropeway_run_test.sh --netns ${CMAKE_BINARY_DIR}/bin
          ${AREA_SCENARIOS}/small-ropeway.yaml)
add_test(NAME scatter_run_netns
  COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/scatter_run_test.sh --netns ${CMAKE_BINARY_DIR}/bin
          ${AREA_SCENARIOS}/small-scatter-two-drones.yaml)
set_tests_properties(ropeway_run_equals_sim ropeway_run_camera_killed ropeway_run_netns scatter_run_netns PROPERTIES
  LABELS "dds;integration" TIMEOUT 120 RUN_SERIAL TRUE)
if(COVERNET_SANITIZE)
  set_tests_properties(ropeway_run_equals_sim ropeway_run_camera_killed ropeway_run_netns scatter_run_netns PROPERTIES
    ENVIRONMENT "ASAN_OPTIONS=new_delete_type_mismatch=0")
endif()
# Faults from the scenario (kill -9 and restart of GN, gateway, ground station; a
# frozen SN) and a 200 s GN-gateway outage: nothing lost or counted twice, run = sim.
add_test(NAME fault_run_kill_restart
  COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/fault_run_test.sh faults ${CMAKE_BINARY_DIR}/bin
          ${AREA_SCENARIOS}/small-faults.yaml)
add_test(NAME fault_run_realtime_kill
  COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/fault_run_test.sh realtime-kill ${CMAKE_BINARY_DIR}/bin
          ${AREA_SCENARIOS}/small-faults.yaml ${AREA_SCENARIOS}/small-ropeway-kill.yaml)
# Real time ends when the mission is done; its ack timeouts follow the measured
# round trips (retransmissions under 1 % loss-free); --restart in real time.
add_test(NAME realtime_run_ends
  COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/realtime_run_test.sh ends ${CMAKE_BINARY_DIR}/bin
          ${AREA_SCENARIOS}/small-bfs-mobile.yaml 50)
add_test(NAME realtime_run_restart
  COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/realtime_run_test.sh restart ${CMAKE_BINARY_DIR}/bin
          ${AREA_SCENARIOS}/small-bfs-mobile.yaml 50)
# Emulated 30 % loss in real time over 8 seeds at rates 50 and 100: retransmissions
# per delivery match the loss model (1/(1-p)^2 - 1 per lossy hop), not the rate.
add_test(NAME realtime_loss_retransmissions
  COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/realtime_loss_test.sh ${CMAKE_BINARY_DIR}/bin
          ${AREA_SCENARIOS}/small-xy-mobile-loss30.yaml ${AREA_SCENARIOS}/small-bfs-mobile.yaml 8 50 100)
add_test(NAME fault_run_realtime_freeze
  COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/fault_run_test.sh realtime-freeze ${CMAKE_BINARY_DIR}/bin
          ${AREA_SCENARIOS}/small-freeze.yaml)
add_test(NAME fault_run_outage
  COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/fault_run_test.sh outage ${CMAKE_BINARY_DIR}/bin
          ${AREA_SCENARIOS}/small-outage.yaml ${AREA_SCENARIOS}/small-bfs-mobile.yaml)
# 64 SNs, 67 processes: the largest mission of the CI (run == sim, every report delivered once).
add_test(NAME swarm_run_equals_sim
  COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/area_run_test.sh swarm ${CMAKE_BINARY_DIR}/bin
          ${AREA_SCENARIOS}/swarm-64sn.yaml)
set(AREA_RUN_TESTS area_run_equals_sim swarm_run_equals_sim area_run_gn_count_equals_sim area_run_realtime
    area_run_transport_model area_run_child_dies area_run_restart area_run_damaged_store
    fault_run_kill_restart fault_run_realtime_kill fault_run_realtime_freeze fault_run_outage
    realtime_run_ends realtime_run_restart realtime_loss_retransmissions)
set_tests_properties(${AREA_RUN_TESTS} PROPERTIES LABELS "dds;integration" TIMEOUT 240)
# 67 processes on two cores: alone, so that no other test's load makes a
# live agent's DDS liveliness lapse (the test fails on any such loss).
set_tests_properties(swarm_run_equals_sim PROPERTIES RUN_SERIAL TRUE)
# Two DDS missions at once would share the two cores with each other's barriers.
set_tests_properties(${AREA_RUN_TESTS} PROPERTIES RUN_SERIAL TRUE)
if(COVERNET_SANITIZE)
  # libfastrtps 2.9 itself deletes an RTPSReader through the wrong type (not our code).
  set_tests_properties(${AREA_RUN_TESTS} PROPERTIES ENVIRONMENT "ASAN_OPTIONS=new_delete_type_mismatch=0")
endif()
# 18 real-time runs, sequential: 6.5 minutes on the 2-core machine at load 15-18 (9-35 s a run).
set_tests_properties(realtime_loss_retransmissions PROPERTIES LABELS "dds;integration;long" TIMEOUT 1200)

# The dashboard: its HTTP API during and after a mission (curl), and the page
# itself in Debian's headless chromium (playwright-core from tests/e2e).
add_test(NAME dashboard_api
  COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/dashboard_api_test.sh ${CMAKE_BINARY_DIR}/bin
          ${AREA_SCENARIOS}/small-bfs-mobile.yaml)
add_test(NAME dashboard_e2e_browser
  COMMAND ${NETNS_RUN} ${PROJECT_SOURCE_DIR}/tests/e2e/dashboard_e2e_test.sh ${CMAKE_BINARY_DIR}/bin
          ${AREA_SCENARIOS}/small-xy-mobile-loss30.yaml ${CMAKE_BINARY_DIR}/test-output/dashboard_e2e)
add_test(NAME dashboard_e2e_browser_scatter
  COMMAND ${NETNS_RUN} ${PROJECT_SOURCE_DIR}/tests/e2e/dashboard_e2e_test.sh ${CMAKE_BINARY_DIR}/bin
          ${AREA_SCENARIOS}/small-scatter-two-drones.yaml ${CMAKE_BINARY_DIR}/test-output/dashboard_e2e_scatter)
# A ropeway run with a camera killed for good: H1-H5, C_u, cameras and the dead one on the page.
add_test(NAME dashboard_e2e_browser_ropeway
  COMMAND ${NETNS_RUN} ${PROJECT_SOURCE_DIR}/tests/e2e/dashboard_e2e_test.sh ${CMAKE_BINARY_DIR}/bin
          ${AREA_SCENARIOS}/small-ropeway-kill.yaml ${CMAKE_BINARY_DIR}/test-output/dashboard_e2e_ropeway)
# `covernet run --netns` with real packet loss: the page opened at the launcher's relay
# into the station's namespace streams live, and shows each link's measured figures.
add_test(NAME dashboard_e2e_browser_netns
  COMMAND ${NETNS_RUN} ${PROJECT_SOURCE_DIR}/tests/e2e/dashboard_e2e_test.sh ${CMAKE_BINARY_DIR}/bin
          ${AREA_SCENARIOS}/small-xy-mobile-packet-loss30.yaml ${CMAKE_BINARY_DIR}/test-output/dashboard_e2e_netns --netns)
set_tests_properties(dashboard_e2e_browser_netns PROPERTIES LABELS "dds;integration;e2e;netns" TIMEOUT 300
  RUN_SERIAL TRUE)
set_tests_properties(dashboard_api PROPERTIES LABELS "dds;integration" TIMEOUT 120 RUN_SERIAL TRUE)
set_tests_properties(dashboard_e2e_browser dashboard_e2e_browser_scatter dashboard_e2e_browser_ropeway PROPERTIES
  LABELS "dds;integration;e2e" TIMEOUT 180 RUN_SERIAL TRUE)

# `covernet run --netns`: one namespace per process, 30 % real packet loss on
# SN-GN and GN-gateway, then a bandwidth cap and a real outage: timeline equal
# to sim, nothing left behind.
add_test(NAME area_run_netns_packet_loss
  COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/netns_mode_test.sh ${CMAKE_BINARY_DIR}/bin
          ${AREA_SCENARIOS}/small-xy-mobile-packet-loss30.yaml
          ${AREA_SCENARIOS}/small-xy-mobile-outage-bandwidth.yaml)
set_tests_properties(area_run_netns_packet_loss PROPERTIES LABELS "dds;integration;netns" TIMEOUT 240
  RUN_SERIAL TRUE)
if(COVERNET_SANITIZE)
  set_tests_properties(area_run_netns_packet_loss PROPERTIES ENVIRONMENT "ASAN_OPTIONS=new_delete_type_mismatch=0")
endif()

# docs/deploy.md "Several machines", drilled with one namespace per machine: the
# shipped profiles, env file and systemd units' ExecStart lines give sim's timeline.
add_test(NAME deploy_several_hosts
  COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/several_hosts_test.sh ${CMAKE_BINARY_DIR}/bin
          ${PROJECT_SOURCE_DIR} ${AREA_SCENARIOS}/small-bfs-mobile.yaml)
set_tests_properties(deploy_several_hosts PROPERTIES LABELS "dds;integration;netns" TIMEOUT 180 RUN_SERIAL TRUE)
# The same drill as docs/security.md deploys a secure mission: exported
# bundles per machine, initial peers instead of the Discovery Server, the
# clock's `run --no-spawn --secure`.
add_test(NAME deploy_several_hosts_secure
  COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/several_hosts_test.sh ${CMAKE_BINARY_DIR}/bin
          ${PROJECT_SOURCE_DIR} ${AREA_SCENARIOS}/small-bfs-mobile.yaml --secure)
set_tests_properties(deploy_several_hosts_secure PROPERTIES LABELS "dds;integration;netns;security" TIMEOUT 180 RUN_SERIAL TRUE)

# The multi-host drill (docs/deploy.md "Host plans"): `covernet run --netns
# --hosts` places the processes on four namespace "machines" of a host plan,
# with a Discovery Server; run == sim, every report delivered once, nothing left.
# CI-sized: 64 SNs and 4 GNs (70 agents); the 256-SN mission (262 processes)
# runs too long for CI's budget on two cores (label `long`, docs/testing.md).
add_test(NAME hosts_plan_64sn
  COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/hosts_plan_test.sh ${CMAKE_BINARY_DIR}/bin
          ${PROJECT_SOURCE_DIR}/deploy/scenarios/area-swarm-64sn-4gn.yaml
          ${AREA_SCENARIOS}/hosts-4-machines-64sn.yaml ${AREA_SCENARIOS}/large-split16.yaml)
set_tests_properties(hosts_plan_64sn PROPERTIES LABELS "dds;integration;netns" TIMEOUT 240 RUN_SERIAL TRUE)
add_test(NAME hosts_plan_256sn
  COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/hosts_plan_test.sh ${CMAKE_BINARY_DIR}/bin
          ${AREA_SCENARIOS}/swarm-256sn-4gn.yaml ${AREA_SCENARIOS}/hosts-4-machines-256sn.yaml)
set_tests_properties(hosts_plan_256sn PROPERTIES LABELS "dds;integration;netns;long" TIMEOUT 1200 RUN_SERIAL TRUE)
if(COVERNET_SANITIZE)
  set_tests_properties(hosts_plan_64sn hosts_plan_256sn PROPERTIES ENVIRONMENT "ASAN_OPTIONS=new_delete_type_mismatch=0")
endif()

# `covernet run` killed with SIGKILL mid-mission: no agent (nor, with --netns,
# the Discovery Server, nor any process in the run's namespaces) outlives it.
add_test(NAME run_launcher_killed
  COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/launcher_killed_test.sh ${CMAKE_BINARY_DIR}/bin
          ${PROJECT_SOURCE_DIR}/deploy/scenarios/area-bfs-mobile.yaml)
add_test(NAME run_launcher_killed_netns
  COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/launcher_killed_test.sh --netns ${CMAKE_BINARY_DIR}/bin
          ${PROJECT_SOURCE_DIR}/deploy/scenarios/area-bfs-mobile.yaml)
# 240 s: at load 77 on the two cores the --netns case took 68 s (5 s idle).
set_tests_properties(run_launcher_killed PROPERTIES LABELS "dds;integration" TIMEOUT 240 RUN_SERIAL TRUE)
set_tests_properties(run_launcher_killed_netns PROPERTIES LABELS "dds;integration;netns" TIMEOUT 240
  RUN_SERIAL TRUE)
# A mission too large for one host (16 x 16 SNs: 260 processes) is refused with
# exit 2 before anything starts, with and without --netns; `covernet sim` runs it.
add_test(NAME run_refuses_too_large_for_one_host
  COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/one_host_limit_test.sh ${CMAKE_BINARY_DIR}/bin
          ${AREA_SCENARIOS}/large-split16.yaml)
set_tests_properties(run_refuses_too_large_for_one_host PROPERTIES LABELS "dds;integration" TIMEOUT 360
  RUN_SERIAL TRUE)
# Plain mode: a rogue participant forging and replaying clock ticks and step
# reports at every step neither hangs nor stops the mission (docs/security.md).
add_test(NAME run_rogue_clock_rejected
  COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/rogue_clock_test.sh ${CMAKE_BINARY_DIR}/bin
          $<TARGET_FILE:covernet-rogue-clock> ${AREA_SCENARIOS}/small-eddy-fixed.yaml
          sn0,sn1,sn2,sn3,gn0,gateway,ground_station)
set_tests_properties(run_rogue_clock_rejected PROPERTIES LABELS "dds;integration;security" TIMEOUT 180
  RUN_SERIAL TRUE)
# Plain mode: a rogue named sn0 sends gn0 forged envelopes under the (sender,
# seq) pairs sn0 uses next, before sn0 does; gn0 takes only what the clock
# vouched for, and the run equals sim (docs/security.md).
add_test(NAME run_rogue_sender_unvouched
  COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/rogue_sender_test.sh ${CMAKE_BINARY_DIR}/bin
          $<TARGET_FILE:covernet-rogue-sender> ${AREA_SCENARIOS}/small-eddy-fixed.yaml sn0 gn0)
set_tests_properties(run_rogue_sender_unvouched PROPERTIES LABELS "dds;integration;security" TIMEOUT 180
  RUN_SERIAL TRUE)
# Four more participants under sn0's name fill the places of its first envelopes to gn0.
add_test(NAME run_rogue_sender_flood_first_contact
  COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/rogue_sender_test.sh ${CMAKE_BINARY_DIR}/bin
          $<TARGET_FILE:covernet-rogue-sender> ${AREA_SCENARIOS}/small-eddy-fixed.yaml sn0 gn0 4)
set_tests_properties(run_rogue_sender_flood_first_contact PROPERTIES LABELS "dds;integration;security" TIMEOUT 180
  RUN_SERIAL TRUE)
if(COVERNET_SANITIZE)
  set_tests_properties(run_launcher_killed run_launcher_killed_netns PROPERTIES
    ENVIRONMENT "ASAN_OPTIONS=new_delete_type_mismatch=0")
endif()

# DDS Security and the sender check (docs/security.md, "Threat model"): a rogue
# participant (no certificate, another CA's, sn0's) against a secure small
# mission and an impostor against a plain one, each equal to sim; and a capture
# on the --netns bridge that sees a report's coordinates in plain mode only.
foreach(case attacks capture)
  add_test(NAME secure_run_${case}
    COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/secure_run_test.sh ${case} ${CMAKE_BINARY_DIR}/bin
            $<TARGET_FILE:covernet-rogue-participant> ${AREA_SCENARIOS}/small-bfs-mobile.yaml)
endforeach()
set_tests_properties(secure_run_attacks secure_run_capture PROPERTIES LABELS "dds;integration;security" TIMEOUT 240
  RUN_SERIAL TRUE)
set_tests_properties(secure_run_capture PROPERTIES LABELS "dds;integration;security;netns")
if(COVERNET_SANITIZE)
  set_tests_properties(secure_run_attacks secure_run_capture PROPERTIES ENVIRONMENT "ASAN_OPTIONS=new_delete_type_mismatch=0")
endif()
