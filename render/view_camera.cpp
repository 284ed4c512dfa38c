#include "render/view_camera.hpp"

#include <algorithm>
#include <cmath>

#include <vtkCamera.h>

namespace crater {

namespace {
// The height (m) a view must show for the rectangle r to fill the picture area: between
// the text bands, left of the colour bar, with 2% to spare.
double fitting_height(const VisibleRect& r, double aspect) {
  const double band = ViewCamera::kTopBand - ViewCamera::kBottomBand;
  return 1.02 * std::max((r.v1 - r.v0) / band, (r.h1 - r.h0) / ((1 - ViewCamera::kColourBarMargin) * aspect));
}
}  // namespace

void ViewCamera::set_bed_framing(const std::array<double, 5>& f) {
  bed_h0_ = f[0];
  bed_h1_ = f[1];
  bed_v0_ = f[2];
  bed_v1_ = f[3];
  bed_depth_ = f[4];
  have_bed_ = true;
}

VisibleRect ViewCamera::place(vtkRenderer* renderer, const Snapshot& s, const FrameGeometry& g,
                              const RenderOptions& o, double aspect) {
  const int h = g.horizontal, v = g.vertical, d = g.depth;
  if (!have_bed_) {
    // The bed as first seen: full box width, wall to a little above the bed or the
    // intruder, whichever is higher. Fixed afterwards so that the picture does not jump.
    bed_h0_ = s.box_lo[h];
    bed_h1_ = s.box_hi[h];
    bed_v0_ = g.wall;
    double top = g.bed_top;
    if (g.intruder >= 0) {
      const auto i = static_cast<std::size_t>(g.intruder);
      top = std::max(top, s.position[3 * i + v] + s.radius[i]);
    }
    bed_v1_ = top + 0.04 * (top - bed_v0_);
    bed_depth_ = s.box_hi[d] - s.box_lo[d];
    have_bed_ = true;
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  VisibleRect r{bed_h0_, bed_h1_, bed_v0_, bed_v1_, true};
  if (o.has_region()) r = {o.region_h0, o.region_h1, o.region_v0, o.region_v1, true};
  if (o.camera == CameraMode::follow) {
    const double half_v = 0.5 * o.follow_height * g.d_p;
    const double half_h = half_v * aspect * (1 - kColourBarMargin);
    r = {g.axis_point[h] - half_h, g.axis_point[h] + half_h, g.axis_point[v] - half_v, g.axis_point[v] + half_v, true};
  }

  const bool whole_3d = s.dimension == 3 && o.slab <= 0;
  if (whole_3d) {
    // Perspective from the side and above: the bed's width and height fill the view.
    double focal[3];
    focal[h] = 0.5 * (r.h0 + r.h1);
    focal[d] = o.camera == CameraMode::follow ? g.axis_point[d] : 0.5 * (s.box_lo[d] + s.box_hi[d]);
    focal[v] = 0.5 * (r.v0 + r.v1);
    const double view_angle = 30.0;
    const double tan_half = std::tan(view_angle * M_PI / 360.0);
    double distance;
    if (o.camera == CameraMode::follow) {
      // The follow window (follow_height D_p high, the picture's aspect) fills the picture
      // area at the focal plane, as the orthographic views' does.
      distance = fitting_height(r, aspect) / (2 * tan_half);
    } else {
      // The whole bed seen from the side and above: its largest extent with room for the
      // perspective of its depth.
      distance = 1.6 * std::max({r.h1 - r.h0, r.v1 - r.v0, bed_depth_}) / (2 * tan_half);
    }
    double dir[3];
    dir[h] = 0.45;
    dir[d] = -0.8;
    dir[v] = 0.4;
    const double n = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
    camera->ParallelProjectionOff();
    camera->SetViewAngle(view_angle);
    camera->SetFocalPoint(focal);
    camera->SetPosition(focal[0] + distance * dir[0] / n, focal[1] + distance * dir[1] / n,
                        focal[2] + distance * dir[2] / n);
    double up[3] = {0, 0, 0};
    up[v] = 1;
    camera->SetViewUp(up);
    // Put the focal point in the middle of the picture area (left of the colour bar,
    // between the text bands): the window centre is in normalised device units.
    camera->SetWindowCenter(kColourBarMargin, 1 - (kTopBand + kBottomBand));
    // Layers are cell-less point clouds without bounds, so VTK cannot derive the clipping
    // range from the props: take it from the box around the focal point.
    const double extent = std::sqrt((r.h1 - r.h0) * (r.h1 - r.h0) + (r.v1 - r.v0) * (r.v1 - r.v0) +
                                    bed_depth_ * bed_depth_) + 2 * g.d_p * 10;  // + intruder
    camera->SetClippingRange(std::max(0.01 * distance, distance - extent), distance + extent);
    r.orthographic = false;
    return r;
  }

  // Orthographic: fit the rectangle in the picture area of the viewport, left of the
  // colour bar and between the bottom and top bands kept for text.
  const double width = r.h1 - r.h0, height = r.v1 - r.v0;
  const double visible_height = fitting_height(r, aspect);
  const double visible_width = visible_height * aspect;
  const double half_height = 0.5 * visible_height;
  double focal[3] = {0, 0, 0};
  focal[h] = 0.5 * (r.h0 + r.h1) + 0.5 * kColourBarMargin * visible_width;
  focal[v] = 0.5 * (r.v0 + r.v1) - (0.5 * (kTopBand + kBottomBand) - 0.5) * visible_height;
  focal[d] = g.depth == 2 ? 0.0 : g.axis_point[d];
  double position[3] = {focal[0], focal[1], focal[2]};
  const double distance = 10 * std::max({width, height, g.d_p * 100});
  position[d] += toward_camera(g) * distance;
  double up[3] = {0, 0, 0};
  up[v] = 1;
  camera->ParallelProjectionOn();
  camera->SetParallelScale(half_height);
  camera->SetFocalPoint(focal);
  camera->SetPosition(position);
  camera->SetViewUp(up);
  camera->SetClippingRange(0.5 * distance, 1.5 * distance);
  VisibleRect shown;
  shown.h0 = focal[h] - 0.5 * visible_width;
  shown.h1 = shown.h0 + visible_width * (1 - kColourBarMargin);
  shown.v0 = focal[v] - half_height;
  shown.v1 = focal[v] + half_height;
  shown.bottom_band = kBottomBand;
  shown.orthographic = true;
  return shown;
}

}  // namespace crater
