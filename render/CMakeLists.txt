# Off-screen VTK rendering (DESIGN.md section 3): headless EGL context, views, video.
add_library(crater_render STATIC
  headless_context.cpp
  glew_without_glx.cpp
)
find_library(CRATER_EGL_LIBRARY EGL REQUIRED)
target_link_libraries(crater_render PUBLIC crater_sim ${VTK_LIBRARIES} ${CRATER_EGL_LIBRARY} ${CMAKE_DL_LIBS})
# The glewInit wrapper must be in the executable's dynamic symbol table so that VTK's
# call resolves to it before libGLEW's.
target_link_options(crater_render INTERFACE "LINKER:--export-dynamic-symbol=glewInit")
vtk_module_autoinit(TARGETS crater_render MODULES ${VTK_LIBRARIES})
