#pragma once
// FIRE, the fast inertial relaxation engine (Bitzek et al., PRL 97, 170201, 2006), as the
// bed preparation uses it: after each MD step the velocities are turned toward the forces
// while the power F.v is positive, and the grains are stopped when it is not. Their N_min,
// f_alpha and alpha_start; dt is not adapted (the preparation already runs near the stable
// step). It owns its own state (alpha and the count of positive steps) and reads and writes
// the grains' arrays it is given.
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "sim/fixed_order_sum.hpp"

namespace crater {

class FireRelaxation {
 public:
  static constexpr double kAlphaStart = 0.1, kAlphaShrink = 0.99;
  static constexpr int kMinPositive = 5;

  bool on() const { return on_; }
  // On or off; either way from alpha_start.
  void set(bool on) {
    on_ = on;
    alpha_ = kAlphaStart;
    positive_steps_ = 0;
  }

  // One FIRE update of v (m/s) from f (N) over n grains. Returns false where the power is
  // not positive: the caller stops every grain (and alpha starts over). F.v, |F|^2 and
  // |v|^2 are summed in a fixed order: the mixing steers the trajectory (a prepared bed),
  // which must not depend on the thread count.
  template <int Dim>
  bool mix(std::size_t n, bool parallel, std::vector<double>& scratch, const std::array<std::vector<double>, Dim>& f,
           std::array<std::vector<double>, Dim>& v) {
    const auto sums = fixed_order_sum<3>(n, parallel, scratch, [&](std::size_t i, double* s) {
      for (int d = 0; d < Dim; ++d) {
        s[0] += f[d][i] * v[d][i];
        s[1] += f[d][i] * f[d][i];
        s[2] += v[d][i] * v[d][i];
      }
    });
    const double power = sums[0], f2 = sums[1], v2 = sums[2];
    if (!(power > 0 && f2 > 0)) {
      alpha_ = kAlphaStart;
      positive_steps_ = 0;
      return false;
    }
    const double a = alpha_, turn = a * std::sqrt(v2 / f2);
#pragma omp parallel for schedule(static) if (parallel)
    for (std::size_t i = 0; i < n; ++i)
      for (int d = 0; d < Dim; ++d) v[d][i] = (1.0 - a) * v[d][i] + turn * f[d][i];
    if (++positive_steps_ > kMinPositive) alpha_ *= kAlphaShrink;
    return true;
  }

 private:
  bool on_ = false;
  double alpha_ = kAlphaStart;
  int positive_steps_ = 0;
};

}  // namespace crater
