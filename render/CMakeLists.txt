# Off-screen VTK rendering (DESIGN.md section 3): headless EGL context, views, video.
add_library(crater_render STATIC
  headless_context.cpp
  glew_without_glx.cpp
  render_options.cpp
  frame_geometry.cpp
  colour_scale.cpp
  layer_arrays.cpp
  sphere_layer.cpp
  stick_layer.cpp
  arrow_glyph.cpp
  view_camera.cpp
  scale_bar.cpp
  grain_quantities.cpp
  view.cpp
  force_chain_view.cpp
  displacement_view.cpp
  velocity_view.cpp
  quantity_view.cpp
  photoelastic_view.cpp
  frame_labels.cpp
  frame_renderer.cpp
  png_still.cpp
  ffmpeg_video_writer.cpp
  mp4_concat.cpp
  video_sink.cpp
  render_job.cpp
)
find_library(CRATER_EGL_LIBRARY EGL REQUIRED)
target_link_libraries(crater_render PUBLIC crater_sim ${VTK_LIBRARIES} ${CRATER_EGL_LIBRARY} ${CMAKE_DL_LIBS})
# The glewInit wrapper must be in the executable's dynamic symbol table so that VTK's
# call resolves to it before libGLEW's.
target_link_options(crater_render INTERFACE "LINKER:--export-dynamic-symbol=glewInit")
vtk_module_autoinit(TARGETS crater_render MODULES ${VTK_LIBRARIES})
