add_executable(covernet-bench
  bench_bundle_store.cpp
  bench_clock_mac.cpp
  bench_coverage.cpp
  bench_main.cpp
  bench_mscr.cpp
  bench_ropeway.cpp
  bench_scatter.cpp
  bench_scatter_greedy.cpp
)
target_link_libraries(covernet-bench PRIVATE covernet_dds covernet_dtn covernet_coverage covernet_mscr covernet_ropeway_planner covernet_ropeway covernet_scatter_planner benchmark::benchmark)
covernet_target_options(covernet-bench)

# The local SMI's truncation against the exact expectation (docs/BENCHMARKS.md).
add_executable(smi-truncation-study smi_truncation_study.cpp)
target_link_libraries(smi-truncation-study PRIVATE covernet_scatter_planner)
covernet_target_options(smi-truncation-study)
