#pragma once
// A power law y = P x^b measured on several bed realisations (the same speeds run on beds
// of different seeds): the study's F_max/(k_n D) against V0/V_a with error bars from the
// spread over realisations rather than from one bed's residuals.
//
// - per realisation: fit_power_law on that bed's points inside [x_lo, x_hi] (>= 3 points);
// - pooled: one fit_power_law on every point inside the range (its interval is the
//   regression's: it treats the beds' points as independent scatter about one line);
// - over realisations: the mean of the per-realisation exponents with the Student t
//   interval on R - 1 degrees of freedom (R >= 2 fitted realisations);
// - per speed: the mean of y over the realisations with its t interval;
// - local slopes between neighbouring speeds x_k < x_{k+1}:
//     s_k = ln(y_{k+1} / y_k) / ln(x_{k+1} / x_k)
//   from the per-speed means, and per realisation (beds run at both speeds) with the t
//   interval over those realisations; plotted at sqrt(x_k x_{k+1}), they show curvature
//   as a drift of s with x, which one exponent hides. Local slopes use every speed, not
//   only the fit range.
// Speeds within a relative 1e-6 of each other are the same speed. Points with x or y <= 0
// are left out (no logarithm).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "analysis/power_law_fit.hpp"
#include "analysis/statistics.hpp"

namespace crater::analysis {

struct RealisationPoint {
  std::string realisation;  // which bed (a label: "seed 3", a file name)
  double x = 0, y = 0;
};

struct RealisationFit {
  std::string realisation;
  PowerLawFit fit;
};

struct SpeedMean {
  double x = 0;
  MeanInterval y;  // over the realisations run at this speed
};

struct LocalSlope {
  double x_low = 0, x_high = 0, x_mid = 0;  // x_mid = sqrt(x_low x_high)
  double slope_of_means = 0;
  MeanInterval slope;  // over the realisations run at both speeds
};

struct ScalingOverRealisations {
  double confidence = 0.95;
  double x_lo = 0, x_hi = 0;                // the fit range asked for
  std::vector<RealisationFit> fits;         // realisations with >= 3 points in range
  std::vector<std::string> too_few_points;  // realisations left out of the per-realisation fits
  std::optional<PowerLawFit> pooled;        // nothing with < 3 points in range
  std::optional<MeanInterval> exponent;     // mean exponent over realisations (>= 2 fits)
  std::vector<SpeedMean> means;             // by increasing x
  std::vector<LocalSlope> local_slopes;     // by increasing x
};

// Throws std::invalid_argument if confidence is outside (0, 1).
ScalingOverRealisations scaling_over_realisations(const std::vector<RealisationPoint>& points, double confidence = 0.95,
                                                  double x_lo = 0, double x_hi = 1e300);

}  // namespace crater::analysis
