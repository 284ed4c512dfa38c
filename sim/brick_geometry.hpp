#pragma once
// The bricks of a decomposition over the horizontal axes (brick_decomposition.hpp): nx x ny
// bricks of equal size over the box [lo, hi) along x and y (m), rank r's brick the
// (r mod nx)-th along x and the (r div nx)-th along y; in 2D, where y is the vertical, ny = 1
// and the bricks are slabs along x. Positions outside a periodic box are wrapped into it,
// those outside another are clamped to it; a brick spans the whole height.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace crater {

struct BrickGeometry {
  double lo[2] = {0, 0}, hi[2] = {1, 1};  // m, along x and y
  bool periodic[2] = {false, false};
  int n[2] = {1, 1};                      // bricks along x and y

  int ranks() const { return n[0] * n[1]; }
  double length(int a) const { return hi[a] - lo[a]; }
  double wrapped(int a, double v) const {
    if (!periodic[a]) return std::clamp(v, lo[a], hi[a]);
    if (v >= lo[a] && v < hi[a]) return v;
    const double u = v - length(a) * std::floor((v - lo[a]) / length(a));
    return u >= hi[a] ? lo[a] : u;
  }
  // The index along axis a of the brick holding v.
  int index_along(int a, double v) const {
    if (n[a] == 1) return 0;
    const int k = static_cast<int>((wrapped(a, v) - lo[a]) / length(a) * n[a]);
    return std::clamp(k, 0, n[a] - 1);
  }
  // The rank whose brick holds (x, y) (y ignored with one brick along it: the vertical in 2D).
  int owner_of(double x, double y) const { return index_along(0, x) + n[0] * index_along(1, y); }
  // The distance (m) from v to the k-th interval along axis a (0 inside it), across the
  // periodic boundary where that is shorter.
  double distance_along(int a, double v, int k) const {
    if (n[a] == 1) return 0.0;
    const double s = lo[a] + length(a) * k / n[a], e = k + 1 == n[a] ? hi[a] : lo[a] + length(a) * (k + 1) / n[a];
    const double u = wrapped(a, v);
    if (u >= s && u < e) return 0.0;
    if (!periodic[a]) return u < s ? s - u : u - e;
    const double left = u < s ? s - u : s + length(a) - u;   // from u up to the interval's start
    const double right = u >= e ? u - e : u + length(a) - e;  // from the interval's end up to u
    return std::min(left, right);
  }
  // The distance (m) from (x, y) to rank r's brick, the nearest point of its column.
  double distance_to_brick(double x, double y, int r) const {
    return std::hypot(distance_along(0, x, r % n[0]), distance_along(1, y, r / n[0]));
  }

  // f(r) for every rank r whose brick is within `reach` (m) of (x, y), its own among them:
  // only the bricks up to ceil(reach / brick size) away along each axis are tried, so a
  // grain's ghost ranks cost the same on 4 ranks as on 1024.
  template <class F>
  void for_each_brick_within(double x, double y, double reach, F&& f) const {
    const double v[2] = {x, y};
    int first[2] = {0, 0}, last[2] = {0, 0};
    for (int a = 0; a < 2; ++a) {
      if (n[a] == 1) continue;
      const int k = index_along(a, v[a]), span = static_cast<int>(std::ceil(reach / (length(a) / n[a])));
      if (2 * span + 1 >= n[a]) { first[a] = 0; last[a] = n[a] - 1; }
      else if (periodic[a]) { first[a] = k - span; last[a] = k + span; }  // (wrapped below)
      else { first[a] = std::max(0, k - span); last[a] = std::min(n[a] - 1, k + span); }
    }
    for (int j = first[1]; j <= last[1]; ++j)
      for (int i = first[0]; i <= last[0]; ++i) {
        const int r = (i % n[0] + n[0]) % n[0] + n[0] * ((j % n[1] + n[1]) % n[1]);
        if (distance_to_brick(x, y, r) < reach) f(r);
      }
  }

  // "slabs of 15 m along x" or "2 x 2 bricks of 3 x 3 m over x and y"
  std::string describe() const {
    char text[160];
    if (n[1] == 1)
      std::snprintf(text, sizeof text, "%s of %.6g m along x", n[0] == 1 ? "one slab" : "slabs", length(0) / n[0]);
    else
      std::snprintf(text, sizeof text, "%d x %d bricks of %.6g x %.6g m over x and y", n[0], n[1], length(0) / n[0],
                    length(1) / n[1]);
    return text;
  }

  // The bricks for `ranks` ranks over the box: along x alone (slabs) unless `two_axes` (3D),
  // then the nx x ny = ranks nearest to squares (the least ghost surface per brick, the sum of
  // its sides), more along x on a tie.
  static BrickGeometry for_ranks(int ranks, const double* box_lo, const double* box_hi, const bool* box_periodic, bool two_axes) {
    BrickGeometry g;
    for (int a = 0; a < 2; ++a) { g.lo[a] = box_lo[a]; g.hi[a] = box_hi[a]; g.periodic[a] = box_periodic[a]; }
    g.n[0] = ranks;
    g.n[1] = 1;
    if (!two_axes) return g;
    double best = g.length(0) / ranks + g.length(1);
    for (int ny = 2; ny <= ranks; ++ny) {
      if (ranks % ny != 0) continue;
      const double sides = g.length(0) / (ranks / ny) + g.length(1) / ny;
      if (sides < best - 1e-12 * best) { best = sides; g.n[0] = ranks / ny; g.n[1] = ny; }
    }
    return g;
  }
};

}  // namespace crater
