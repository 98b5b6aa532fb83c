find_package(benchmark REQUIRED)

# Benchmarks use the public API only: they link rhocop::rhocop as a consumer.
add_executable(rhocop_bench_views views_bench.cpp)
target_link_libraries(rhocop_bench_views PRIVATE rhocop::rhocop benchmark::benchmark_main)
rhocop_set_warnings(rhocop_bench_views)

add_executable(rhocop_bench_cluster cluster_bench.cpp)
target_link_libraries(rhocop_bench_cluster PRIVATE rhocop::rhocop benchmark::benchmark_main)
rhocop_set_warnings(rhocop_bench_cluster)

add_executable(rhocop_bench_global global_bench.cpp)
target_link_libraries(rhocop_bench_global PRIVATE rhocop::rhocop benchmark::benchmark_main)
rhocop_set_warnings(rhocop_bench_global)

add_executable(rhocop_bench_logging logging_bench.cpp)
target_link_libraries(rhocop_bench_logging PRIVATE rhocop::rhocop benchmark::benchmark_main)
rhocop_set_warnings(rhocop_bench_logging)
