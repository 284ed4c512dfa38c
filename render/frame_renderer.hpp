#pragma once
// Draws a Snapshot as one picture: the chosen views side by side (one viewport each),
// plus a full-frame overlay with the title, the time, V0/V_a and B. Owns its headless
// context; views are built at the first frame (when the dimension is known).
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>

#include "render/frame_geometry.hpp"
#include "render/frame_labels.hpp"
#include "render/headless_context.hpp"
#include "render/render_options.hpp"
#include "render/view.hpp"

namespace crater {

// What a renderer fixes from the first frame it draws, so that the picture does not jump
// later: each view's bed framing (ViewCamera) and, for a bed-bottom view, its region (m).
// A video continued by a resumed run takes the stopped run's (VideoSink).
struct FirstFrameFraming {
  int dimension = 0;                          // 0: no frame drawn yet
  std::array<double, 4> region{};             // RenderOptions region_h0, h1, v0, v1
  std::vector<std::array<double, 5>> views;   // ViewCamera::bed_framing(), left to right
};

class FrameRenderer {
 public:
  // options must have passed validate().
  FrameRenderer(const RenderOptions& options, const FrameLabels& labels);
  ~FrameRenderer();
  // Renders the frame; afterwards rgb() holds it (width*height*3, top row first).
  void render(const Snapshot& s);
  const std::vector<std::uint8_t>& rgb() const { return rgb_; }
  int width() const { return options_.width; }
  int height() const { return options_.height; }
  HeadlessContext& context() { return context_; }
  // The k-th view (left to right), after the first render(); for tests and tools that
  // map world points to pixels (vtkCoordinate with view(k).renderer()).
  const View& view(std::size_t k) const { return *views_.at(k); }
  // The framing fixed at the first frame; adopt() fixes a saved one before any frame is drawn.
  FirstFrameFraming framing() const;
  void adopt(const FirstFrameFraming& framing);

 private:
  void build(int dimension);

  RenderOptions options_;
  FrameLabels labels_;
  HeadlessContext context_;
  std::vector<std::unique_ptr<View>> views_;
  vtkSmartPointer<vtkRenderer> overlay_;
  vtkSmartPointer<vtkTextActor> title_, clock_;
  FrameGeometry geometry_;
  std::vector<std::uint8_t> rgb_;
  char clock_text_[160] = {};
  int dimension_ = 0;
};

}  // namespace crater
