# The fuzz targets (tests/fuzz/fuzz_*.cpp) built with the normal compiler and a
# small driver instead of libFuzzer: each fuzz_replay_<target> ctest feeds
# every committed corpus and crash input of tests/fuzz/corpus/<target>/ to the
# same LLVMFuzzerTestOneInput, so CI replays them on every build. The fuzzing
# itself is tests/fuzz/run_fuzz.sh (docs/fuzzing.md).
set(FUZZ_DIR ${PROJECT_SOURCE_DIR}/tests/fuzz)

# The driver is compiled once for the four targets (CI builds them on every run).
add_library(fuzz_replay_driver OBJECT fuzz_replay_main.cpp)
covernet_target_options(fuzz_replay_driver)

# fuzz_replay(<target> <libraries>...)
function(fuzz_replay target)
  add_executable(fuzz_replay_${target} ${FUZZ_DIR}/fuzz_${target}.cpp)
  target_link_libraries(fuzz_replay_${target} PRIVATE fuzz_replay_driver ${ARGN})
  covernet_target_options(fuzz_replay_${target})
  set_target_properties(fuzz_replay_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  add_test(NAME fuzz_replay_${target} COMMAND fuzz_replay_${target} ${FUZZ_DIR}/corpus/${target})
  set_tests_properties(fuzz_replay_${target} PROPERTIES LABELS "fuzz" TIMEOUT 120)
endfunction()

fuzz_replay(scenario covernet_area covernet_ropeway covernet_scatter)
fuzz_replay(points_csv covernet_ropeway_planner)
fuzz_replay(event_log covernet_dashboard)
fuzz_replay(envelope covernet_dds)
