#include "analysis/drag_law_leave_one_out.hpp"

#include <map>
#include <stdexcept>

namespace crater::analysis {

LeaveOneOutCheck leave_one_run_out(const std::vector<DragLawPoint>& points, bool full_parallel, double significance) {
  std::map<std::size_t, double> labels;
  for (const auto& p : points) labels[p.run] = p.label;
  LeaveOneOutCheck check;
  for (const auto& [run, label] : labels) {
    LeftOutRun r;
    r.run = run;
    r.label = label;
    std::vector<DragLawPoint> rest;
    for (const auto& p : points)
      if (p.run != run) rest.push_back(p);
    try {
      const DragLawTest t = test_drag_law(rest, significance);
      r.tested = true;
      r.p_value = t.p_value;
      r.parallel = t.parallel;
      r.agrees = t.parallel == full_parallel;
      ++check.tested;
      check.agreeing += r.agrees;
    } catch (const std::invalid_argument&) {  // too few runs left at too few depths
    }
    check.runs.push_back(r);
  }
  return check;
}

}  // namespace crater::analysis
