# Google Benchmark suite: kernel benchmarks and the whole RK3 step (how to run them and the figures: perf/RESULTS.md).
find_package(benchmark REQUIRED)
add_executable(pbxshock_bench bench_main.cpp bench_kernels.cpp bench_step.cpp bench_materials.cpp bench_multi_material.cpp bench_refined.cpp)
target_link_libraries(pbxshock_bench PRIVATE pbxshock_lib benchmark::benchmark)
# The multi-material benchmark reads the shipped corner deck and writes its setup files here.
target_compile_definitions(pbxshock_bench PRIVATE PBX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           PBX_BENCH_OUTPUT="${CMAKE_CURRENT_BINARY_DIR}/bench_output")
# Per-kernel wall times through the Kokkos Tools interface (perf/kernel_timer.cpp).
add_library(pbx_kernel_timer SHARED kernel_timer.cpp)
