// Force chains: every contact as a stick between the two grain centres (or from the centre
// to the wall), radius proportional to f/<f> of the frame (the study's Fig. 2(e),(f)),
// coloured by f/<f> on a log scale up to the frame's strongest contact, above faint grains. 3D: the whole bed (grains omitted: they would hide the chains) or the
// slab through the intruder axis (grains of the slab beneath).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "render/colour_scale.hpp"
#include "render/stick_layer.hpp"
#include "render/view.hpp"

namespace crater {

namespace {

// Stick radius = kRadiusPerMean * D_p * f/<f>, so a chain at the mean force is 0.3 D_p wide;
// f/<f> above kMaxRatio is drawn at kMaxRatio, 0.9 D_p wide: under an intruder most contacts
// carry many times the mean, and wider sticks merged into one dark region there. The colour
// tells the strong chains apart instead: f/<f> from kColourBottom to the frame's largest on
// a log scale, so that nothing saturates where the chains are strongest.
constexpr double kRadiusPerMean = 0.15;
constexpr double kMaxRatio = 3.0;
constexpr double kColourBottom = 0.1;

double contact_force(const Snapshot& s, std::size_t c) {
  double f2 = 0;
  for (int k = 0; k < 3; ++k) {
    const double f = s.force_normal[3 * c + k] + s.force_tangential[3 * c + k];
    f2 += f * f;
  }
  return std::sqrt(f2);
}

class ForceChainView final : public View {
 public:
  ForceChainView(const RenderOptions& o, int dimension)
      : View(o, dimension, false, "force chains"),
        table_(make_lookup_table(ColourMap::inferno)),
        grains_(make_solid_table(0.86, 0.86, 0.86), dimension == 2),
        chains_(table_, dimension == 2) {
    // Reverse inferno so that weak contacts are light (near the faint grains) and strong dark.
    table_->SetRampToLinear();
    const int n = table_->GetNumberOfTableValues();
    for (int i = 0; i < n / 2; ++i) {
      double a[4], b[4];
      table_->GetTableValue(i, a);
      table_->GetTableValue(n - 1 - i, b);
      table_->SetTableValue(i, b);
      table_->SetTableValue(n - 1 - i, a);
    }
    draw_grains_ = !(dimension == 3 && o.slab <= 0);
    if (draw_grains_) renderer_->AddActor(grains_.actor());
    renderer_->AddActor(chains_.actor());
    table_->SetScaleToLog10();
    add_colour_bar(table_, "f/<f>");
  }

 private:
  void draw(const Snapshot& s, const FrameGeometry& g) override {
    if (draw_grains_) fill_grains(grains_, s, g, nullptr);
    // each contact's |f| once per frame: its mean, the strongest, then the sticks
    const std::size_t m = s.contact_count();
    force_.resize(m);
    double sum = 0, largest = 0;
    for (std::size_t c = 0; c < m; ++c) {
      force_[c] = contact_force(s, c);
      sum += force_[c];
      largest = std::max(largest, force_[c]);
    }
    const double mean = m ? sum / static_cast<double>(m) : 0.0;
    const double strongest = mean > 0 ? largest / mean : 0.0;
    table_->SetTableRange(kColourBottom, std::max(strongest, 10 * kColourBottom));

    double lift[3];
    toward_camera(g, 2.5 * g.d_p, lift);
    chains_.set_offset(lift[0], lift[1], lift[2]);
    chains_.clear();
    chains_.reserve(m);
    if (mean > 0) {
      for (std::size_t c = 0; c < m; ++c) {
        const double f = force_[c];
        const double ratio = f / mean;
        if (ratio < options_.threshold || !(f > 0)) continue;
        const auto i = static_cast<std::size_t>(s.contact_i[c]);
        const double* a = &s.position[3 * i];
        double b[3];
        if (s.contact_j[c] == kWallIndex) {
          b[0] = a[0]; b[1] = a[1]; b[2] = a[2];
          b[g.vertical] = g.wall;
          if (!g.visible[i]) continue;
        } else {
          const auto j = static_cast<std::size_t>(s.contact_j[c]);
          if (!g.visible[i] || !g.visible[j]) continue;
          double d[3];
          g.minimum_image(s, a, &s.position[3 * j], d);
          for (int k = 0; k < 3; ++k) b[k] = a[k] + d[k];
        }
        chains_.add(a, b, kRadiusPerMean * g.d_p * std::min(ratio, kMaxRatio), ratio);
      }
    }
    chains_.commit();
  }

  vtkSmartPointer<vtkLookupTable> table_;
  SphereLayer grains_;
  StickLayer chains_;
  bool draw_grains_ = true;
  std::vector<double> force_;  // this frame's |f| per contact (N)
};

}  // namespace

std::unique_ptr<View> make_force_chain_view(const RenderOptions& o, int dimension) {
  return std::make_unique<ForceChainView>(o, dimension);
}

}  // namespace crater
