# Benchmarks: not run by CTest (timings belong in reports, not in unit tests).
# Synthetic frames shared by the output tests and the output benchmark.
add_library(crater_synthetic_frame STATIC synthetic_frame.cpp)
target_link_libraries(crater_synthetic_frame PUBLIC crater_sim)

# Size and write time of run.h5 and the VTU series (docs/output.md).
add_executable(output_bench output_bench.cpp)
target_link_libraries(output_bench PRIVATE crater_io crater_synthetic_frame)

# Writing LAMMPS inputs for crater's parameters and running the Debian `lmp`: the
# reference of the parity tests and of the speed comparison.
add_library(crater_lammps_reference STATIC lammps_reference.cpp)
target_link_libraries(crater_lammps_reference PUBLIC crater_sim)

# crater against LAMMPS on the same data file (BENCHMARKS.md table 1).
add_executable(lammps_comparison lammps_comparison.cpp)
target_link_libraries(crater_lammps_reference PUBLIC crater_sim)
target_link_libraries(lammps_comparison PRIVATE crater_lammps_reference crater_sim crater_parallel)

# Cost of a rendered frame (docs/rendering.md) for synthetic beds of reference size.
add_executable(render_bench render_bench.cpp)
target_link_libraries(render_bench PRIVATE crater_render crater_synthetic_frame)

# Cost per step and memory per grain against the grain count (BENCHMARKS.md table 2).
add_executable(cost_growth cost_growth.cpp)
target_link_libraries(cost_growth PRIVATE crater_sim crater_synthetic_frame)
target_compile_definitions(cost_growth PRIVATE CRATER_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
