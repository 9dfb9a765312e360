# covernet_mscr: block grid, incremental MSCR, the ground station's timeline.
covernet_layer(NAME covernet_mscr DIR core/mscr
  SOURCES
    block_grid.cpp
    mscr_accumulator.cpp
    mscr_timeline.cpp
  LIBS nlohmann_json::nlohmann_json
)
