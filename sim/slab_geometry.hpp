#pragma once
// The slabs of a decomposition along x (slab_decomposition.hpp): P slabs of equal width over
// the box [lo, hi) (m), rank r's from lo + r L / P; positions outside a periodic box are
// wrapped into it, those outside another are clamped to it.
#include <algorithm>
#include <cmath>

namespace crater {

struct SlabGeometry {
  double lo = 0, hi = 1;  // m
  bool periodic = false;
  int ranks = 1;

  double length() const { return hi - lo; }
  double wrapped(double x) const {
    if (!periodic) return std::clamp(x, lo, hi);
    if (x >= lo && x < hi) return x;
    const double u = x - length() * std::floor((x - lo) / length());
    return u >= hi ? lo : u;
  }
  // The rank whose slab holds x.
  int owner_of(double x) const {
    const int r = static_cast<int>((wrapped(x) - lo) / length() * ranks);
    return std::clamp(r, 0, ranks - 1);
  }
  // The distance (m) from x to rank r's slab (0 inside it), across the periodic boundary
  // where it is shorter.
  double distance_to_slab(double x, int r) const {
    const double a = lo + length() * r / ranks, b = r + 1 == ranks ? hi : lo + length() * (r + 1) / ranks;
    const double u = wrapped(x);
    if (u >= a && u < b) return 0.0;
    if (!periodic) return u < a ? a - u : u - b;
    const double left = u < a ? a - u : a + length() - u;   // from u up to the slab's start
    const double right = u >= b ? u - b : u + length() - b;  // from the slab's end up to u
    return std::min(left, right);
  }
};

}  // namespace crater
