add_executable(benchPairPasses benchPairPasses.C)
target_link_libraries(benchPairPasses PRIVATE swfSph benchmark::benchmark)
# ctest only checks that the benchmark runs (timing never decides a test).
add_test(NAME bench_pairPasses_runs COMMAND benchPairPasses --benchmark_min_time=0.01 --benchmark_filter=/4096)
