#pragma once
// What every view needs to know about a frame beyond its arrays: which axes span the
// picture, the grain size, where the intruder and the wall are, which grains are in the
// 3D slab. Computed once per frame by FrameRenderer; no allocation after the first frame.
#include <array>
#include <cstdint>
#include <vector>

#include "sim/snapshot.hpp"

namespace crater {

struct FrameGeometry {
  int horizontal = 0;          // axis index drawn left to right (x)
  int vertical = 1;            // axis drawn bottom to top: y in 2D, z in 3D (gravity axis)
  int depth = 2;               // axis along the line of sight for orthographic views
  double d_p = 0;              // smallest grain diameter in the frame, m
  double mean_radius = 0;      // m
  double wall = 0;             // bottom wall position on the vertical axis, m
  double bed_top = 0;          // highest grain top (excluding the intruder), m
  std::int64_t intruder = -1;  // particle index of the intruder, -1 if none
  std::array<double, 3> axis_point{0, 0, 0};  // the intruder's centre (box centre if none)
  std::vector<std::uint8_t> visible;  // per particle: 1 if drawn (inside the 3D slab, or all)

  // Vector from a to b with periodic axes wrapped to the nearest image (m).
  void minimum_image(const Snapshot& s, const double* a, const double* b, double out[3]) const;
};

// slab: thickness of the slab through the intruder axis in D_p (3D only), 0 = all grains.
void compute_frame_geometry(const Snapshot& s, double slab, FrameGeometry& g);

}  // namespace crater
