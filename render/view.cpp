#include "render/view.hpp"

#include <vtkCullerCollection.h>
#include <vtkTextProperty.h>

#include "render/colour_scale.hpp"

namespace crater {

View::View(const RenderOptions& options, int dimension, bool dark_background, const std::string& label)
    : options_(options), dimension_(dimension) {
  renderer_ = vtkSmartPointer<vtkRenderer>::New();
  const double bg = dark_background ? 0.0 : 1.0;
  renderer_->SetBackground(bg, bg, bg);
  renderer_->SetUseFXAA(false);  // pixels carry exact table colours (tests sample them)
  // Layers are point clouds without cells, whose bounds VTK does not compute: the
  // frustum culler would drop them. The camera frames the bed itself.
  renderer_->GetCullers()->RemoveAllItems();
  scale_bar_ = std::make_unique<ScaleBar>(renderer_, dark_background, options_.font_px(18));
  label_ = vtkSmartPointer<vtkTextActor>::New();
  label_->SetInput(label.c_str());
  label_->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  label_->GetPositionCoordinate()->SetValue(0.02, 0.9);
  label_->GetTextProperty()->SetFontSize(options_.font_px(24));
  label_->GetTextProperty()->SetColor(1 - bg, 1 - bg, 1 - bg);
  renderer_->AddActor2D(label_);
  // The intruder: one mid-grey sphere, whatever the view colours grains by.
  intruder_table_ = make_solid_table(0.45, 0.45, 0.5);
  intruder_ = std::make_unique<SphereLayer>(intruder_table_, dimension == 2);
  renderer_->AddActor(intruder_->actor());
}

void View::add_colour_bar(vtkLookupTable* table, const std::string& title) {
  const double* bg = renderer_->GetBackground();
  colour_bar_ = make_colour_bar(table, title, bg[0] < 0.5, options_.font_px(18));
  renderer_->AddActor2D(colour_bar_);
}

vtkLookupTable* View::colour_table() const {
  return colour_bar_ ? vtkLookupTable::SafeDownCast(colour_bar_->GetLookupTable()) : nullptr;
}

void View::toward_camera(const FrameGeometry& g, double distance, double out[3]) const {
  out[0] = out[1] = out[2] = 0;
  const bool perspective = dimension_ == 3 && options_.slab <= 0;
  if (!perspective) out[g.depth] = ViewCamera::toward_camera(g) * distance;
}

void View::fill_grains(SphereLayer& layer, const Snapshot& s, const FrameGeometry& g, const float* scalar) {
  const std::size_t n = s.particle_count();
  std::size_t count = 0;
  for (std::size_t i = 0; i < n; ++i) count += g.visible[i] && s.kind[i] == ParticleKind::grain;
  layer.resize(count);
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!g.visible[i] || s.kind[i] != ParticleKind::grain) continue;
    layer.set(k++, &s.position[3 * i], s.radius[i], scalar ? scalar[i] : 0.0);
  }
  layer.commit();
}

void View::update(const Snapshot& s, const FrameGeometry& g, double aspect) {
  if (g.intruder >= 0) {
    const auto i = static_cast<std::size_t>(g.intruder);
    intruder_->resize(1);
    intruder_->set(0, &s.position[3 * i], s.radius[i], 0.0);
  } else {
    intruder_->resize(0);
  }
  intruder_->commit();
  draw(s, g);
  if (colour_bar_) label_log_decades(colour_bar_);  // the range may have changed in draw()
  const VisibleRect shown = camera_.place(renderer_, s, g, options_, aspect);
  scale_bar_->place(shown, g);
}

std::unique_ptr<View> make_view(ViewKind kind, const RenderOptions& o, int dimension) {
  switch (kind) {
    case ViewKind::force_chains: return make_force_chain_view(o, dimension);
    case ViewKind::displacement: return make_displacement_view(o, dimension);
    case ViewKind::velocity: return make_velocity_view(o, dimension);
    case ViewKind::quantity: return make_quantity_view(o, dimension);
    case ViewKind::photoelastic: return make_photoelastic_view(o, dimension);
  }
  return nullptr;
}

}  // namespace crater
