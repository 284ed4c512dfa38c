#include "render/layer_arrays.hpp"

#include <algorithm>

#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkProperty.h>

namespace crater {

vtkSmartPointer<vtkFloatArray> make_float_array(const char* name, int components) {
  auto a = vtkSmartPointer<vtkFloatArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  return a;
}

void ensure_tuples(std::vector<float>& buffer, std::size_t count, int components) {
  const std::size_t need = (count ? count : 1) * static_cast<std::size_t>(components);
  if (buffer.size() < need) buffer.resize(std::max(need, buffer.size() * 3 / 2));
}

void view_buffer(vtkFloatArray* array, std::vector<float>& buffer, std::size_t count) {
  const int components = array->GetNumberOfComponents();
  ensure_tuples(buffer, count, components);
  array->SetArray(buffer.data(), static_cast<vtkIdType>(count) * components, /*save=*/1);
  array->Modified();
}

vtkSmartPointer<vtkPolyData> make_point_cloud(vtkFloatArray* points, std::initializer_list<vtkFloatArray*> arrays) {
  auto data = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> p;
  p->SetData(points);
  data->SetPoints(p);
  for (vtkFloatArray* a : arrays) data->GetPointData()->AddArray(a);
  return data;
}

vtkSmartPointer<vtkActor> make_layer_actor(vtkMapper* mapper, vtkPolyData* data, vtkLookupTable* table, bool flat) {
  mapper->SetInputDataObject(data);
  colour_by_scalar(mapper, table);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  set_look(actor, flat);
  return actor;
}

void publish(vtkPolyData* data, std::initializer_list<std::pair<vtkFloatArray*, std::vector<float>*>> arrays,
             std::size_t count) {
  for (const auto& [array, buffer] : arrays) view_buffer(array, *buffer, count);
  data->GetPoints()->Modified();
  data->Modified();
}

void colour_by_scalar(vtkMapper* mapper, vtkLookupTable* table) {
  mapper->SetLookupTable(table);
  mapper->UseLookupTableScalarRangeOn();
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray("scalar");
  mapper->SetColorModeToMapScalars();
  mapper->ScalarVisibilityOn();
}

void set_look(vtkActor* actor, bool flat) {
  vtkProperty* p = actor->GetProperty();
  if (flat) {
    p->SetAmbient(1.0);
    p->SetDiffuse(0.0);
    p->SetSpecular(0.0);
  } else {
    p->SetAmbient(0.25);
    p->SetDiffuse(0.8);
    p->SetSpecular(0.2);
    p->SetSpecularPower(20);
  }
}

}  // namespace crater
