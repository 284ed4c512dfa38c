// Grains coloured by a per-grain quantity: speed (m/s), dissipated (J, energy dissipated
// at the grain's contacts so far) or pressure (sum |F_n| / surface: N/m in 2D, Pa in 3D).
// Linear colour scale 0 .. 99th percentile of the frame, or with log_scale logarithmic over
// four decades below the largest value (pulse fronts stand out).
#include "render/colour_scale.hpp"
#include "render/grain_quantities.hpp"
#include "render/view.hpp"

namespace crater {

namespace {

std::string quantity_title(const std::string& q, int dimension) {
  if (q == "speed") return "|v| (m/s)";
  if (q == "dissipated") return "dissipated (J)";
  return dimension == 3 ? "pressure (Pa)" : "pressure (N/m)";
}

class QuantityView final : public View {
 public:
  QuantityView(const RenderOptions& o, int dimension)
      : View(o, dimension, false, o.quantity),
        table_(make_lookup_table(ColourMap::inferno)),
        grains_(table_, dimension == 2) {
    if (o.log_scale) table_->SetScaleToLog10();
    renderer_->AddActor(grains_.actor());
    add_colour_bar(table_, quantity_title(o.quantity, dimension));
  }

 private:
  void draw(const Snapshot& s, const FrameGeometry& g) override {
    if (options_.quantity == "speed") grain_speed(s, value_);
    else if (options_.quantity == "dissipated") grain_dissipated(s, value_);
    else grain_pressure(s, value_);
    // The intruder would dominate the range: leave it out.
    if (g.intruder >= 0) value_[static_cast<std::size_t>(g.intruder)] = 0;
    if (options_.log_scale) {
      const double top = quantile(value_, 1.0, scratch_);
      const double hi = top > 0 ? top : 1.0;
      table_->SetTableRange(hi * 1e-4, hi);
    } else {
      const double top = quantile(value_, 0.99, scratch_);
      table_->SetTableRange(0, top > 0 ? top : 1.0);
    }
    fill_grains(grains_, s, g, value_.data());
  }

  vtkSmartPointer<vtkLookupTable> table_;
  SphereLayer grains_;
  std::vector<float> value_, scratch_;
};

}  // namespace

std::unique_ptr<View> make_quantity_view(const RenderOptions& o, int dimension) {
  return std::make_unique<QuantityView>(o, dimension);
}

}  // namespace crater
