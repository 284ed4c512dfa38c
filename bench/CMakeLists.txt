# Benchmarks: not run by CTest (timings belong in reports, not in unit tests).
add_library(crater_bench_support STATIC synthetic_bed.cpp)
target_link_libraries(crater_bench_support PUBLIC crater_sim)
add_executable(render_bench render_bench.cpp)
target_link_libraries(render_bench PRIVATE crater_render crater_bench_support)
