#pragma once
// Leave-one-run-out check of the drag-law verdict: the F-test of a common slope
// (drag_law_test) recomputed on the same depths with each run's points left out in turn.
// A verdict that stands on one run flips when that run goes; the count of recomputed
// verdicts that agree with the full one says how much the verdict rests on single runs.
#include <cstddef>
#include <vector>

#include "analysis/drag_law_test.hpp"

namespace crater::analysis {

struct LeftOutRun {
  std::size_t run = 0;   // DragLawPoint::run
  double label = 0;      // its V0/V_a
  bool tested = false;   // the remaining points still had 2 depths with 3 runs
  double p_value = 1;    // of the recomputed test (when tested)
  bool parallel = true;  // its verdict (when tested)
  bool agrees = false;   // tested and the same verdict as the full test
};

struct LeaveOneOutCheck {
  std::vector<LeftOutRun> runs;  // by increasing DragLawPoint::run
  std::size_t tested = 0, agreeing = 0;
};

// full_parallel: the verdict of test_drag_law on all the points.
LeaveOneOutCheck leave_one_run_out(const std::vector<DragLawPoint>& points, bool full_parallel,
                                   double significance = 0.05);

}  // namespace crater::analysis
