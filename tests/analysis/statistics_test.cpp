// Distribution functions against tabulated values.
#include "analysis/statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace crater::analysis;

TEST(Statistics, StudentTQuantilesMatchTables) {
  EXPECT_NEAR(student_t_quantile(0.975, 1), 12.706205, 1e-5);
  EXPECT_NEAR(student_t_quantile(0.975, 8), 2.306004, 1e-6);
  EXPECT_NEAR(student_t_quantile(0.975, 30), 2.042272, 1e-6);
  EXPECT_NEAR(student_t_quantile(0.995, 5), 4.032143, 1e-6);
  EXPECT_NEAR(student_t_quantile(0.025, 8), -2.306004, 1e-6);
  EXPECT_NEAR(student_t_quantile(0.975, 1e6), 1.959966, 1e-5);
}

TEST(Statistics, StudentTCdfIsSymmetric) {
  EXPECT_NEAR(student_t_cdf(0.0, 3), 0.5, 1e-15);
  EXPECT_NEAR(student_t_cdf(1.3, 7) + student_t_cdf(-1.3, 7), 1.0, 1e-14);
}

TEST(Statistics, FUpperTailMatchesTables) {
  // F_{0.95}(2, 10) = 4.102821, F_{0.99}(3, 20) = 4.938193.
  EXPECT_NEAR(f_distribution_upper_tail(4.102821, 2, 10), 0.05, 1e-6);
  EXPECT_NEAR(f_distribution_upper_tail(4.938193, 3, 20), 0.01, 1e-6);
  EXPECT_DOUBLE_EQ(f_distribution_upper_tail(0.0, 3, 20), 1.0);
}

TEST(Statistics, IncompleteBetaKnownValues) {
  EXPECT_NEAR(regularized_incomplete_beta(1, 1, 0.3), 0.3, 1e-14);     // uniform
  EXPECT_NEAR(regularized_incomplete_beta(2, 3, 0.4), 0.5248, 1e-12);  // polynomial
}

TEST(Statistics, MeanIntervalIsStudentT) {
  const MeanInterval m = mean_interval({1, 2, 3, 4, 5}, 0.95);
  EXPECT_DOUBLE_EQ(m.mean, 3.0);
  EXPECT_NEAR(m.sd, std::sqrt(2.5), 1e-15);
  EXPECT_NEAR(m.high - m.mean, 2.776445 * std::sqrt(2.5) / std::sqrt(5.0), 1e-6);  // t_{0.975, 4}
  EXPECT_NEAR(m.mean - m.low, m.high - m.mean, 1e-15);
  const MeanInterval one = mean_interval({7.0});
  EXPECT_DOUBLE_EQ(one.mean, 7.0);
  EXPECT_TRUE(std::isnan(one.low));
  EXPECT_THROW(mean_interval({}), std::invalid_argument);
}
