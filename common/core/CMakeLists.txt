add_library(covernet_core STATIC
  block_grid.cpp
  mscr_accumulator.cpp
)
target_include_directories(covernet_core PUBLIC ${PROJECT_SOURCE_DIR}/common)
target_link_libraries(covernet_core PUBLIC yaml-cpp nlohmann_json::nlohmann_json Eigen3::Eigen)
covernet_target_options(covernet_core)
