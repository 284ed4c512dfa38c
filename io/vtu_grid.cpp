// Snapshot -> vtkUnstructuredGrid. Arrays are filled through raw pointers, one pass per
// kind of cell, with no allocation per contact.
#include "io/vtu_grid.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkTypeInt32Array.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace crater {

namespace {

template <class Array>
vtkSmartPointer<Array> make_array(const char* name, int components, vtkIdType tuples) {
  auto a = vtkSmartPointer<Array>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(tuples);
  return a;
}

// Copies n particle vectors (3 each) into the first n tuples of `name`, zero for the
// wall points after them; skipped when the frame does not carry the field.
void add_particle_vectors(vtkPointData* pd, const char* name, const std::vector<double>& values, std::size_t n, vtkIdType points) {
  if (values.empty()) return;
  if (values.size() != 3 * n) throw std::invalid_argument(std::string("VTU: frame field '") + name + "' has the wrong size");
  auto a = make_array<vtkDoubleArray>(name, 3, points);
  double* out = a->GetPointer(0);
  std::copy(values.begin(), values.end(), out);
  std::fill(out + 3 * n, out + 3 * points, 0.0);
  pd->AddArray(a);
}

double norm3(const double* v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

}  // namespace

vtkSmartPointer<vtkUnstructuredGrid> make_vtu_grid(const Snapshot& s) {
  const std::size_t n = s.particle_count(), m = s.contact_count();
  if (s.position.size() != 3 * n || s.radius.size() != n || s.kind.size() != n)
    throw std::invalid_argument("VTU: frame needs position, radius and kind for every particle");
  if (s.contact_j.size() != m || s.force_normal.size() != 3 * m || s.force_tangential.size() != 3 * m)
    throw std::invalid_argument("VTU: frame needs contact_j and both force vectors for every contact");
  const int up = s.dimension == 3 ? 2 : 1;

  std::size_t wall_contacts = 0;
  for (std::size_t c = 0; c < m; ++c) wall_contacts += s.contact_j[c] == kWallIndex;
  const auto points = static_cast<vtkIdType>(n + wall_contacts);
  const auto cells = static_cast<vtkIdType>(n + m);

  // Points: grains, then one point per wall contact at its grain's foot on the wall.
  auto coords = vtkSmartPointer<vtkPoints>::New();
  coords->SetDataTypeToDouble();
  coords->SetNumberOfPoints(points);
  auto* xyz = static_cast<double*>(coords->GetData()->GetVoidPointer(0));
  std::copy(s.position.begin(), s.position.end(), xyz);

  auto radius = make_array<vtkDoubleArray>("radius", 1, points);
  auto speed = make_array<vtkDoubleArray>("speed", 1, points);
  auto id = make_array<vtkTypeInt64Array>("id", 1, points);
  auto kind = make_array<vtkTypeInt32Array>("kind", 1, points);
  for (std::size_t i = 0; i < n; ++i) {
    radius->SetValue(static_cast<vtkIdType>(i), s.radius[i]);
    speed->SetValue(static_cast<vtkIdType>(i), s.velocity.empty() ? 0.0 : norm3(&s.velocity[3 * i]));
    id->SetValue(static_cast<vtkIdType>(i), s.id[i]);
    kind->SetValue(static_cast<vtkIdType>(i), static_cast<int>(s.kind[i]));
  }

  // Cells: a vertex per grain, a line per contact.
  auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
  offsets->SetNumberOfValues(cells + 1);
  auto connectivity = vtkSmartPointer<vtkIdTypeArray>::New();
  connectivity->SetNumberOfValues(static_cast<vtkIdType>(n + 2 * m));
  auto types = vtkSmartPointer<vtkUnsignedCharArray>::New();
  types->SetNumberOfValues(cells);
  vtkIdType* off = offsets->GetPointer(0);
  vtkIdType* conn = connectivity->GetPointer(0);
  for (std::size_t i = 0; i < n; ++i) {
    off[i] = static_cast<vtkIdType>(i);
    conn[i] = static_cast<vtkIdType>(i);
    types->SetValue(static_cast<vtkIdType>(i), VTK_VERTEX);
  }

  auto force = make_array<vtkDoubleArray>("force", 3, cells);
  auto force_normal = make_array<vtkDoubleArray>("force_normal", 3, cells);
  auto force_tangential = make_array<vtkDoubleArray>("force_tangential", 3, cells);
  auto f_over_mean = make_array<vtkDoubleArray>("f_over_mean", 1, cells);
  auto overlap = make_array<vtkDoubleArray>("overlap", 1, cells);
  auto cell_kind = make_array<vtkTypeInt32Array>("cell_kind", 1, cells);
  auto is_wall_contact = make_array<vtkUnsignedCharArray>("is_wall_contact", 1, cells);
  auto sliding = make_array<vtkUnsignedCharArray>("sliding", 1, cells);
  auto crosses_periodic = make_array<vtkUnsignedCharArray>("crosses_periodic", 1, cells);
  for (vtkIdType c = 0; c < static_cast<vtkIdType>(n); ++c) {
    const double zero[3] = {0, 0, 0};
    force->SetTypedTuple(c, zero);
    force_normal->SetTypedTuple(c, zero);
    force_tangential->SetTypedTuple(c, zero);
    f_over_mean->SetValue(c, 0.0);
    overlap->SetValue(c, 0.0);
    cell_kind->SetValue(c, static_cast<int>(VtuCellKind::grain));
    is_wall_contact->SetValue(c, 0);
    sliding->SetValue(c, 0);
    crosses_periodic->SetValue(c, 0);
  }

  double sum_force = 0.0;
  vtkIdType next_wall_point = static_cast<vtkIdType>(n);
  for (std::size_t c = 0; c < m; ++c) {
    const auto cell = static_cast<vtkIdType>(n + c);
    const std::size_t i = static_cast<std::size_t>(s.contact_i[c]);
    const bool wall = s.contact_j[c] == kWallIndex;
    if (i >= n || (!wall && static_cast<std::size_t>(s.contact_j[c]) >= n))
      throw std::invalid_argument("VTU: contact " + std::to_string(c) + " names a particle index out of range");
    vtkIdType j = s.contact_j[c];
    if (wall) {
      j = next_wall_point++;
      double* foot = xyz + 3 * j;
      foot[0] = s.position[3 * i];
      foot[1] = s.position[3 * i + 1];
      foot[2] = s.position[3 * i + 2];
      foot[up] = s.box_lo[up];
      radius->SetValue(j, 0.0);
      speed->SetValue(j, 0.0);
      id->SetValue(j, -1);
      kind->SetValue(j, kWallPointKind);
    }
    off[n + c] = static_cast<vtkIdType>(n + 2 * c);
    conn[n + 2 * c] = static_cast<vtkIdType>(i);
    conn[n + 2 * c + 1] = j;
    types->SetValue(cell, VTK_LINE);

    const double* fn = &s.force_normal[3 * c];
    const double* ft = &s.force_tangential[3 * c];
    const double f[3] = {fn[0] + ft[0], fn[1] + ft[1], fn[2] + ft[2]};
    force->SetTypedTuple(cell, f);
    force_normal->SetTypedTuple(cell, fn);
    force_tangential->SetTypedTuple(cell, ft);
    const double magnitude = norm3(f);
    f_over_mean->SetValue(cell, magnitude);  // divided by the mean below
    sum_force += magnitude;
    overlap->SetValue(cell, s.overlap.empty() ? 0.0 : s.overlap[c]);
    cell_kind->SetValue(cell, static_cast<int>(wall ? VtuCellKind::wall_contact : VtuCellKind::contact));
    is_wall_contact->SetValue(cell, wall);
    sliding->SetValue(cell, s.sliding.empty() ? 0 : s.sliding[c]);
    bool crosses = false;
    for (int a = 0; a < 3 && !wall; ++a) {
      const double length = s.box_hi[a] - s.box_lo[a];
      if (s.periodic[a] && length > 0 && std::abs(s.position[3 * i + a] - s.position[3 * j + a]) > 0.5 * length) crosses = true;
    }
    crosses_periodic->SetValue(cell, crosses);
  }
  off[cells] = static_cast<vtkIdType>(n + 2 * m);
  if (m > 0 && sum_force > 0) {
    const double mean = sum_force / static_cast<double>(m);
    for (std::size_t c = 0; c < m; ++c) {
      const auto cell = static_cast<vtkIdType>(n + c);
      f_over_mean->SetValue(cell, f_over_mean->GetValue(cell) / mean);
    }
  }

  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->SetPoints(coords);
  auto cell_array = vtkSmartPointer<vtkCellArray>::New();
  cell_array->SetData(offsets, connectivity);
  grid->SetCells(types, cell_array);

  vtkPointData* pd = grid->GetPointData();
  pd->AddArray(radius);
  add_particle_vectors(pd, "velocity", s.velocity, n, points);
  add_particle_vectors(pd, "displacement", s.displacement, n, points);
  add_particle_vectors(pd, "omega", s.omega, n, points);
  pd->AddArray(id);
  pd->AddArray(speed);
  pd->AddArray(kind);
  if (!s.dissipated.empty()) {
    if (s.dissipated.size() != n) throw std::invalid_argument("VTU: frame field 'dissipated' has the wrong size");
    auto dissipated = make_array<vtkDoubleArray>("dissipated", 1, points);
    std::copy(s.dissipated.begin(), s.dissipated.end(), dissipated->GetPointer(0));
    std::fill(dissipated->GetPointer(0) + n, dissipated->GetPointer(0) + points, 0.0);
    pd->AddArray(dissipated);
  }
  pd->SetActiveScalars("radius");

  vtkCellData* cd = grid->GetCellData();
  for (vtkDataArray* a : std::initializer_list<vtkDataArray*>{force, force_normal, force_tangential, f_over_mean, overlap,
                                                             cell_kind, is_wall_contact, sliding, crosses_periodic})
    cd->AddArray(a);
  cd->SetActiveScalars("f_over_mean");
  return grid;
}

}  // namespace crater
