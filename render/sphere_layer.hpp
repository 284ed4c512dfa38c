#pragma once
// Grains as sphere impostors (vtkOpenGLSphereMapper: one quad per grain, per-point radius,
// true depth), one draw call for the whole layer. Fill with resize() + set(), then commit().
// Buffers are reused frame to frame: no allocation once the grain count stops growing.
#include <cstddef>
#include <vector>

#include <vtkActor.h>
#include <vtkFloatArray.h>
#include <vtkLookupTable.h>
#include <vtkOpenGLSphereMapper.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

namespace crater {

class SphereLayer {
 public:
  // flat: colour = table colour exactly (2D); otherwise lit spheres (3D).
  SphereLayer(vtkLookupTable* table, bool flat);
  vtkActor* actor() const { return actor_; }
  void set_table(vtkLookupTable* table);

  void resize(std::size_t count);
  std::size_t size() const { return count_; }
  // centre in metres (3 doubles), radius in metres, scalar in the table's units;
  // `lift` moves the grain along the line of sight toward the camera (m).
  void set(std::size_t k, const double* centre, double radius, double scalar) {
    float* p = &position_[3 * k];
    p[0] = static_cast<float>(centre[0] + offset_[0]);
    p[1] = static_cast<float>(centre[1] + offset_[1]);
    p[2] = static_cast<float>(centre[2] + offset_[2]);
    radius_[k] = static_cast<float>(radius);
    scalar_[k] = static_cast<float>(scalar);
  }
  // Added to every centre (m): pushes a layer behind or in front of another.
  void set_offset(double x, double y, double z) { offset_[0] = x; offset_[1] = y; offset_[2] = z; }
  void commit();

 private:
  std::size_t count_ = 0;
  std::vector<float> position_, radius_, scalar_;
  double offset_[3] = {0, 0, 0};
  vtkSmartPointer<vtkFloatArray> position_array_, radius_array_, scalar_array_;
  vtkSmartPointer<vtkPolyData> data_;
  vtkSmartPointer<vtkOpenGLSphereMapper> mapper_;
  vtkSmartPointer<vtkActor> actor_;
};

}  // namespace crater
