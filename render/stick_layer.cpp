#include "render/stick_layer.hpp"

#include "render/layer_arrays.hpp"

namespace crater {

StickLayer::StickLayer(vtkLookupTable* table, bool flat) {
  centre_array_ = make_float_array("centre", 3);
  orientation_array_ = make_float_array("orientation", 3);
  scale_array_ = make_float_array("scale", 3);
  scalar_array_ = make_float_array("scalar", 1);
  data_ = make_point_cloud(centre_array_, {orientation_array_, scale_array_, scalar_array_});
  mapper_ = vtkSmartPointer<vtkOpenGLStickMapper>::New();
  // The stick mapper reads orientation as a unit vector and scale as (length, radius, -).
  mapper_->SetOrientationArray("orientation");
  mapper_->SetScaleArray("scale");
  actor_ = make_layer_actor(mapper_, data_, table, flat);
  reserve(0);
  commit();
}

void StickLayer::set_table(vtkLookupTable* table) { mapper_->SetLookupTable(table); }

void StickLayer::reserve(std::size_t count) {
  ensure_tuples(centre_, count, 3);
  ensure_tuples(orientation_, count, 3);
  ensure_tuples(scale_, count, 3);
  ensure_tuples(scalar_, count, 1);
}

void StickLayer::add(const double* a, const double* b, double radius, double scalar) {
  const double d[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double length = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  if (!(length > 0)) return;
  reserve(count_ + 1);
  const std::size_t k = count_++;
  for (int c = 0; c < 3; ++c) {
    centre_[3 * k + c] = static_cast<float>(0.5 * (a[c] + b[c]) + offset_[c]);
    orientation_[3 * k + c] = static_cast<float>(d[c] / length);
  }
  scale_[3 * k] = static_cast<float>(length);
  scale_[3 * k + 1] = static_cast<float>(radius);
  scale_[3 * k + 2] = static_cast<float>(radius);
  scalar_[k] = static_cast<float>(scalar);
}

void StickLayer::commit() {
  publish(data_, {{centre_array_, &centre_}, {orientation_array_, &orientation_}, {scale_array_, &scale_},
                 {scalar_array_, &scalar_}},
          count_);
}

}  // namespace crater
