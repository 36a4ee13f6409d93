# Benchmarks (Google Benchmark, Debian libbenchmark-dev). Build with -DSTALK_BUILD_BENCH=ON and
# run build/bench/stalk_bench; figures go in docs/performance.md.
find_package(benchmark REQUIRED)
add_executable(stalk_bench bench_build.cpp bench_engine.cpp bench_kernels.cpp)
target_link_libraries(stalk_bench PRIVATE stalk::lib benchmark::benchmark_main stalk_warnings)
target_compile_definitions(stalk_bench PRIVATE STALK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
