// Synthetic photoelastic image: each grain as a disk of uniform brightness
// I = sin^2(pi (sigma1 - sigma2) / sigma_f) (grain_quantities.hpp, docs/rendering.md) on
// black, as a photoelastic disk between crossed circular polarisers shows its stress.
#include "render/colour_scale.hpp"
#include "render/grain_quantities.hpp"
#include "render/view.hpp"

namespace crater {

namespace {

class PhotoelasticView final : public View {
 public:
  PhotoelasticView(const RenderOptions& o, int dimension)
      : View(o, dimension, true, "photoelastic (synthetic)"),
        table_(make_lookup_table(ColourMap::grey)),
        grains_(table_, true) {
    table_->SetTableRange(0, 1);
    renderer_->AddActor(grains_.actor());
    add_colour_bar(table_, "I / I0");
  }

 private:
  void draw(const Snapshot& s, const FrameGeometry& g) override {
    grain_stress_difference(s, g, tensor_, stress_);
    if (g.intruder >= 0) stress_[static_cast<std::size_t>(g.intruder)] = 0;
    photoelastic_intensity(stress_, options_.fringe, intensity_);
    fill_grains(grains_, s, g, intensity_.data());
  }

  vtkSmartPointer<vtkLookupTable> table_;
  SphereLayer grains_;
  std::vector<double> tensor_;
  std::vector<float> stress_, intensity_;
};

}  // namespace

std::unique_ptr<View> make_photoelastic_view(const RenderOptions& o, int dimension) {
  return std::make_unique<PhotoelasticView>(o, dimension);
}

}  // namespace crater
