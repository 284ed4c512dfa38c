// The follow camera keeps the intruder in the middle of the picture area; the bed camera
// shows the wall at the bottom of it, the whole box width inside it.
#include <gtest/gtest.h>

#include "pixel_probe.hpp"
#include "render/view_camera.hpp"

using namespace crater;
using namespace crater::test;

namespace {
Snapshot bed_with_intruder(double intruder_y) {
  Snapshot s = empty_2d(40, 200);
  for (int k = 0; k < 40; ++k) add_grain(s, 0.5 + k, 0.5, 0.5);
  add_grain(s, 20, intruder_y, 5, ParticleKind::intruder);
  return s;
}
// The quantity view (grains only) in a frame of this size.
RenderOptions quantity_frame(int width, int height) {
  RenderOptions o;
  o.views = {ViewKind::quantity};
  o.width = width;
  o.height = height;
  return o;
}

Snapshot empty_3d(double x, double y, double z) {
  Snapshot s;
  s.dimension = 3;
  s.box_lo = {0, 0, 0};
  s.box_hi = {x, y, z};
  return s;
}
}  // namespace

TEST(ViewCamera, FollowKeepsTheIntruderCentred) {
  RenderOptions o = quantity_frame(640, 480);
  o.camera = CameraMode::follow;
  FrameRenderer r(o, FrameLabels{});
  const double picture_x = 0.5 * (1 - ViewCamera::kColourBarMargin) * o.width;
  const double picture_y = (1 - 0.5 * (ViewCamera::kBottomBand + ViewCamera::kTopBand)) * o.height;
  for (double y : {120.0, 60.0, 10.0}) {
    Snapshot s = bed_with_intruder(y);
    r.render(s);
    const auto p = pixel_of(r, 0, 20, y);
    EXPECT_NEAR(p[0], picture_x, 2) << "intruder at y = " << y;
    EXPECT_NEAR(p[1], picture_y, 2) << "intruder at y = " << y;
  }
}

TEST(ViewCamera, FollowIn3dShowsFollowHeightGrainDiameters) {
  // The whole 3D bed, follow camera: follow_height D_p around the intruder fill the
  // picture area's height (they filled a third of it, the window framed by its width).
  Snapshot s = empty_3d(20, 20, 200);
  for (int z = 0; z < 100; ++z) {
    const auto i = add_grain(s, 10, 10, 0.5);
    s.position[3 * i + 2] = 0.5 + z;
  }
  const auto intruder = add_grain(s, 10, 10, 2.5, ParticleKind::intruder);
  s.position[3 * intruder + 2] = 80;
  RenderOptions o = quantity_frame(640, 360);
  o.camera = CameraMode::follow;
  FrameRenderer r(o, FrameLabels{});
  r.render(s);
  const double d_p = 1.0, half = 0.5 * o.follow_height * d_p;
  const auto above = pixel_of(r, 0, 10, 10, 80 + half), below = pixel_of(r, 0, 10, 10, 80 - half);
  const double picture = (ViewCamera::kTopBand - ViewCamera::kBottomBand) * o.height;
  const double seen = std::abs(above[1] - below[1]);
  EXPECT_GT(seen, 0.8 * picture) << "follow_height D_p span " << seen << " px of a " << picture << " px picture";
  EXPECT_LT(seen, 1.2 * picture) << "follow_height D_p span " << seen << " px of a " << picture << " px picture";
}

TEST(ViewCamera, BedCameraFramesTheBoxWidthAboveTheBottomBand) {
  RenderOptions o = quantity_frame(640, 480);
  FrameRenderer r(o, FrameLabels{});
  r.render(bed_with_intruder(8));
  const auto left = pixel_of(r, 0, 0, 0), right = pixel_of(r, 0, 40, 0);
  EXPECT_GE(left[0], 0);
  EXPECT_LE(right[0], (1 - ViewCamera::kColourBarMargin) * o.width);
  EXPECT_LE(left[1], (1 - ViewCamera::kBottomBand) * o.height + 1);  // wall above the bottom band
  const auto top = pixel_of(r, 0, 20, 13);  // top of the intruder
  EXPECT_GE(top[1], (1 - ViewCamera::kTopBand) * o.height - 1);
}

TEST(ViewCamera, PerspectiveBedIsNotClipped) {
  // 3D whole bed: 10 x 10 x 20 grains and the intruder above; the near/far planes must
  // keep the corners of the bed and the intruder (layers carry no bounds for VTK to use).
  Snapshot s = empty_3d(2, 2, 20);
  for (int z = 0; z < 20; ++z)
    for (int y = 0; y < 10; ++y)
      for (int x = 0; x < 10; ++x) {
        const auto i = add_grain(s, 0.1 + 0.2 * x, 0.1 + 0.2 * y, 0.1);
        s.position[3 * i + 2] = 0.1 + 0.2 * z;
      }
  const auto intruder = add_grain(s, 1, 1, 0.5, ParticleKind::intruder);
  s.position[3 * intruder + 2] = 4.5;
  RenderOptions o = quantity_frame(640, 480);
  FrameRenderer r(o, FrameLabels{});
  r.render(s);
  const Rgb white{255, 255, 255};
  const auto top = pixel_of(r, 0, 1, 1, 4.5);
  const Rgb at_intruder = pixel(r, top[0], top[1]);
  EXPECT_FALSE(near(at_intruder, white, 10)) << "intruder clipped";
  EXPECT_NEAR(at_intruder[0], at_intruder[1], 25) << "intruder is grey";
  for (double x : {0.1, 1.9})
    for (double z : {0.1, 3.9}) {
      const auto p = pixel_of(r, 0, x, 0.0, z);  // front face corners (y = 0 side faces the camera)
      EXPECT_FALSE(near(pixel(r, p[0], p[1]), white, 10)) << "corner " << x << "," << z << " clipped";
    }
}
