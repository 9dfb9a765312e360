# `covernet`: the front door (offline tools now; launcher with the area mission).
# The launcher's parts that need no DDS (--netns addresses, nft rules, Fast DDS
# profiles; the process group and its supervision), shared with the unit tests in tests/cli.
add_library(covernet_cli_netns STATIC
  link_heartbeat.cpp
  netns_fastdds_profile.cpp
  netns_plan.cpp
  packet_loss_rules.cpp
  process_group.cpp
  run_supervisor.cpp
)
target_include_directories(covernet_cli_netns PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(covernet_cli_netns PUBLIC covernet_core)
covernet_target_options(covernet_cli_netns)

add_executable(covernet
  area_run_output.cpp
  coverage_command.cpp
  dashboard_options.cpp
  experiment_command.cpp
  fault_injector.cpp
  figure_command.cpp
  figure_ropes_command.cpp
  launch_plan.cpp
  main.cpp
  netns_session.cpp
  netns_topology.cpp
  plan_ropes_command.cpp
  plan_scatter_command.cpp
  replay_command.cpp
  ropeway_run_output.cpp
  run_command.cpp
  scatter_run_output.cpp
  sim_options.cpp
  shm_janitor.cpp
  sim_command.cpp
  summary_printer.cpp
  system_tool.cpp
)
target_link_libraries(covernet PRIVATE covernet_cli_netns covernet_core covernet_dds covernet_web CLI11::CLI11 spdlog::spdlog
  nlohmann_json::nlohmann_json yaml-cpp)
covernet_target_options(covernet)
