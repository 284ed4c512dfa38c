// The bottom layers' mean vertical displacement, from the frame's displacement field and
// against a reference frame, and its compression/decompression phases.
#include "analysis/bottom_displacement.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "analysis/sign_phases.hpp"

using namespace crater;
using namespace crater::analysis;

namespace {

// Grains at heights (reference) with vertical displacements u, wall at y = 0.
Snapshot layers(const std::vector<double>& height, const std::vector<double>& u, bool with_field) {
  Snapshot s;
  s.dimension = 2;
  s.box_lo = {0, 0, 0};
  s.box_hi = {10, 50, 0};
  for (std::size_t i = 0; i < height.size(); ++i) {
    s.id.push_back(static_cast<std::int64_t>(100 + i));
    s.kind.push_back(ParticleKind::grain);
    s.radius.push_back(0.1);
    s.mass.push_back(1);
    s.position.insert(s.position.end(), {1.0 * i, height[i] + u[i], 0.0});
    if (with_field) s.displacement.insert(s.displacement.end(), {0.3, u[i], 0.0});
  }
  return s;
}

}  // namespace

TEST(BottomDisplacement, MeanOverTheGrainsBelowTheLayerHeight) {
  // reference heights 0.1, 0.5, 0.9 (in a 1 m layer) and 1.5, 3 (above it)
  const std::vector<double> h = {0.1, 0.5, 0.9, 1.5, 3.0}, u = {-3e-4, -1e-4, -2e-4, 5.0, 5.0};
  // a grain that moved from 0.9 to 1.2 m is still a bottom grain: selection by its reference height
  std::vector<double> u_moved = u;
  u_moved[2] = 0.3;
  const LayerDisplacement a = bottom_layer_displacement(layers(h, u, true), 1.0);
  EXPECT_EQ(a.grains, 3u);
  EXPECT_NEAR(a.mean, -2e-4, 1e-15);
  const LayerDisplacement moved = bottom_layer_displacement(layers(h, u_moved, true), 1.0);
  EXPECT_EQ(moved.grains, 3u);
  EXPECT_NEAR(moved.mean, (-3e-4 - 1e-4 + 0.3) / 3, 1e-15);
  EXPECT_THROW(bottom_layer_displacement(layers(h, u, false), 1.0), std::invalid_argument);
  EXPECT_THROW(bottom_layer_displacement(layers(h, u, true), 0.05), std::invalid_argument);
}

TEST(BottomDisplacement, AgainstAReferenceFrameMatchedById) {
  const std::vector<double> h = {0.1, 0.5, 0.9, 1.5}, zero = {0, 0, 0, 0}, u = {-3e-4, -1e-4, -2e-4, 5.0};
  const Snapshot reference = layers(h, zero, false);
  Snapshot now = layers(h, u, false);
  // reorder the particles: the match is by id, not by index
  std::swap(now.id[0], now.id[2]);
  for (int k = 0; k < 3; ++k) std::swap(now.position[k], now.position[6 + k]);
  const LayerDisplacement a = bottom_layer_displacement(now, reference, 1.0);
  EXPECT_EQ(a.grains, 3u);
  EXPECT_NEAR(a.mean, -2e-4, 1e-15);
}

TEST(SignPhases, CountsReversalsOfASineAndIgnoresNoiseInsideTheBand) {
  // -sin over three periods: down, up, down, up, down, up: 6 phases, 5 reversals, 3 cycles
  std::vector<double> t, u;
  for (int i = 0; i <= 3000; ++i) {
    t.push_back(i * 1e-3);
    u.push_back(-std::sin(2 * M_PI * t.back()) + 0.05 * std::sin(2 * M_PI * 97 * t.back()));
  }
  const SignPhases p = sign_phases(t, u, 0.2);
  EXPECT_EQ(p.first_state, -1);
  EXPECT_EQ(p.negative_phases, 3u);
  EXPECT_EQ(p.positive_phases, 3u);
  EXPECT_EQ(p.reversals, 5u);
  EXPECT_EQ(p.cycles, 3u);
  ASSERT_EQ(p.reversal_times.size(), 5u);
  // up-crossing of +0.2 in the first period: -sin(2 pi t) = 0.2 after t = 0.5, at 0.5 + asin(0.2)/(2 pi)
  EXPECT_NEAR(p.reversal_times[0], 0.5 + std::asin(0.2) / (2 * M_PI), 0.01);
  // the 0.05 wiggle alone never leaves a band of 0.2
  std::vector<double> small;
  for (double x : t) small.push_back(0.05 * std::sin(2 * M_PI * 97 * x));
  const SignPhases quiet = sign_phases(t, small, 0.2);
  EXPECT_EQ(quiet.reversals, 0u);
  EXPECT_EQ(quiet.first_state, 0);
  EXPECT_TRUE(std::isnan(quiet.first_decided_time));
  EXPECT_THROW(sign_phases(t, small, -1.0), std::invalid_argument);
}
