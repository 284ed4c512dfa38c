#include "render/sphere_layer.hpp"

#include <vtkPointData.h>
#include <vtkPoints.h>

#include "render/layer_arrays.hpp"

namespace crater {

SphereLayer::SphereLayer(vtkLookupTable* table, bool flat) {
  position_array_ = make_float_array("position", 3);
  radius_array_ = make_float_array("radius", 1);
  scalar_array_ = make_float_array("scalar", 1);
  data_ = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetData(position_array_);
  data_->SetPoints(points);
  data_->GetPointData()->AddArray(radius_array_);
  data_->GetPointData()->AddArray(scalar_array_);
  mapper_ = vtkSmartPointer<vtkOpenGLSphereMapper>::New();
  mapper_->SetInputData(data_);
  mapper_->SetScaleArray("radius");
  colour_by_scalar(mapper_, table);
  actor_ = vtkSmartPointer<vtkActor>::New();
  actor_->SetMapper(mapper_);
  set_look(actor_, flat);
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
  view_buffer(position_array_, position_, count_);
  view_buffer(radius_array_, radius_, count_);
  view_buffer(scalar_array_, scalar_, count_);
  data_->GetPoints()->Modified();
  data_->Modified();
}

}  // namespace crater
