// Velocity: grains coloured by speed (m/s, colour bar 0 .. fastest grain of the frame) with
// black arrows along v, length 2 D_p at the fastest grain; grains slower than 2% of it get
// no arrow (they would be dots).
#include <cmath>

#include "render/arrow_glyph.hpp"
#include "render/colour_scale.hpp"
#include "render/grain_quantities.hpp"
#include "render/view.hpp"

namespace crater {

namespace {

class VelocityView final : public View {
 public:
  VelocityView(const RenderOptions& o, int dimension)
      : View(o, dimension, false, "velocity"),
        table_(make_lookup_table(ColourMap::viridis)),
        grains_(table_, dimension == 2),
        arrows_(make_solid_table(0, 0, 0), dimension == 2) {
    renderer_->AddActor(grains_.actor());
    renderer_->AddActor(arrows_.actor());
    add_colour_bar(table_, "|v| (m/s)");
  }

 private:
  void draw(const Snapshot& s, const FrameGeometry& g) override {
    grain_speed(s, speed_);
    double fastest = 0;
    for (std::size_t i = 0; i < speed_.size(); ++i)
      if (s.kind[i] == ParticleKind::grain && g.visible[i]) fastest = std::max(fastest, double(speed_[i]));
    table_->SetTableRange(0, fastest > 0 ? fastest : 1.0);
    fill_grains(grains_, s, g, speed_.data());

    double lift[3];
    toward_camera(g, 1.5 * g.d_p, lift);
    arrows_.set_offset(lift[0], lift[1], lift[2]);
    arrows_.clear();
    if (fastest > 0 && s.velocity.size() >= 3 * s.particle_count()) {
      double normal[3] = {0, 0, 0};
      normal[g.depth] = ViewCamera::toward_camera(g);
      const double scale = 2 * g.d_p / fastest;  // s: metres of arrow per m/s
      arrows_.reserve(3 * s.particle_count());
      for (std::size_t i = 0; i < speed_.size(); ++i) {
        if (s.kind[i] != ParticleKind::grain || !g.visible[i] || speed_[i] < 0.02 * fastest) continue;
        const double* v = &s.velocity[3 * i];
        const double arrow[3] = {scale * v[0], scale * v[1], scale * v[2]};
        add_arrow(arrows_, &s.position[3 * i], arrow, normal, 0.04 * g.d_p, 0.5 * g.d_p, 0.0);
      }
    }
    arrows_.commit();
  }

  vtkSmartPointer<vtkLookupTable> table_;
  SphereLayer grains_;
  StickLayer arrows_;
  std::vector<float> speed_;
};

}  // namespace

std::unique_ptr<View> make_velocity_view(const RenderOptions& o, int dimension) {
  return std::make_unique<VelocityView>(o, dimension);
}

}  // namespace crater
