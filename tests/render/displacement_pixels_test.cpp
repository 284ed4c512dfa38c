// A displacement arrow starts at the grain centre, points along u and is magnify |u| long.
#include <gtest/gtest.h>

#include "pixel_probe.hpp"

using namespace crater;
using namespace crater::test;

namespace {

// Extent (in pixels) of arrow-coloured pixels along a row or a column.
int extent(const FrameRenderer& r, bool along_row, int fixed, int from, int to, const Rgb& colour, int& lo, int& hi) {
  lo = -1;
  hi = -1;
  for (int k = from; k <= to; ++k) {
    const Rgb p = along_row ? pixel(r, k, fixed) : pixel(r, fixed, k);
    if (!near(p, colour, 3)) continue;
    if (lo < 0) lo = k;
    hi = k;
  }
  return lo < 0 ? 0 : hi - lo + 1;
}

}  // namespace

TEST(DisplacementView, ArrowPointsAlongDisplacementWithMagnifiedLength) {
  Snapshot s = empty_2d(10, 10);
  const auto right = add_grain(s, 2, 6, 0.5);
  const auto down = add_grain(s, 7, 8, 0.5);
  // 5 cm to +x and 5 cm to -y; x40 -> 2 m arrows.
  s.displacement[3 * right + 0] = 0.05;
  s.displacement[3 * down + 1] = -0.05;

  RenderOptions o = framed_options(ViewKind::displacement, 800, 800, 10, 10);
  o.magnify = 40;
  FrameRenderer r(o, FrameLabels{});
  r.render(s);
  vtkLookupTable* table = r.view(0).colour_table();
  ASSERT_NE(table, nullptr);
  const Rgb colour = table_colour(table, 0.05);  // both |u| = the largest: top of the bar
  const int per_metre = pixel_of(r, 0, 1, 0)[0] - pixel_of(r, 0, 0, 0)[0];

  // +x arrow along its row: from the centre (x = 2) to the tip (x = 4).
  const auto tail = pixel_of(r, 0, 2, 6), tip = pixel_of(r, 0, 4, 6);
  int lo, hi;
  ASSERT_GT(extent(r, true, tail[1], tail[0] - 3 * per_metre, tail[0] + 4 * per_metre, colour, lo, hi), 0);
  EXPECT_NEAR(lo, tail[0], 2);
  EXPECT_NEAR(hi, tip[0], 3);
  EXPECT_NEAR(hi - lo, 2.0 * per_metre, 4);

  // -y arrow along its column: from y = 8 down to y = 6 (rows grow downward).
  const auto tail2 = pixel_of(r, 0, 7, 8), tip2 = pixel_of(r, 0, 7, 6);
  ASSERT_GT(extent(r, false, tail2[0], tail2[1] - 3 * per_metre, tail2[1] + 3 * per_metre, colour, lo, hi), 0);
  EXPECT_NEAR(lo, tail2[1], 2);
  EXPECT_NEAR(hi, tip2[1], 3);
}
