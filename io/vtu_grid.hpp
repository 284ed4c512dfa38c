#pragma once
// A frame as a VTK unstructured grid for ParaView (docs/output.md lists every array):
// grains as points with vertex cells, contacts as line cells joining the two grain
// points; a wall contact joins its grain to an extra point on the wall (kind 2).
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>

#include "sim/snapshot.hpp"

namespace crater {

// Point kinds in the grid: ParticleKind values, then the wall-contact points.
inline constexpr int kWallPointKind = 2;
// Cell kinds (cell array `cell_kind`).
enum class VtuCellKind : int { grain = 0, contact = 1, wall_contact = 2 };

// The bottom wall is the plane vertical = box_lo[vertical] (y in 2D, z in 3D).
vtkSmartPointer<vtkUnstructuredGrid> make_vtu_grid(const Snapshot& frame);

}  // namespace crater
