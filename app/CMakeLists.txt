add_executable(crater
  main.cpp
  cmd_info.cpp
  cmd_keys.cpp
)
target_link_libraries(crater PRIVATE crater_sim)

# `crater render`: argument parsing (tested without the readers) and the command itself,
# which reads frames through io/'s open_snapshots(). The command is always compiled; it is
# linked and registered once crater_io exists (the io branch), so that main builds either way.
add_library(crater_render_cli STATIC render_arguments.cpp)
target_link_libraries(crater_render_cli PUBLIC crater_render)
add_library(crater_cmd_render OBJECT cmd_render.cpp)
target_link_libraries(crater_cmd_render PRIVATE crater_render_cli)
if(TARGET crater_io)
  target_sources(crater PRIVATE $<TARGET_OBJECTS:crater_cmd_render>)
  target_link_libraries(crater PRIVATE crater_render_cli crater_io)
  target_compile_definitions(crater PRIVATE CRATER_HAVE_RENDER_COMMAND=1)
endif()
