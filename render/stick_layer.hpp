#pragma once
// Segments as stick impostors (vtkOpenGLStickMapper, as vtkMoleculeMapper draws bonds: one
// impostor per segment with its own radius), one draw call for the whole layer.
// clear(), add() each segment, commit(). Buffers are reused frame to frame.
#include <cmath>
#include <cstddef>
#include <vector>

#include <vtkActor.h>
#include <vtkFloatArray.h>
#include <vtkLookupTable.h>
#include <vtkOpenGLStickMapper.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

namespace crater {

class StickLayer {
 public:
  StickLayer(vtkLookupTable* table, bool flat);
  vtkActor* actor() const { return actor_; }
  void set_table(vtkLookupTable* table);

  void clear() { count_ = 0; }
  void reserve(std::size_t count);
  std::size_t size() const { return count_; }
  // From a to b (metres, 3 doubles each), radius in metres, scalar in the table's units.
  // Zero-length segments are skipped (they have no direction).
  void add(const double* a, const double* b, double radius, double scalar);
  void set_offset(double x, double y, double z) { offset_[0] = x; offset_[1] = y; offset_[2] = z; }
  void commit();

 private:
  std::size_t count_ = 0;
  std::vector<float> centre_, orientation_, scale_, scalar_;
  double offset_[3] = {0, 0, 0};
  vtkSmartPointer<vtkFloatArray> centre_array_, orientation_array_, scale_array_, scalar_array_;
  vtkSmartPointer<vtkPolyData> data_;
  vtkSmartPointer<vtkOpenGLStickMapper> mapper_;
  vtkSmartPointer<vtkActor> actor_;
};

}  // namespace crater
