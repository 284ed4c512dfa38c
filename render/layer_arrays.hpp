#pragma once
// Plumbing shared by SphereLayer and StickLayer: VTK arrays that view our own float
// buffers (no copy, no per-frame allocation), and the actor look for flat 2D / lit 3D.
#include <cstddef>
#include <initializer_list>
#include <utility>
#include <vector>

#include <vtkActor.h>
#include <vtkFloatArray.h>
#include <vtkLookupTable.h>
#include <vtkMapper.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

namespace crater {

// A float array named `name` with `components` per tuple.
vtkSmartPointer<vtkFloatArray> make_float_array(const char* name, int components);
// Points `array` at buffer[0 .. count*components) without copying (VTK does not free it).
void view_buffer(vtkFloatArray* array, std::vector<float>& buffer, std::size_t count);
// Grows `buffer` (geometrically) so that it holds `count` tuples of `components`.
void ensure_tuples(std::vector<float>& buffer, std::size_t count, int components);
// Colours from the point array "scalar" through `table` (its own range).
void colour_by_scalar(vtkMapper* mapper, vtkLookupTable* table);
// A cell-less polydata whose points are `points` (3 components) with `arrays` as point data.
vtkSmartPointer<vtkPolyData> make_point_cloud(vtkFloatArray* points, std::initializer_list<vtkFloatArray*> arrays);
// The actor of a layer: `mapper` drawing `data`, coloured by "scalar" through `table`.
vtkSmartPointer<vtkActor> make_layer_actor(vtkMapper* mapper, vtkPolyData* data, vtkLookupTable* table, bool flat);
// Points each array at its buffer's first `count` tuples and marks `data` modified.
void publish(vtkPolyData* data, std::initializer_list<std::pair<vtkFloatArray*, std::vector<float>*>> arrays,
             std::size_t count);
// flat: ambient only, so pixels carry the table colour exactly; else diffuse + specular.
void set_look(vtkActor* actor, bool flat);

}  // namespace crater
