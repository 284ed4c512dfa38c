// Normal-force anisotropy: isotropic sets, the analytic all-vertical case, rotations,
// the 2D formula of DESIGN.md, and the extraction of contacts from a frame.
#include "analysis/fabric_tensor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace crater;
using namespace crater::analysis;

namespace {

std::vector<ContactNormalForce> isotropic_2d(std::size_t n, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> angle(0, 2 * M_PI), force(0.5, 1.5);
  std::vector<ContactNormalForce> c;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = angle(rng);
    c.push_back({{std::cos(t), std::sin(t), 0}, force(rng)});
  }
  return c;
}

std::vector<ContactNormalForce> isotropic_3d(std::size_t n, std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> force(0.5, 1.5);
  std::vector<ContactNormalForce> c;
  for (std::size_t i = 0; i < n; ++i) {
    double x = g(rng), y = g(rng), z = g(rng), r = std::sqrt(x * x + y * y + z * z);
    c.push_back({{x / r, y / r, z / r}, force(rng)});
  }
  return c;
}

// Forces f0 (1 + a cos 2(theta - theta_f)) on uniformly spread directions.
std::vector<ContactNormalForce> cos2_2d(std::size_t n, double a, double theta_f, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> angle(0, 2 * M_PI);
  std::vector<ContactNormalForce> c;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = angle(rng);
    c.push_back({{std::cos(t), std::sin(t), 0}, 1.0 + a * std::cos(2 * (t - theta_f))});
  }
  return c;
}

}  // namespace

TEST(Fabric2D, IsotropicSetHasNoAnisotropy) {
  std::mt19937_64 rng(1);
  const auto a = force_anisotropy(isotropic_2d(20000, rng), 2);
  // Sampling error: ~ sqrt(bins/N) relative scatter of the bin means, 0.05 is > 5 sigma.
  EXPECT_LT(a.a_n, 0.05);
  EXPECT_EQ(a.contacts, 20000u);
  EXPECT_EQ(a.bins_used, 36);
}

TEST(Fabric2D, AllVerticalEqualForcesGiveTwoAndNinetyDegrees) {
  std::vector<ContactNormalForce> c(50, {{0, 1, 0}, 3.0});
  c.resize(100, {{0, -1, 0}, 3.0});
  const auto a = force_anisotropy(c, 2);
  // Two bins (90 and 270 deg) carry f: xi = diag(0, 2f/N_g), a_n = 2 |xi22| / xi22 = 2.
  EXPECT_NEAR(a.a_n, 2.0, 1e-12);
  EXPECT_NEAR(a.theta_f_deg, 90.0, 1e-9);
  EXPECT_NEAR(a.xi[4], 2 * 3.0 / 36, 1e-12);
}

TEST(Fabric2D, MatchesTheStudysFormulaAndRecoversTheHarmonic) {
  std::mt19937_64 rng(2);
  const double theta_f = 30 * M_PI / 180;
  const auto a = force_anisotropy(cos2_2d(200000, 0.4, theta_f, rng), 2);
  const double x11 = a.xi[0], x22 = a.xi[4], x12 = a.xi[1];
  EXPECT_NEAR(a.a_n, 2 * std::sqrt((x11 - x22) * (x11 - x22) + 4 * x12 * x12) / (x11 + x22), 1e-12);
  EXPECT_NEAR(a.a_n, 0.4, 0.01);  // fbar = f0 (1 + a_n cos 2(theta - theta_f))
  EXPECT_NEAR(a.theta_f_deg, 30.0, 1.0);
}

TEST(Fabric2D, RotatingTheSetRotatesThetaF) {
  std::mt19937_64 rng(3);
  const auto base = cos2_2d(50000, 0.5, 0.0, rng);
  const double a0 = force_anisotropy(base, 2).a_n;
  for (double deg : {25.0, 70.0, 120.0, 160.0}) {
    std::vector<ContactNormalForce> rotated;
    const double r = deg * M_PI / 180;
    for (const auto& c : base)
      rotated.push_back({{c.normal[0] * std::cos(r) - c.normal[1] * std::sin(r),
                          c.normal[0] * std::sin(r) + c.normal[1] * std::cos(r), 0},
                         c.force});
    const auto a = force_anisotropy(rotated, 2);
    const double theta0 = force_anisotropy(base, 2).theta_f_deg;
    double expected = std::fmod(theta0 + deg, 180.0);
    double diff = std::fabs(a.theta_f_deg - expected);
    diff = std::min(diff, 180 - diff);
    EXPECT_LT(diff, 1.5) << deg;
    EXPECT_NEAR(a.a_n, a0, 0.03) << deg;  // binning differs slightly after rotation
  }
}

TEST(Fabric3D, IsotropicSetHasNoAnisotropy) {
  std::mt19937_64 rng(4);
  const auto a = force_anisotropy(isotropic_3d(200000, rng), 3);
  EXPECT_LT(a.a_n, 0.06);
  EXPECT_EQ(a.bins_used, 12 * 24);
}

TEST(Fabric3D, AllVerticalEqualForcesGiveFiveAndNinetyDegrees) {
  std::vector<ContactNormalForce> c(40, {{0, 0, 1}, 2.0});
  c.resize(80, {{0, 0, -1}, 2.0});
  const auto a = force_anisotropy(c, 3);
  // xi = (2f/N_g) e_z e_z; A = 15/2 dev(xi)/tr(xi) = 15/2 diag(-1/3, -1/3, 2/3): a_n = 5.
  EXPECT_NEAR(a.a_n, 5.0, 1e-9);
  EXPECT_NEAR(a.theta_f_deg, 90.0, 1e-6);
}

TEST(Fabric3D, AxisymmetricHarmonicIsRecoveredAndRotates) {
  // fbar = f0 (1 + a_n (3 cos^2 psi - 1)/2) about an axis m: a_n comes back, and theta_f
  // is the elevation of m.
  std::mt19937_64 rng(5);
  for (double elevation_deg : {90.0, 60.0, 20.0}) {
    const double e = elevation_deg * M_PI / 180;
    const double m[3] = {std::cos(e), 0, std::sin(e)};
    auto c = isotropic_3d(300000, rng);
    for (auto& k : c) {
      const double cosp = k.normal[0] * m[0] + k.normal[1] * m[1] + k.normal[2] * m[2];
      k.force = 1.0 + 0.3 * (3 * cosp * cosp - 1) / 2;
    }
    const auto a = force_anisotropy(c, 3);
    EXPECT_NEAR(a.a_n, 0.3, 0.02) << elevation_deg;
    EXPECT_NEAR(a.theta_f_deg, elevation_deg, 2.0) << elevation_deg;
  }
}

TEST(Fabric, ContactsFromAFrameUsePeriodicImagesAndSkipWallAndIntruder) {
  Snapshot s;
  s.dimension = 2;
  s.box_lo = {0, 0, 0};
  s.box_hi = {10, 20, 0};
  s.periodic = {true, false, false};
  // grains 0 and 1 touch across the periodic x boundary; 2 is the intruder.
  s.id = {0, 1, 2};
  s.kind = {ParticleKind::grain, ParticleKind::grain, ParticleKind::intruder};
  s.radius = {0.1, 0.1, 1.0};
  s.mass = {1, 1, 10};
  s.position = {0.05, 1, 0, 9.9, 1.1, 0, 5, 5, 0};
  s.contact_i = {0, 0, 2};
  s.contact_j = {1, kWallIndex, 1};
  s.force_normal = {3, -1.5, 0, 0, 7, 0, 1, 1, 0};
  s.force_tangential.assign(9, 0);
  const auto c = grain_contact_forces(s);
  ASSERT_EQ(c.size(), 1u);
  // d = (0.05 - 9.9 + 10, 1 - 1.1) = (0.15, -0.1)
  const double r = std::sqrt(0.15 * 0.15 + 0.01);
  EXPECT_NEAR(c[0].normal[0], 0.15 / r, 1e-12);
  EXPECT_NEAR(c[0].normal[1], -0.1 / r, 1e-12);
  EXPECT_NEAR(c[0].force, (3 * 0.15 + 1.5 * 0.1) / r, 1e-12);
}
