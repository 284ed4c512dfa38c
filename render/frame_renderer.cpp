#include "render/frame_renderer.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include <vtkTextProperty.h>

namespace crater {

FrameRenderer::FrameRenderer(const RenderOptions& options, const FrameLabels& labels)
    : options_(options), labels_(labels), context_(options.width, options.height) {}

FrameRenderer::~FrameRenderer() {
  // Views hold GL resources: release them while the context is current.
  context_.make_current();
  views_.clear();
}

void FrameRenderer::build(int dimension) {
  dimension_ = dimension;
  vtkGenericOpenGLRenderWindow* window = context_.window();
  window->SetNumberOfLayers(2);
  const auto n = static_cast<double>(options_.views.size());
  for (std::size_t k = 0; k < options_.views.size(); ++k) {
    auto view = make_view(options_.views[k], options_, dimension);
    view->renderer()->SetViewport(static_cast<double>(k) / n, 0.0, static_cast<double>(k + 1) / n, 1.0);
    view->renderer()->SetLayer(0);
    window->AddRenderer(view->renderer());
    views_.push_back(std::move(view));
  }
  // Overlay: transparent, on top, text only.
  overlay_ = vtkSmartPointer<vtkRenderer>::New();
  overlay_->SetLayer(1);
  overlay_->InteractiveOff();
  overlay_->SetViewport(0, 0, 1, 1);
  overlay_->PreserveColorBufferOn();
  overlay_->PreserveDepthBufferOn();  // text only, drawn without the depth test: no 1080p depth clear
  const bool dark = options_.views.size() == 1 && options_.views[0] == ViewKind::photoelastic;
  const double c = dark ? 1.0 : 0.0;
  title_ = vtkSmartPointer<vtkTextActor>::New();
  title_->SetInput(labels_.title.c_str());
  title_->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  title_->GetPositionCoordinate()->SetValue(0.5, 0.965);
  title_->GetTextProperty()->SetJustificationToCentered();
  title_->GetTextProperty()->SetVerticalJustificationToCentered();
  title_->GetTextProperty()->SetFontSize(options_.font_px(28));
  title_->GetTextProperty()->BoldOn();
  title_->GetTextProperty()->SetColor(c, c, c);
  clock_ = vtkSmartPointer<vtkTextActor>::New();
  clock_->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  clock_->GetPositionCoordinate()->SetValue(0.5, 0.02);
  clock_->GetTextProperty()->SetJustificationToCentered();
  clock_->GetTextProperty()->SetFontSize(options_.font_px(24));
  clock_->GetTextProperty()->SetColor(c, c, c);
  // Views may differ in background (photoelastic is black): a translucent box behind the
  // overlay text keeps it readable on either.
  for (vtkTextActor* t : {title_.Get(), clock_.Get()}) {
    t->GetTextProperty()->SetBackgroundColor(1 - c, 1 - c, 1 - c);
    t->GetTextProperty()->SetBackgroundOpacity(0.75);
  }
  overlay_->AddActor2D(title_);
  overlay_->AddActor2D(clock_);
  window->AddRenderer(overlay_);
}

FirstFrameFraming FrameRenderer::framing() const {
  FirstFrameFraming f;
  f.dimension = dimension_;
  f.region = {options_.region_h0, options_.region_h1, options_.region_v0, options_.region_v1};
  for (const auto& view : views_) f.views.push_back(view->camera().bed_framing());
  return f;
}

void FrameRenderer::adopt(const FirstFrameFraming& f) {
  if (dimension_) throw std::logic_error("FrameRenderer::adopt: a frame was drawn already");
  if (f.dimension == 0) return;
  if (f.views.size() != options_.views.size())
    throw std::runtime_error("render: the saved framing has " + std::to_string(f.views.size()) + " views, the video " +
                             std::to_string(options_.views.size()));
  context_.make_current();
  if (options_.bottom_fraction > 0) {
    options_.region_h0 = f.region[0];
    options_.region_h1 = f.region[1];
    options_.region_v0 = f.region[2];
    options_.region_v1 = f.region[3];
  }
  build(f.dimension);
  for (std::size_t k = 0; k < views_.size(); ++k) views_[k]->camera().set_bed_framing(f.views[k]);
}

void FrameRenderer::render(const Snapshot& s) {
  if (s.dimension != 2 && s.dimension != 3) throw std::runtime_error("render: snapshot dimension must be 2 or 3");
  context_.make_current();
  if (!dimension_) {
    if (options_.bottom_fraction > 0) {
      // Resolve "the bottom of the bed" once, from the first frame, into a fixed region.
      compute_frame_geometry(s, options_.slab, geometry_);
      options_.region_h0 = s.box_lo[geometry_.horizontal];
      options_.region_h1 = s.box_hi[geometry_.horizontal];
      options_.region_v0 = geometry_.wall;
      options_.region_v1 = geometry_.wall + options_.bottom_fraction * (geometry_.bed_top - geometry_.wall);
    }
    build(s.dimension);
  }
  if (s.dimension != dimension_) throw std::runtime_error("render: snapshot dimension changed between frames");
  compute_frame_geometry(s, options_.slab, geometry_);
  const double aspect =
      static_cast<double>(options_.width) / static_cast<double>(options_.views.size()) / options_.height;
  for (auto& view : views_) view->update(s, geometry_, aspect);
  // Milliseconds for the impact itself, seconds for long runs (pouring, settling).
  const bool seconds = std::abs(s.time) >= 1.0;
  const double t = seconds ? s.time : s.time * 1e3;
  const char* unit = seconds ? "s" : "ms";
  if (labels_.has_impact)
    std::snprintf(clock_text_, sizeof clock_text_, "t = %.6g %s    V0/V_a = %.4g    B = %.3g", t, unit,
                  labels_.v0_over_va, labels_.b);
  else
    std::snprintf(clock_text_, sizeof clock_text_, "t = %.6g %s", t, unit);
  clock_->SetInput(clock_text_);
  context_.window()->Render();
  context_.read_rgb(rgb_);
}

}  // namespace crater
