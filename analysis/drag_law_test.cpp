#include "analysis/drag_law_test.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "analysis/statistics.hpp"
#include "analysis/time_series.hpp"

namespace crater::analysis {

std::vector<DragLawPoint> sample_at_depths(const Trajectory& run, const std::vector<double>& depths, double gravity,
                                           std::size_t smoothing_half_width) {
  std::vector<DragLawPoint> out;
  if (run.time.size() < 3) return out;
  const std::vector<double> v = moving_average(run.velocity, smoothing_half_width);
  const std::vector<double> a = derivative(run.time, v);
  for (double z : depths) {
    const auto pos = first_crossing(run.depth, z);
    if (!pos) continue;  // this run never gets that deep
    const double vz = at_position(v, *pos);
    out.push_back({z, run.label, vz * vz, at_position(a, *pos) + gravity});
  }
  return out;
}

DragLawTest test_drag_law(const std::vector<DragLawPoint>& points, double significance) {
  DragLawTest t;
  t.points = points;
  t.significance = significance;
  std::map<double, std::pair<std::vector<double>, std::vector<double>>> by_depth;
  for (const auto& p : points) {
    by_depth[p.depth].first.push_back(p.speed_squared);
    by_depth[p.depth].second.push_back(p.a_plus_g);
  }
  double rss_separate = 0, sxy_pooled = 0, sxx_pooled = 0, syy_pooled = 0;
  std::size_t n_points = 0;
  for (const auto& [depth, xy] : by_depth) {
    if (xy.first.size() < 3) continue;  // a line with a standard error needs 3 runs
    const LinearFit f = fit_line(xy.first, xy.second);
    t.lines.push_back({depth, f});
    rss_separate += f.residual_sum_squares;
    double ym = 0;
    for (double y : xy.second) ym += y;
    ym /= xy.second.size();
    for (std::size_t i = 0; i < xy.first.size(); ++i) {
      sxy_pooled += (xy.first[i] - f.x_mean) * (xy.second[i] - ym);
      syy_pooled += (xy.second[i] - ym) * (xy.second[i] - ym);
    }
    sxx_pooled += f.sxx;
    n_points += xy.first.size();
  }
  const std::size_t k = t.lines.size();
  if (k < 2) throw std::invalid_argument("drag-law test: need at least 2 depths reached by 3 or more runs");
  t.common_slope = sxy_pooled / sxx_pooled;
  // Residuals of the common-slope model: within-depth sum of squares minus what the
  // pooled slope explains.
  const double rss_common = std::max(rss_separate, syy_pooled - t.common_slope * sxy_pooled);
  t.dof1 = static_cast<double>(k - 1);
  t.dof2 = static_cast<double>(n_points - 2 * k);
  const double extra = rss_common - rss_separate;
  const double scale = 1e-12 * std::max(syy_pooled, 1e-300);
  if (rss_separate <= scale) {
    // Exact lines (no scatter): any slope difference at all is decisive.
    t.f_statistic = extra > scale ? INFINITY : 0.0;
    t.p_value = extra > scale ? 0.0 : 1.0;
  } else {
    t.f_statistic = (extra / t.dof1) / (rss_separate / t.dof2);
    t.p_value = f_distribution_upper_tail(t.f_statistic, t.dof1, t.dof2);
  }
  t.parallel = t.p_value >= significance;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                t.parallel ? "lines consistent with parallel (common slope %.4g 1/m; F = %.3g, p = %.3g >= %.3g): "
                             "a depth-independent inertial drag is not rejected"
                           : "lines not parallel (F = %.3g, p = %.3g < %.3g; pooled slope %.4g 1/m): the slope of "
                             "a + g against V^2 depends on depth, so a depth-independent inertial drag is rejected",
                t.parallel ? t.common_slope : t.f_statistic, t.parallel ? t.f_statistic : t.p_value,
                t.parallel ? t.p_value : significance, t.parallel ? significance : t.common_slope);
  t.verdict = buf;
  return t;
}

std::vector<double> default_depths(const std::vector<Trajectory>& runs, int count) {
  double reach = INFINITY;
  for (const auto& r : runs) {
    if (r.depth.empty()) continue;
    reach = std::min(reach, *std::max_element(r.depth.begin(), r.depth.end()));
  }
  std::vector<double> depths;
  if (!std::isfinite(reach) || !(reach > 0) || count < 1) return depths;
  for (int i = 0; i < count; ++i) depths.push_back(reach * (count == 1 ? 0.5 : 0.2 + 0.6 * i / (count - 1)));
  return depths;
}

}  // namespace crater::analysis
