// Force pulses: found at their known times and amplitudes, and paired source -> response
// at the expected delay.
#include "analysis/force_pulses.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace crater::analysis;

namespace {

// Gaussian pulses of width 1 ms at the given times and amplitudes, sampled every 0.1 ms.
void pulses(const std::vector<double>& at, const std::vector<double>& amplitude, std::vector<double>& t,
            std::vector<double>& f) {
  t.clear();
  f.clear();
  for (int i = 0; i < 2000; ++i) {
    t.push_back(i * 1e-4);
    double v = 0;
    for (std::size_t k = 0; k < at.size(); ++k) v += amplitude[k] * std::exp(-std::pow((t.back() - at[k]) / 1e-3, 2));
    f.push_back(v);
  }
}

}  // namespace

TEST(ForcePulses, DetectsEachPulseAtItsPeak) {
  std::vector<double> t, f;
  pulses({0.02, 0.05, 0.12}, {30.0, 10.0, 50.0}, t, f);
  const auto p = detect_pulses(t, f, 5.0);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_NEAR(p[0].time, 0.02, 1e-9);
  EXPECT_NEAR(p[0].amplitude, 30.0, 1e-9);
  EXPECT_NEAR(p[2].time, 0.12, 1e-9);
  EXPECT_NEAR(p[2].amplitude, 50.0, 1e-9);
  EXPECT_EQ(detect_pulses(t, f, 20.0).size(), 2u);  // the 10 N pulse stays below
}

TEST(ForcePulses, PairsEachSourcePulseWithItsDelayedResponse) {
  std::vector<double> t, f, tw, fw;
  pulses({0.02, 0.05, 0.12}, {30.0, 10.0, 50.0}, t, f);
  // the responses arrive 30 ms later at half the amplitude, plus a stray one at 0.16 s
  pulses({0.05, 0.08, 0.15, 0.16}, {15.0, 5.0, 25.0, 40.0}, tw, fw);
  const auto source = detect_pulses(t, f, 2.0), response = detect_pulses(tw, fw, 2.0);
  ASSERT_EQ(response.size(), 4u);
  const auto pairs = pair_pulses(
      source, response, [](double) { return 0.03; }, [](double) { return 0.006; });
  ASSERT_EQ(pairs.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(pairs[k].source, k);
    EXPECT_EQ(pairs[k].response, k);
    EXPECT_NEAR(pairs[k].delay, 0.03, 1e-9);
  }
  // a tolerance too tight for any response: no pair
  EXPECT_TRUE(pair_pulses(
                  source, response, [](double) { return 0.035; }, [](double) { return 1e-3; })
                  .empty());
}
