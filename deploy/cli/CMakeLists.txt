# `covernet`: the front door (offline tools now; launcher with the area mission).
add_executable(covernet
  coverage_command.cpp
  experiment_command.cpp
  fault_injector.cpp
  figure_command.cpp
  launch_plan.cpp
  main.cpp
  plan_scatter_command.cpp
  process_group.cpp
  run_command.cpp
  scatter_run_output.cpp
  shm_janitor.cpp
  sim_command.cpp
  summary_printer.cpp
)
target_link_libraries(covernet PRIVATE covernet_core covernet_dds CLI11::CLI11 spdlog::spdlog
  nlohmann_json::nlohmann_json yaml-cpp)
covernet_target_options(covernet)
