add_library(crater_sim
  scene_schema.cpp
  scene_parser.cpp
  derived_parameters.cpp
  two_grain_collision.cpp
  engine.cpp
  engine_2d.cpp
  engine_3d.cpp
  lammps_data.cpp
  data_file_intruder.cpp
  lammps_input_script.cpp
  run_setup.cpp
  run_log.cpp
  impact_run.cpp
  bed_preparation.cpp
  random_packing.cpp
  bed_hash.cpp
  interrupt.cpp
  fork_guard.cpp
  csv_series.cpp
  brick_share.cpp
)
target_link_libraries(crater_sim PUBLIC tomlplusplus::tomlplusplus OpenMP::OpenMP_CXX)

# The MPI domain decomposition (brick_decomposition.hpp): apart from crater_sim, so that the
# engine itself needs no MPI.
add_library(crater_parallel brick_decomposition.cpp decomposed_engine.cpp)
target_link_libraries(crater_parallel PUBLIC crater_sim MPI::MPI_C)
# the C API only (Open MPI's mpi.h pulls in its C++ bindings otherwise, which MPI::MPI_C does not link)
target_compile_definitions(crater_parallel PUBLIC OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
