#pragma once
// Helpers for pixel tests: world point -> pixel of a rendered frame, colour comparison,
// tiny hand-made snapshots.
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include <vtkCoordinate.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>

#include "render/frame_renderer.hpp"
#include "sim/snapshot.hpp"

namespace crater::test {

using Rgb = std::array<int, 3>;

// Pixel column and row (row 0 at the top, as in FrameRenderer::rgb()) of a world point.
inline std::array<int, 2> pixel_of(const FrameRenderer& r, std::size_t view, double x, double y, double z = 0) {
  vtkNew<vtkCoordinate> c;
  c->SetCoordinateSystemToWorld();
  c->SetValue(x, y, z);
  const double* d = c->GetComputedDoubleDisplayValue(r.view(view).renderer());
  return {static_cast<int>(std::lround(d[0])), r.height() - 1 - static_cast<int>(std::lround(d[1]))};
}

inline Rgb pixel(const FrameRenderer& r, int column, int row) {
  const std::size_t k = (static_cast<std::size_t>(row) * r.width() + column) * 3;
  const auto& p = r.rgb();
  return {p[k], p[k + 1], p[k + 2]};
}

inline Rgb table_colour(vtkLookupTable* t, double value) {
  double c[3];
  t->GetColor(value, c);
  return {static_cast<int>(std::lround(255 * c[0])), static_cast<int>(std::lround(255 * c[1])),
          static_cast<int>(std::lround(255 * c[2]))};
}

inline bool near(const Rgb& a, const Rgb& b, int tolerance) {
  for (int k = 0; k < 3; ++k)
    if (std::abs(a[k] - b[k]) > tolerance) return false;
  return true;
}

// Options for one view of size w x h framing the region [0, region_w] x [0, region_h] (m),
// so that tests know where world points land.
inline RenderOptions framed_options(ViewKind view, int w, int h, double region_w, double region_h) {
  RenderOptions o;
  o.views = {view};
  o.width = w;
  o.height = h;
  o.region_h0 = 0;
  o.region_h1 = region_w;
  o.region_v0 = 0;
  o.region_v1 = region_h;
  return o;
}

// A 2D snapshot with a box [0, w] x [0, h], no grains yet.
inline Snapshot empty_2d(double w, double h) {
  Snapshot s;
  s.dimension = 2;
  s.time = 0.0025;
  s.box_lo = {0, 0, -0.5};
  s.box_hi = {w, h, 0.5};
  return s;
}

inline std::size_t add_grain(Snapshot& s, double x, double y, double r, ParticleKind kind = ParticleKind::grain) {
  s.id.push_back(static_cast<std::int64_t>(s.id.size()));
  s.kind.push_back(kind);
  s.radius.push_back(r);
  s.mass.push_back(1.0);
  for (double c : {x, y, 0.0}) s.position.push_back(c);
  for (int k = 0; k < 3; ++k) {
    s.velocity.push_back(0.0);
    s.displacement.push_back(0.0);
  }
  s.dissipated.push_back(0.0);
  return s.id.size() - 1;
}

// A contact pushing i away from j with |f| = force (N).
inline void add_contact(Snapshot& s, std::size_t i, std::size_t j, double force) {
  s.contact_i.push_back(static_cast<std::int32_t>(i));
  s.contact_j.push_back(static_cast<std::int32_t>(j));
  double d[3], n = 0;
  for (int k = 0; k < 3; ++k) {
    d[k] = s.position[3 * i + k] - s.position[3 * j + k];
    n += d[k] * d[k];
  }
  n = std::sqrt(n);
  for (int k = 0; k < 3; ++k) s.force_normal.push_back(force * d[k] / n);
  for (int k = 0; k < 3; ++k) s.force_tangential.push_back(0.0);
  s.overlap.push_back(0.0);
  s.sliding.push_back(0);
}

}  // namespace crater::test
