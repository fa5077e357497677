# Google Benchmark suite: kernel benchmarks and the whole RK3 step (perf/README.md).
find_package(benchmark REQUIRED)
add_executable(pbxshock_bench bench_main.cpp bench_kernels.cpp bench_step.cpp bench_materials.cpp)
target_link_libraries(pbxshock_bench PRIVATE pbxshock_lib benchmark::benchmark)
