// The synthetic photoelastic brightness: a disk under diametral compression has
// sigma1 - sigma2 = 2 F / (pi R) per unit thickness from the mean-stress formula, an
// unloaded disk is dark, and brightness is sin^2(pi dsigma / sigma_f).
#include <gtest/gtest.h>

#include "pixel_probe.hpp"
#include "render/grain_quantities.hpp"

using namespace crater;
using namespace crater::test;

TEST(Photoelastic, StressDifferenceOfDiametralCompression) {
  Snapshot s = empty_2d(10, 10);
  const auto left = add_grain(s, 3, 5, 0.5), mid = add_grain(s, 4, 5, 0.5), right = add_grain(s, 5, 5, 0.5);
  const auto lonely = add_grain(s, 8, 8, 0.5);
  const double f = 10;
  add_contact(s, mid, left, f);   // pushes mid to +x
  add_contact(s, mid, right, f);  // pushes mid to -x
  FrameGeometry g;
  compute_frame_geometry(s, 0, g);
  std::vector<double> tensor;
  std::vector<float> diff, intensity;
  grain_stress_difference(s, g, tensor, diff);
  // sigma_xx = (1/(pi R^2)) * 2 * R f (compressive), others 0: |sigma1 - sigma2| = 2 f / (pi R).
  EXPECT_NEAR(diff[mid], 2 * f / (M_PI * 0.5), 1e-4);
  EXPECT_NEAR(diff[lonely], 0.0, 1e-9);
  photoelastic_intensity(diff, 2.0, intensity);
  EXPECT_NEAR(intensity[lonely], 0.0, 1e-9);
  for (std::size_t i = 0; i < diff.size(); ++i) EXPECT_GE(intensity[i], 0.0f);
  for (std::size_t i = 0; i < diff.size(); ++i) EXPECT_LE(intensity[i], 1.0f);
}
