// Grains coloured by a per-grain quantity carry exactly the colour the colour bar's table
// gives their value (flat 2D shading, no anti-aliasing), for speed and pressure.
#include <gtest/gtest.h>

#include "pixel_probe.hpp"
#include "render/grain_quantities.hpp"

using namespace crater;
using namespace crater::test;

TEST(QuantityView, GrainColoursFollowTheColourBar) {
  Snapshot s = empty_2d(10, 10);
  std::vector<std::size_t> grains;
  for (int k = 0; k < 5; ++k) {
    grains.push_back(add_grain(s, 1 + 2 * k, 5, 0.6));
    s.velocity[3 * grains.back()] = 0.5 * k;  // 0 .. 2 m/s
  }
  RenderOptions o = framed_options(ViewKind::quantity, 640, 480, 10, 10);
  o.quantity = "speed";
  FrameRenderer r(o, FrameLabels{});
  r.render(s);
  vtkLookupTable* table = r.view(0).colour_table();
  ASSERT_NE(table, nullptr);
  for (int k = 0; k < 5; ++k) {
    const auto p = pixel_of(r, 0, 1 + 2 * k, 5);
    const Rgb got = pixel(r, p[0], p[1]), want = table_colour(table, 0.5 * k);
    EXPECT_TRUE(near(got, want, 2)) << "grain " << k << ": got " << got[0] << "," << got[1] << "," << got[2]
                                    << " want " << want[0] << "," << want[1] << "," << want[2];
  }
  // Distinct speeds, distinct colours: the map is not flat.
  EXPECT_FALSE(near(table_colour(table, 0.0), table_colour(table, 2.0), 20));
}

TEST(QuantityView, PressureIsNormalForcePerPerimeter) {
  Snapshot s = empty_2d(10, 10);
  const auto a = add_grain(s, 4, 5, 0.5), b = add_grain(s, 5, 5, 0.5);
  add_contact(s, a, b, 2 * M_PI * 0.5 * 3.0);  // 3 N/m on each grain
  std::vector<float> p;
  grain_pressure(s, p);
  EXPECT_NEAR(p[a], 3.0, 1e-5);
  EXPECT_NEAR(p[b], 3.0, 1e-5);
}
