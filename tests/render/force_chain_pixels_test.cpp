// Two contacts of forces 1 N and 3 N: each drawn where its contact is, the second three
// times as wide (width proportional to f/<f>), both in the colour the colour bar gives for
// their f/<f> (0.5 and 1.5), the strongest at the top of the bar: nothing saturates.
#include <gtest/gtest.h>

#include "pixel_probe.hpp"

using namespace crater;
using namespace crater::test;

namespace {

// Pixels, along the column through the contact point, that carry the chain colour.
struct PixelRun {
  int first = -1, last = -1;
  int width() const { return first < 0 ? 0 : last - first + 1; }
  double centre() const { return 0.5 * (first + last); }
};

PixelRun chain_run(const FrameRenderer& r, int column, int row_from, int row_to, const Rgb& colour) {
  PixelRun run;
  for (int row = row_from; row <= row_to; ++row) {
    if (!near(pixel(r, column, row), colour, 3)) continue;
    if (run.first < 0) run.first = row;
    run.last = row;
  }
  return run;
}

// Grains of radius 0.5 (D_p = 1 m) touching in pairs at y = 3 (1 N) and y = 7 (3 N).
Snapshot two_contacts() {
  Snapshot s = empty_2d(7, 10);
  const auto a = add_grain(s, 3, 3, 0.5), b = add_grain(s, 4, 3, 0.5);
  const auto c = add_grain(s, 3, 7, 0.5), d = add_grain(s, 4, 7, 0.5);
  add_contact(s, a, b, 1.0);
  add_contact(s, c, d, 3.0);
  return s;
}

}  // namespace

TEST(ForceChainView, WidthFollowsForceAndColourFollowsBar) {
  const Snapshot s = two_contacts();
  FrameRenderer r(framed_options(ViewKind::force_chains, 800, 800, 7, 10), FrameLabels{});
  r.render(s);
  vtkLookupTable* table = r.view(0).colour_table();
  ASSERT_NE(table, nullptr);

  // Mean force 2 N: colour by f/<f>, log scale from 0.1 to the strongest (1.5); width 0.3 D_p f/<f>.
  EXPECT_TRUE(table->UsingLogScale());
  EXPECT_DOUBLE_EQ(table->GetRange()[0], 0.1);
  EXPECT_DOUBLE_EQ(table->GetRange()[1], 1.5);
  const auto weak_px = pixel_of(r, 0, 3.25, 3), strong_px = pixel_of(r, 0, 3.25, 7);
  const auto per_metre = pixel_of(r, 0, 1, 0)[0] - pixel_of(r, 0, 0, 0)[0];
  ASSERT_GT(per_metre, 30);
  const PixelRun weak = chain_run(r, weak_px[0], weak_px[1] - 40, weak_px[1] + 40, table_colour(table, 0.5));
  const PixelRun strong = chain_run(r, strong_px[0], strong_px[1] - 40, strong_px[1] + 40, table_colour(table, 1.5));
  ASSERT_GT(weak.width(), 0) << "weak chain not found in its colour at " << weak_px[0] << "," << weak_px[1];
  ASSERT_GT(strong.width(), 0) << "strong chain not found in its colour";
  RecordProperty("weak_width_px", weak.width());
  RecordProperty("strong_width_px", strong.width());
  EXPECT_NEAR(weak.centre(), weak_px[1], 1.5);
  EXPECT_NEAR(strong.centre(), strong_px[1], 1.5);
  EXPECT_NEAR(weak.width(), 0.3 * 0.5 * per_metre, 1.5);
  EXPECT_NEAR(strong.width(), 0.3 * 1.5 * per_metre, 1.5);
  EXPECT_NEAR(static_cast<double>(strong.width()) / weak.width(), 3.0, 0.35);
  // Nothing chain-coloured between the two contacts.
  const PixelRun between = chain_run(r, weak_px[0], weak_px[1] - 100, weak_px[1] - 41, table_colour(table, 1.5));
  EXPECT_EQ(between.width(), 0);
}

TEST(ForceChainView, ThresholdHidesWeakContacts) {
  const Snapshot s = two_contacts();
  RenderOptions o = framed_options(ViewKind::force_chains, 400, 400, 7, 10);
  o.threshold = 1.0;  // f/<f> >= 1: only the 3 N contact
  FrameRenderer r(o, FrameLabels{});
  r.render(s);
  vtkLookupTable* table = r.view(0).colour_table();
  const auto weak_px = pixel_of(r, 0, 3.5, 3), strong_px = pixel_of(r, 0, 3.5, 7);
  EXPECT_FALSE(near(pixel(r, weak_px[0], weak_px[1]), table_colour(table, 0.5), 3));
  EXPECT_TRUE(near(pixel(r, strong_px[0], strong_px[1]), table_colour(table, 1.5), 3));
}
