# Synthetic frames shared by the output tests and the output benchmark.
add_library(crater_synthetic_frame STATIC synthetic_frame.cpp)
target_link_libraries(crater_synthetic_frame PUBLIC crater_sim)

# Size and write time of run.h5 and the VTU series (docs/output.md).
add_executable(output_bench output_bench.cpp)
target_link_libraries(output_bench PRIVATE crater_io crater_synthetic_frame)
