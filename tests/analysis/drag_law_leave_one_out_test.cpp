// Leave one run out: a verdict that stands on one run flips when that run is left out.
#include "analysis/drag_law_leave_one_out.hpp"

#include <gtest/gtest.h>

using namespace crater::analysis;

namespace {

// Six runs on three parallel lines a + g = 10 k + 0.5 V^2 at depths k = 1, 2, 3 with a
// fixed +-1 scatter pattern: five at V^2 = 100 .. 2500 and a fast one at V^2 = 20000.
// With `outlier`, the fast run's slope grows with depth (0.5 + 0.02 (k - 1)): far out in
// V^2 it sets each line's slope, so it alone makes the lines cross.
std::vector<DragLawPoint> points(bool outlier) {
  std::vector<DragLawPoint> p;
  const double scatter[6] = {1, -1, -1, 1, 1, -1};
  for (int k = 1; k <= 3; ++k)
    for (std::size_t r = 0; r < 6; ++r) {
      const double v2 = r < 5 ? 100.0 * (r + 1) * (r + 1) : 20000.0;
      const double slope = outlier && r == 5 ? 0.5 + 0.02 * (k - 1) : 0.5;
      p.push_back({0.5 * k, 0.01 * (r + 1), v2, 10.0 * k + slope * v2 + scatter[(r + k) % 6], r});
    }
  return p;
}

}  // namespace

TEST(DragLawLeaveOneOut, TheOutlierAloneCarriesTheRejection) {
  const auto p = points(true);
  const DragLawTest full = test_drag_law(p);
  ASSERT_FALSE(full.parallel);
  const LeaveOneOutCheck check = leave_one_run_out(p, full.parallel);
  ASSERT_EQ(check.runs.size(), 6u);
  EXPECT_EQ(check.tested, 6u);
  EXPECT_EQ(check.agreeing, 5u);  // leaving run 5 out gives parallel lines: the one disagreement
  EXPECT_FALSE(check.runs[5].agrees);
  EXPECT_TRUE(check.runs[5].parallel);
  EXPECT_DOUBLE_EQ(check.runs[5].label, 0.06);
  for (std::size_t r = 0; r < 5; ++r) EXPECT_TRUE(check.runs[r].agrees) << r;
}

TEST(DragLawLeaveOneOut, ParallelLinesStayParallelAndTooFewRunsAreNotTested) {
  const auto p = points(false);
  const DragLawTest full = test_drag_law(p);
  ASSERT_TRUE(full.parallel);
  const LeaveOneOutCheck check = leave_one_run_out(p, full.parallel);
  EXPECT_EQ(check.agreeing, 6u);
  // three runs only: leaving one out leaves two per depth, no test
  std::vector<DragLawPoint> three;
  for (const auto& q : p)
    if (q.run < 3) three.push_back(q);
  const LeaveOneOutCheck small = leave_one_run_out(three, true);
  EXPECT_EQ(small.runs.size(), 3u);
  EXPECT_EQ(small.tested, 0u);
  EXPECT_EQ(small.agreeing, 0u);
}
