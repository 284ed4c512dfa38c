// Distribution functions against tabulated values.
#include "analysis/statistics.hpp"

#include <gtest/gtest.h>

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
