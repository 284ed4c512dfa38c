#pragma once
// Draws a Snapshot as one picture: the chosen views side by side (one viewport each),
// plus a full-frame overlay with the title, the time, V0/V_a and B. Owns its headless
// context; views are built at the first frame (when the dimension is known).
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
