# The fuzz targets (tests/fuzz/fuzz_*.cpp) built with the normal compiler and a
# small driver instead of libFuzzer: each fuzz_replay_<target> ctest feeds
# every committed corpus and crash input of tests/fuzz/corpus/<target>/ to the
# same LLVMFuzzerTestOneInput, so CI replays them on every build. The fuzzing
# itself is tests/fuzz/run_fuzz.sh (docs/fuzzing.md); each fuzz_mutate_<target>
# ctest runs InputMutator's plain mutational fuzzing on the same target for
# kMutateSeconds, so CI fuzzes every target on every run without clang.
set(FUZZ_DIR ${PROJECT_SOURCE_DIR}/tests/fuzz)

# The driver is compiled once for the four targets (CI builds them on every run).
add_library(fuzz_replay_driver OBJECT fuzz_replay_main.cpp input_mutator.cpp)
covernet_target_options(fuzz_replay_driver)

# A minute of mutational fuzzing in all. A fixed seed, so a finding in CI is
# the same sequence of inputs by hand; explore with other seeds (docs/fuzzing.md).
set(FUZZ_MUTATE_SECONDS 15 CACHE STRING "Seconds of mutational fuzzing per target in fuzz_mutate_* ctests")
set(FUZZ_MUTATE_SEED 1 CACHE STRING "Seed of the fuzz_mutate_* ctests")

# fuzz_replay(<target> <libraries>...)
function(fuzz_replay target)
  add_executable(fuzz_replay_${target} ${FUZZ_DIR}/fuzz_${target}.cpp)
  target_link_libraries(fuzz_replay_${target} PRIVATE fuzz_replay_driver ${ARGN})
  covernet_target_options(fuzz_replay_${target})
  set_target_properties(fuzz_replay_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  add_test(NAME fuzz_replay_${target} COMMAND fuzz_replay_${target} ${FUZZ_DIR}/corpus/${target})
  set_tests_properties(fuzz_replay_${target} PROPERTIES LABELS "fuzz" TIMEOUT 120)
  add_test(NAME fuzz_mutate_${target}
    COMMAND fuzz_replay_${target} --mutate-for ${FUZZ_MUTATE_SECONDS} --seed ${FUZZ_MUTATE_SEED}
      ${FUZZ_DIR}/corpus/${target})
  set_tests_properties(fuzz_mutate_${target} PROPERTIES LABELS "fuzz" TIMEOUT 300)
endfunction()

fuzz_replay(scenario covernet_area covernet_ropeway covernet_scatter)
fuzz_replay(points_csv covernet_ropeway_planner)
fuzz_replay(event_log covernet_dashboard)
fuzz_replay(envelope covernet_dds)

# The mutational pass must be able to fail: a planted bug is found and its
# input written out (fuzz-crash-<seed>) within the time given.
add_executable(fuzz_replay_planted_bug planted_bug_target.cpp)
target_link_libraries(fuzz_replay_planted_bug PRIVATE fuzz_replay_driver)
covernet_target_options(fuzz_replay_planted_bug)
set_target_properties(fuzz_replay_planted_bug PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
add_test(NAME fuzz_mutate_finds_a_planted_bug
  COMMAND bash -c "rm -f fuzz-crash-3 && ! \"$0\" --mutate-for 60 --seed 3 \"$1\" && grep -c 1e400 fuzz-crash-3"
    $<TARGET_FILE:fuzz_replay_planted_bug> ${FUZZ_DIR}/corpus/scenario)
set_tests_properties(fuzz_mutate_finds_a_planted_bug PROPERTIES LABELS "fuzz" TIMEOUT 120)
