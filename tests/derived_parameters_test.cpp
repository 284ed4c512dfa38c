// Derived parameters against hand computation (DESIGN.md section 1).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sim/derived_parameters.hpp"
#include "sim/scene.hpp"
#include "sim/two_grain_collision.hpp"

using namespace crater;

namespace {
std::string run_capture(const std::string& cmd, int* status) {
  std::string out;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  char buf[4096];
  while (p && fgets(buf, sizeof buf, p)) out += buf;
  *status = WEXITSTATUS(pclose(p));
  return out;
}
}  // namespace

TEST(Derived, ReferenceSceneByHand) {
  Scene s = load_scene(std::string(CRATER_SOURCE_DIR) + "/scenes/2d_reference_10000.toml");
  DerivedParameters p = derive_parameters(s);
  // By hand: m_g = 0.133, m_eff = 0.0665, V_a = sqrt(2e5/0.133) = 1226.27.
  EXPECT_DOUBLE_EQ(p.m_g, 0.133);
  EXPECT_NEAR(p.m_eff, 0.0665, 1e-15);
  EXPECT_NEAR(p.v_a, 1226.2786, 1e-3);
  // e = 0.9: ln e = -0.1053605, gamma_n = 2 sqrt(2e5/0.0665)(0.1053605)/sqrt(pi^2 + 0.0111008)
  double w0 = std::sqrt(2e5 / 0.0665);
  double gamma = 2 * w0 * 0.10536051565782628 / std::sqrt(M_PI * M_PI + 0.10536051565782628 * 0.10536051565782628);
  EXPECT_NEAR(p.gamma_n, gamma, 1e-10 * gamma);
  EXPECT_NEAR(p.gamma_n, 116.257, 0.001);
  double tcol = M_PI / std::sqrt(w0 * w0 - gamma * gamma / 4);
  EXPECT_NEAR(p.t_col, tcol, 1e-15);
  EXPECT_NEAR(p.t_col, 1.81255e-3, 1e-8);
  EXPECT_NEAR(p.restitution, 0.9, 1e-12);
  EXPECT_NEAR(p.dt, tcol / 50, 1e-18);
  EXPECT_NEAR(p.p_beta, 3.9374, 5e-5);
  EXPECT_NEAR(p.v0, 0.03 * 1226.2786, 1e-3);
  EXPECT_NEAR(p.b_study, 3.9374 * 0.03, 1e-4);
  // Measured B = t_col V0 / D_p; Hooke t_col is speed independent.
  EXPECT_NEAR(p.b_measured, tcol * p.v0 / 0.2, 2e-4 * p.b_measured);
  EXPECT_NEAR(p.gamma_t, p.gamma_n, 1e-12);
}

TEST(Derived, InfoPrintsTheStudyNumbers) {
  int status = 0;
  std::string out = run_capture(std::string(CRATER_BINARY) + " info " + CRATER_SOURCE_DIR + "/scenes/2d_reference_10000.toml", &status);
  EXPECT_EQ(status, 0) << out;
  EXPECT_NE(out.find("V_a              1226.28 m/s"), std::string::npos) << out;
  EXPECT_NE(out.find("P(beta)          3.93740"), std::string::npos) << out;
  EXPECT_NE(out.find("t_col            0.00181255 s"), std::string::npos) << out;
  EXPECT_NE(out.find("e                0.9 (given)"), std::string::npos) << out;
}

TEST(Derived, InfoPrintsWhatTheRunWritesAndHowOften) {
  // The demo scene: dt = t_col/50 = 3.6251e-5 s; series every 50 steps, run.h5 every 250,
  // VTU every 500, two 1280x720 videos a frame every 25 steps at 30 fps, max_time 0.5 s.
  int status = 0;
  std::string out = run_capture(std::string(CRATER_BINARY) + " info " + CRATER_SOURCE_DIR + "/scenes/demo_2d_1000.toml", &status);
  EXPECT_EQ(status, 0) << out;
  EXPECT_NE(out.find("or max_time = 0.5 s (13793 steps)"), std::string::npos) << out;  // ceil(0.5 / 3.6251e-5)
  EXPECT_NE(out.find("series           intruder.csv, wall.csv, energy.csv every 50 steps (1.813 ms)"), std::string::npos) << out;
  EXPECT_NE(out.find("frames           run.h5 every 250 steps (9.063 ms)"), std::string::npos) << out;
  EXPECT_NE(out.find("frames           vtu/ every 500 steps (18.13 ms)"), std::string::npos) << out;
  // 30 frames of 0.90627 ms per second of video; 0.5 s / 0.90627 ms = 551.7 -> 552 frames
  EXPECT_NE(out.find("video            videos/force-chains.mp4: force-chains, 1280x720, a frame every 25 steps "
                     "(0.9063 ms), 30 fps = 27.19 ms simulated per s of video; up to 552 frames, 18.4 s of video"),
            std::string::npos)
      << out;
}

TEST(Derived, RestitutionRoundTrip) {
  for (double e : {0.1, 0.5, 0.9, 0.99, 1.0}) {
    double m = 0.05, k = 3e5;
    double g = hooke_gamma_from_restitution(k, m, e);
    double t = hooke_collision_time(k, m, g);
    EXPECT_NEAR(std::exp(-g * t / 2), e, 1e-13) << e;
  }
}

TEST(Derived, StudyPBeta) {
  EXPECT_NEAR(study_p_beta(1.0), 3.9374, 5e-5);
  // By hand for beta = 1.5: (5 pi/32)^(0.4) 4 sqrt(pi) Gamma(1.4)/Gamma(0.9)
  double h = std::pow(5 * M_PI / 32, 0.4) * 4 * std::sqrt(M_PI) * std::tgamma(1.4) / std::tgamma(0.9);
  EXPECT_NEAR(study_p_beta(1.5), h, 1e-12);
}

TEST(Derived, HookeTwoGrainCollisionMatchesFormula) {
  NormalLaw law{ContactLaw::hooke, 2e5, 115.33, false};
  auto r = simulate_head_on(law, 0.0665, 0.05, 30.0);
  double t = hooke_collision_time(2e5, 0.0665, 115.33);
  EXPECT_NEAR(r.contact_time, t, 1e-6 * t);
  EXPECT_NEAR(r.restitution, std::exp(-115.33 * t / 2), 1e-6);
}

TEST(Derived, HertzCollisionTimeAtSpeed) {
  // Undamped Hertz: t = 2 (u_max / v) Int_0^1 dx/sqrt(1 - x^(5/2)),
  // u_max = (5 m v^2 / (4 K))^(2/5), K = k_n sqrt(r_eff); the integral is
  // sqrt(pi) Gamma(7/5)/Gamma(9/10) = 1.4716.
  double kn = 2e7, m = 0.0665, reff = 0.05, v = 10.0;
  NormalLaw law{ContactLaw::hertz, kn, 0.0, false};
  auto r = simulate_head_on(law, m, reff, v);
  double K = kn * std::sqrt(reff);
  double umax = std::pow(5 * m * v * v / (4 * K), 0.4);
  double integral = std::sqrt(M_PI) * std::tgamma(1.4) / std::tgamma(0.9);
  EXPECT_NEAR(r.contact_time, 2 * umax / v * integral, 1e-5 * r.contact_time);
  EXPECT_NEAR(r.peak_overlap, umax, 1e-6 * umax);
  EXPECT_NEAR(r.restitution, 1.0, 1e-6);
  // Through a scene: dt = t_col(V0)/50 with t_col at V0.
  Scene s = load_scene(std::string(CRATER_SOURCE_DIR) + "/scenes/small_3d_2000.toml");
  DerivedParameters p = derive_parameters(s);
  EXPECT_NEAR(p.restitution, 0.9, 1e-6);
  EXPECT_NEAR(p.t_col, p.t_col_at_v0, 1e-12);
  EXPECT_NEAR(p.dt, p.t_col / 50, 1e-15);
}

// clip_normal_force with a given e: the formula's gamma_n would give a larger e (0.397 for
// e = 0.3, hooke_collision_test.cpp), so gamma_n comes from the clipped two-grain
// collision, which then restores e, and t_col is that collision's (the contact ends when
// the force reaches zero, before the overlap closes).
TEST(Derived, ClippedHookeRestitutionFromTheClippedCollision) {
  Scene s = load_scene(std::string(CRATER_SOURCE_DIR) + "/scenes/2d_reference_10000.toml");
  s.contact.restitution = 0.3;
  const DerivedParameters free = derive_parameters(s);
  s.contact.clip_normal_force = true;
  const DerivedParameters clipped = derive_parameters(s);
  EXPECT_GT(clipped.gamma_n, free.gamma_n * 1.1);
  const CollisionResult r = simulate_head_on({ContactLaw::hooke, s.contact.k_n, clipped.gamma_n, true}, clipped.m_eff,
                                             clipped.r_eff, 1.0);
  EXPECT_NEAR(r.restitution, 0.3, 1e-6);
  EXPECT_NEAR(clipped.restitution, 0.3, 1e-6);
  EXPECT_LT(clipped.t_col, hooke_collision_time(s.contact.k_n, clipped.m_eff, clipped.gamma_n));
  EXPECT_NEAR(clipped.t_col, r.contact_time, 1e-9 * r.contact_time);
}
