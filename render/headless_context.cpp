#include "render/headless_context.hpp"

#include <stdexcept>

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <vtkAutoInit.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLRenderWindow.h>

// Register VTK's OpenGL implementations (render window, text, 2D context device for
// charts) for every program that makes a HeadlessContext, whatever its own CMake says.
VTK_MODULE_INIT(vtkRenderingOpenGL2);
VTK_MODULE_INIT(vtkRenderingFreeType);
VTK_MODULE_INIT(vtkRenderingContextOpenGL2);

namespace crater {

bool glew_without_glx_linked();

namespace {

[[noreturn]] void fail(const char* step) {
  char code[32];
  std::snprintf(code, sizeof code, " (EGL error 0x%04x)", static_cast<unsigned>(eglGetError()));
  throw std::runtime_error(std::string("headless OpenGL: ") + step + code);
}

// VTK asks the embedding code (us) to make the context current, whether it is current,
// and whether it supports OpenGL / is direct; callData points at the answer.
struct CallbackData {
  EGLDisplay display;
  EGLContext context;
};

void on_make_current(vtkObject*, unsigned long, void* client, void*) {
  auto* c = static_cast<CallbackData*>(client);
  eglMakeCurrent(c->display, EGL_NO_SURFACE, EGL_NO_SURFACE, c->context);
}
void on_is_current(vtkObject*, unsigned long, void* client, void* call) {
  auto* c = static_cast<CallbackData*>(client);
  *static_cast<bool*>(call) = eglGetCurrentContext() == c->context;
}
void on_yes_int(vtkObject*, unsigned long, void*, void* call) { *static_cast<int*>(call) = 1; }

// Only to read VTK's own record of whether its GL set-up (glewInit included) succeeded.
class HeadlessRenderWindow : public vtkGenericOpenGLRenderWindow {
 public:
  static HeadlessRenderWindow* New();
  vtkTypeMacro(HeadlessRenderWindow, vtkGenericOpenGLRenderWindow)
  bool opengl_initialised() const { return this->Initialized && this->GlewInitValid; }
};
vtkStandardNewMacro(HeadlessRenderWindow);

}  // namespace

HeadlessContext::HeadlessContext(int width, int height) : width_(width), height_(height) {
  if (!glew_without_glx_linked()) throw std::logic_error("glewInit wrapper missing");
  auto get_platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!get_platform_display) fail("eglGetPlatformDisplayEXT is not available");
  EGLDisplay display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (display == EGL_NO_DISPLAY) fail("no surfaceless Mesa display");
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor)) fail("eglInitialize");
  display_ = display;
  if (!eglBindAPI(EGL_OPENGL_API)) fail("eglBindAPI(OpenGL)");

  // VTK draws into its own framebuffer objects, so the config's colour/depth buffers are
  // never used: any OpenGL-capable config will do, or none (EGL_KHR_no_config_context).
  const EGLint config_attributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config = EGL_NO_CONFIG_KHR;
  EGLint config_count = 0;
  if (!eglChooseConfig(display, config_attributes, &config, 1, &config_count) || config_count < 1)
    config = EGL_NO_CONFIG_KHR;

  // VTK 9.1 needs OpenGL 3.2 core at least; llvmpipe gives 4.5.
  const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 2,
                                       EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                       EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attributes);
  if (context == EGL_NO_CONTEXT) fail("eglCreateContext(OpenGL 3.2 core)");
  context_ = context;
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) fail("eglMakeCurrent (surfaceless)");

  window_ = vtkSmartPointer<HeadlessRenderWindow>::New();
  auto* data = new CallbackData{display, context};
  auto add = [&](unsigned long event, void (*fn)(vtkObject*, unsigned long, void*, void*)) {
    vtkNew<vtkCallbackCommand> cb;
    cb->SetCallback(fn);
    cb->SetClientData(data);
    window_->AddObserver(event, cb);
  };
  add(vtkCommand::WindowMakeCurrentEvent, on_make_current);
  add(vtkCommand::WindowIsCurrentEvent, on_is_current);
  add(vtkCommand::WindowSupportsOpenGLEvent, on_yes_int);
  add(vtkCommand::WindowIsDirectEvent, on_yes_int);
  callback_data_ = data;

  window_->SetOwnContext(false);
  // There is no default framebuffer: VTK draws into its own framebuffer objects and we
  // read pixels back from them, so nothing is blitted to "the screen".
  window_->SetFrameBlitModeToNoBlit();
  window_->SetSize(width, height);
  window_->SetScreenSize(width, height);
  window_->SetMapped(true);
  window_->SetIsDirect(true);
  window_->SetSupportsOpenGL(true);
  window_->SetIsCurrent(true);
  window_->SetReadyForRendering(true);
  window_->SetMultiSamples(0);
  // No swap: VTK would then copy its render framebuffer into its display framebuffer at the
  // end of every Render(), a 1080p blit that llvmpipe does as a full-screen draw (3 ms);
  // read_rgb reads the render framebuffer itself.
  window_->SwapBuffersOff();
  pixels_ = vtkSmartPointer<vtkUnsignedCharArray>::New();
}

HeadlessContext::~HeadlessContext() {
  if (window_) {
    make_current();
    window_->Finalize();
    window_ = nullptr;
  }
  auto display = static_cast<EGLDisplay>(display_);
  if (display) {
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_) eglDestroyContext(display, static_cast<EGLContext>(context_));
    // eglTerminate is not called: the surfaceless display is shared by every context in
    // the process, and terminating it would break another HeadlessContext still alive.
  }
  delete static_cast<CallbackData*>(callback_data_);
}

void HeadlessContext::make_current() const {
  eglMakeCurrent(static_cast<EGLDisplay>(display_), EGL_NO_SURFACE, EGL_NO_SURFACE,
                 static_cast<EGLContext>(context_));
}

void HeadlessContext::resize(int width, int height) {
  width_ = width;
  height_ = height;
  window_->SetSize(width, height);
  window_->SetScreenSize(width, height);
}

bool HeadlessContext::initialised() const {
  return static_cast<HeadlessRenderWindow*>(window_.Get())->opengl_initialised();
}

int HeadlessContext::gl_major() const {
  int major = 0, minor = 0;
  window_->GetOpenGLVersion(major, minor);
  return major;
}
int HeadlessContext::gl_minor() const {
  int major = 0, minor = 0;
  window_->GetOpenGLVersion(major, minor);
  return minor;
}
std::string HeadlessContext::capabilities() const {
  const char* s = window_->ReportCapabilities();
  return s ? s : "";
}

void HeadlessContext::read_rgb(std::vector<std::uint8_t>& rgb) {
  make_current();
  // RGBA, the framebuffer's own format: Mesa then copies rows, where GL_RGB goes through
  // its per-pixel conversion (1-2 ms more per 1080p frame); the alpha is dropped here, in
  // the same pass that turns the image top row first
  window_->GetRGBACharPixelData(0, 0, width_ - 1, height_ - 1, /*front=*/0, pixels_, /*right=*/0);
  const std::size_t w = static_cast<std::size_t>(width_);
  rgb.resize(w * 3 * static_cast<std::size_t>(height_));
  const std::uint8_t* src = pixels_->GetPointer(0);
  for (int y = 0; y < height_; ++y) {
    const std::uint8_t* s = src + static_cast<std::size_t>(height_ - 1 - y) * w * 4;
    std::uint8_t* d = rgb.data() + static_cast<std::size_t>(y) * w * 3;
    for (std::size_t x = 0; x < w; ++x) { d[3 * x] = s[4 * x]; d[3 * x + 1] = s[4 * x + 1]; d[3 * x + 2] = s[4 * x + 2]; }
  }
}

}  // namespace crater
