# `covernet`: the front door (offline tools now; launcher with the area mission).
add_executable(covernet
  main.cpp
)
target_link_libraries(covernet PRIVATE covernet_core CLI11::CLI11 spdlog::spdlog)
covernet_target_options(covernet)
