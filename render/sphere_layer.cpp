#include "render/sphere_layer.hpp"

#include "render/layer_arrays.hpp"

namespace crater {

SphereLayer::SphereLayer(vtkLookupTable* table, bool flat) {
  position_array_ = make_float_array("position", 3);
  radius_array_ = make_float_array("radius", 1);
  scalar_array_ = make_float_array("scalar", 1);
  data_ = make_point_cloud(position_array_, {radius_array_, scalar_array_});
  mapper_ = vtkSmartPointer<vtkOpenGLSphereMapper>::New();
  mapper_->SetScaleArray("radius");
  actor_ = make_layer_actor(mapper_, data_, table, flat);
  resize(0);
  commit();
}

void SphereLayer::set_table(vtkLookupTable* table) { mapper_->SetLookupTable(table); }

void SphereLayer::resize(std::size_t count) {
  count_ = count;
  ensure_tuples(position_, count, 3);
  ensure_tuples(radius_, count, 1);
  ensure_tuples(scalar_, count, 1);
}

void SphereLayer::commit() {
  publish(data_, {{position_array_, &position_}, {radius_array_, &radius_}, {scalar_array_, &scalar_}}, count_);
}

}  // namespace crater
