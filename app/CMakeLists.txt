add_executable(crater
  main.cpp
  cmd_info.cpp
  cmd_keys.cpp
  cmd_run.cpp
  cmd_prepare.cpp
  run_directory.cpp
  bed_source.cpp
  impact.cpp
  cmd_sweep.cpp
)
target_link_libraries(crater PRIVATE crater_sim crater_io)
