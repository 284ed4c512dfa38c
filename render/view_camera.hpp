#pragma once
// Where a view looks. 2D (and the 3D slab): orthographic, looking along the depth axis,
// framing the bed (fixed at the first frame), a region, or a window that follows the
// intruder. 3D whole bed: perspective from above and to the side, fixed or following.
#include <array>

#include <vtkRenderer.h>

#include "render/frame_geometry.hpp"
#include "render/render_options.hpp"

namespace crater {

// The part of the view plane the camera shows (metres on the horizontal/vertical axes).
struct VisibleRect {
  double h0 = 0, h1 = 0, v0 = 0, v1 = 0;
  bool orthographic = true;
  double bottom_band = 0;  // fraction of the height below the picture area
};

class ViewCamera {
 public:
  // Fraction of the viewport width kept free at the right for the colour bar.
  static constexpr double kColourBarMargin = 0.15;
  // Fractions of the viewport height: the picture lies between them; text goes outside.
  static constexpr double kBottomBand = 0.09, kTopBand = 0.86;

  // aspect: viewport width / height in pixels.
  VisibleRect place(vtkRenderer* renderer, const Snapshot& s, const FrameGeometry& g,
                    const RenderOptions& o, double aspect);
  // +1 or -1 along g.depth: the direction from the scene toward the camera.
  static double toward_camera(const FrameGeometry& g) { return g.depth == 2 ? 1.0 : -1.0; }

  // The bed framing fixed at the first frame (m: h0, h1, v0, v1 and the 3D depth extent);
  // has_bed_framing() is false before it. set_bed_framing() fixes it instead (a continued
  // video takes the stopped run's).
  bool has_bed_framing() const { return have_bed_; }
  std::array<double, 5> bed_framing() const { return {bed_h0_, bed_h1_, bed_v0_, bed_v1_, bed_depth_}; }
  void set_bed_framing(const std::array<double, 5>& f);

 private:
  bool have_bed_ = false;
  double bed_h0_ = 0, bed_h1_ = 0, bed_v0_ = 0, bed_v1_ = 0;
  double bed_depth_ = 0;  // 3D: box extent along the depth axis, m
};

}  // namespace crater
