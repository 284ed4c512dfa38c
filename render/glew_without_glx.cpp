// Debian's GLEW is built for GLX only: on an EGL context glewInit() loads every GL entry
// point and then fails with GLEW_ERROR_NO_GLX_DISPLAY because it cannot query GLX, and
// VTK then skips the rest of its context set-up ("GLEW could not be initialized").
// The GL part of the initialisation did succeed, so this wrapper, which interposes the
// library's glewInit (the executable's symbol comes first in the lookup order; CMake
// exports it with --export-dynamic-symbol), forwards to the real one and reports that
// case as GLEW_OK. Any other GLEW error is passed through unchanged.
#include <dlfcn.h>

#include <GL/glew.h>

namespace crater {
// Referenced from HeadlessContext so that a static link always pulls this file in.
bool glew_without_glx_linked() { return true; }
}  // namespace crater

extern "C" GLenum glewInit() {
  using GlewInit = GLenum (*)();
  static const GlewInit real = reinterpret_cast<GlewInit>(dlsym(RTLD_NEXT, "glewInit"));
  if (!real) return GLEW_ERROR_NO_GL_VERSION;
  const GLenum result = real();
  return result == GLEW_ERROR_NO_GLX_DISPLAY ? GLEW_OK : result;
}
