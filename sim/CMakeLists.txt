add_library(crater_sim
  scene_schema.cpp
  scene_parser.cpp
  derived_parameters.cpp
  two_grain_collision.cpp
  engine.cpp
  engine_2d.cpp
  engine_3d.cpp
  lammps_data.cpp
  run_setup.cpp
  run_log.cpp
  impact_run.cpp
  bed_preparation.cpp
  bed_hash.cpp
  interrupt.cpp
  csv_series.cpp
)
target_link_libraries(crater_sim PUBLIC tomlplusplus::tomlplusplus OpenMP::OpenMP_CXX)
