include(GoogleTest)
add_subdirectory(core)
add_subdirectory(area)
add_subdirectory(ropeway)
add_subdirectory(scatter)
add_subdirectory(cli)
add_subdirectory(dds)
add_subdirectory(process)
add_subdirectory(security)
add_subdirectory(kinds)
add_subdirectory(web)
add_subdirectory(integration)
add_subdirectory(interop)
add_subdirectory(layers)
add_subdirectory(fuzz/replay)
if(COVERNET_BENCHMARKS)
  add_subdirectory(bench)
endif()

# A short fuzz pass (tests/fuzz, docs/fuzzing.md): builds the libFuzzer targets
# with clang in a build tree of their own and runs each for 12 s on its
# committed corpus. Off by default (it builds the core again with clang and
# sanitizers): -DCOVERNET_FUZZ_TEST=ON. deploy/install-deps.sh installs clang.
option(COVERNET_FUZZ_TEST "Define the fuzz_short ctest (needs clang++)" OFF)
find_program(COVERNET_CLANGXX clang++)
if(COVERNET_FUZZ_TEST AND COVERNET_CLANGXX)
  add_test(NAME fuzz_short
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzz.sh ${CMAKE_BINARY_DIR}/fuzz 12)
  set_tests_properties(fuzz_short PROPERTIES LABELS "fuzz" TIMEOUT 900)
endif()
