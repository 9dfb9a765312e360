# `covernet`: the front door. commands/ holds one file pair per subcommand,
# launch/ what starts and supervises a run (launch plan, process group, fault
# injector), netns/ the private network namespaces (addresses, topology, nft
# loss rules, Fast DDS profiles, link heartbeat). It names no mission kind for
# sim and run: those go through the registry (common/kinds/).
# Includes are rooted here: "commands/...", "launch/...", "netns/...".
# The launcher's parts that need no DDS (--netns addresses, namespaces, nft rules,
# Fast DDS profiles; child processes, the process group, its supervision and fault
# injection, the one-host process limit), shared with the unit tests in tests/cli.
add_library(covernet_cli_netns STATIC
  netns/link_heartbeat.cpp
  netns/netns_fastdds_profile.cpp
  netns/netns_plan.cpp
  netns/netns_session.cpp
  netns/netns_topology.cpp
  netns/packet_loss_rules.cpp
  netns/planned_host_links.cpp
  launch/child_process.cpp
  launch/dashboard_relay.cpp
  launch/fault_injector.cpp
  launch/host_plan.cpp
  launch/local_discovery_server.cpp
  launch/one_host_limit.cpp
  launch/process_group.cpp
  launch/run_supervisor.cpp
  launch/secure_run.cpp
  launch/system_tool.cpp
)
target_include_directories(covernet_cli_netns PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(covernet_cli_netns PUBLIC covernet_area covernet_security yaml-cpp)
covernet_target_options(covernet_cli_netns)

add_executable(covernet
  commands/coverage_command.cpp
  commands/experiment_command.cpp
  commands/figure_command.cpp
  commands/figure_ropes_command.cpp
  commands/plan_ropes_command.cpp
  commands/plan_scatter_command.cpp
  commands/replay_command.cpp
  commands/run_command.cpp
  commands/security_command.cpp
  commands/security_export_command.cpp
  commands/sim_command.cpp
  launch/dashboard_options.cpp
  launch/launch_plan.cpp
  launch/progress_line.cpp
  launch/shm_janitor.cpp
  launch/sim_options.cpp
  main.cpp
)
target_link_libraries(covernet PRIVATE covernet_cli_netns covernet_kinds covernet_area covernet_ropeway covernet_scatter
  covernet_coverage covernet_dds covernet_process covernet_security covernet_web CLI11::CLI11 spdlog::spdlog nlohmann_json::nlohmann_json yaml-cpp)
covernet_target_options(covernet)
