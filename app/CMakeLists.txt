add_executable(crater
  main.cpp
  cmd_info.cpp
  cmd_keys.cpp
  cmd_analyze.cpp
)
target_link_libraries(crater PRIVATE crater_sim crater_analysis)
# The frame reader (open_snapshots) lives in io/; until it is built, `crater analyze`
# says that anisotropy and the dissipation map need it instead of failing to link.
if(TARGET crater_io)
  target_link_libraries(crater PRIVATE crater_io)
  target_compile_definitions(crater PRIVATE CRATER_HAVE_FRAME_READER=1)
endif()
