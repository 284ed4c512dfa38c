add_executable(crater
  main.cpp
  cmd_info.cpp
  cmd_keys.cpp
)
target_link_libraries(crater PRIVATE crater_sim)
