#pragma once
// An OpenGL context without an X server, for VTK: Mesa EGL on the surfaceless platform
// (software llvmpipe), made current and handed to a vtkGenericOpenGLRenderWindow that
// renders into its own off-screen framebuffer (DESIGN.md section 3).
//
// Use:
//   crater::HeadlessContext ctx(1920, 1080);
//   ctx.window()->AddRenderer(renderer);          // or a vtkContextView's renderer
//   ctx.window()->Render();
//   ctx.read_rgb(pixels);                         // width*height*3 bytes, top row first
// Charts: vtkContextView::SetRenderWindow(ctx.window()), then Render() and read_rgb().
//
// One context per thread; the window lives as long as the HeadlessContext. Throws
// std::runtime_error naming the EGL/GL step that failed.
#include <cstdint>
#include <string>
#include <vector>

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

namespace crater {

class HeadlessContext {
 public:
  HeadlessContext(int width, int height);
  ~HeadlessContext();
  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;

  vtkGenericOpenGLRenderWindow* window() const { return window_; }
  int width() const { return width_; }
  int height() const { return height_; }
  void resize(int width, int height);

  // Makes this context current on the calling thread (VTK does so itself before drawing).
  void make_current() const;
  // True once VTK has initialised its OpenGL state on this context (GLEW included).
  bool initialised() const;
  // OpenGL version of the context and VTK's capability report (vendor, renderer, version),
  // after the first Render().
  int gl_major() const;
  int gl_minor() const;
  std::string capabilities() const;

  // The last rendered frame as rgb24, rows top to bottom (the order video and PNG want);
  // resizes `rgb` to width*height*3 (no allocation once it has that size).
  void read_rgb(std::vector<std::uint8_t>& rgb);

 private:
  void* display_ = nullptr;   // EGLDisplay
  void* context_ = nullptr;   // EGLContext
  void* callback_data_ = nullptr;  // what the VTK window callbacks need
  int width_ = 0, height_ = 0;
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
  vtkSmartPointer<vtkUnsignedCharArray> pixels_;  // scratch: GL rows come bottom-up
};

}  // namespace crater
