// Displacement: an arrow from each grain's centre along its displacement from the
// pre-impact reference, magnified (length = magnify |u|, default 40 as in the study),
// coloured by |u| in metres, above faint grains; optionally only inside a region.
#include <cmath>

#include "render/arrow_glyph.hpp"
#include "render/colour_scale.hpp"
#include "render/view.hpp"

namespace crater {

namespace {

class DisplacementView final : public View {
 public:
  DisplacementView(const RenderOptions& o, int dimension)
      : View(o, dimension, false,
             "displacement x" + std::to_string(static_cast<int>(std::lround(o.magnify)))),
        table_(make_lookup_table(ColourMap::viridis)),
        grains_(make_solid_table(0.88, 0.88, 0.88), dimension == 2),
        arrows_(table_, dimension == 2) {
    renderer_->AddActor(grains_.actor());
    renderer_->AddActor(arrows_.actor());
    add_colour_bar(table_, "|u| (m)");
  }

 private:
  bool inside(const FrameGeometry& g, const double* x) const {
    if (!options_.has_region()) return true;
    const double h = x[g.horizontal], v = x[g.vertical];
    return h >= options_.region_h0 && h <= options_.region_h1 && v >= options_.region_v0 && v <= options_.region_v1;
  }

  void draw(const Snapshot& s, const FrameGeometry& g) override {
    fill_grains(grains_, s, g, nullptr);
    const std::size_t n = s.particle_count();
    double lift[3];
    toward_camera(g, 1.5 * g.d_p, lift);
    arrows_.set_offset(lift[0], lift[1], lift[2]);
    arrows_.clear();
    double largest = 0;
    if (s.displacement.size() >= 3 * n) {
      double normal[3] = {0, 0, 0};
      normal[g.depth] = ViewCamera::toward_camera(g);
      arrows_.reserve(3 * n);
      for (std::size_t i = 0; i < n; ++i) {
        if (!g.visible[i] || s.kind[i] != ParticleKind::grain) continue;
        const double* x = &s.position[3 * i];
        if (!inside(g, x)) continue;
        const double* u = &s.displacement[3 * i];
        const double size = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
        largest = std::max(largest, size);
        const double arrow[3] = {options_.magnify * u[0], options_.magnify * u[1], options_.magnify * u[2]};
        add_arrow(arrows_, x, arrow, normal, 0.06 * g.d_p, 0.6 * g.d_p, size);
      }
    }
    arrows_.commit();
    table_->SetTableRange(0, largest > 0 ? largest : 1.0);
  }

  vtkSmartPointer<vtkLookupTable> table_;
  SphereLayer grains_;
  StickLayer arrows_;
};

}  // namespace

std::unique_ptr<View> make_displacement_view(const RenderOptions& o, int dimension) {
  return std::make_unique<DisplacementView>(o, dimension);
}

}  // namespace crater
