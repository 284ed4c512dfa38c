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

// The study's table with grains of density 1 (LAMMPS's default, spheres in 2D too), by hand:
// m = 4/3 pi 0.1^3 = 4.18879e-3 kg, m_g = m/(pi 0.1^2) = 4/3 * 0.1 = 0.133333 kg/m^2,
// V_a = sqrt(2e5/0.133333) = 1224.745 m/s, m_eff = m/2, t_col = pi/sqrt(k_n/m_eff - 600^2/4)
// = 3.21639e-4 s, e = exp(-600 t_col/2) = 0.908017, dt = t_col/50 = 6.43278e-6 s,
// V0 = 0.03 V_a = 36.742 m/s, D_p sqrt(k_n/m) = 1381.98 m/s, intruder 4/3 pi 1^3 = 4.18879 kg.
static void expect_study_parameters(const DerivedParameters& p) {
  const double m = 4.0 / 3.0 * M_PI * 1e-3;
  EXPECT_NEAR(p.m_smallest, m, 1e-18);
  EXPECT_NEAR(p.m_smallest, 4.18879e-3, 1e-8);
  EXPECT_NEAR(p.m_g, 0.4 / 3.0, 1e-15);
  EXPECT_NEAR(p.v_a, std::sqrt(2e5 * 3.0 / 0.4), 1e-9);
  EXPECT_NEAR(p.v_a, 1224.745, 1e-3);
  EXPECT_NEAR(p.m_eff, m / 2, 1e-18);
  const double tcol = M_PI / std::sqrt(2e5 / (m / 2) - 600.0 * 600.0 / 4);
  EXPECT_NEAR(p.t_col, tcol, 1e-18);
  EXPECT_NEAR(p.t_col, 3.21639e-4, 1e-9);
  EXPECT_NEAR(p.restitution, std::exp(-600.0 * tcol / 2), 1e-15);
  EXPECT_NEAR(p.restitution, 0.908017, 1e-6);
  EXPECT_NEAR(p.dt, tcol / 50, 1e-20);
  EXPECT_NEAR(p.dt, 6.43278e-6, 1e-11);
  EXPECT_NEAR(p.v0, 0.03 * 1224.745, 1e-3);
  EXPECT_NEAR(p.v0, 36.742, 1e-3);
  EXPECT_NEAR(p.grain_speed, 0.2 * std::sqrt(2e5 / m), 1e-9);
  EXPECT_NEAR(p.v0_over_grain_speed, p.v0 / (0.2 * std::sqrt(2e5 / m)), 1e-15);
  EXPECT_NEAR(p.intruder_mass, 4.0 / 3.0 * M_PI, 1e-12);
  EXPECT_NEAR(p.intruder_mass / p.m_smallest, 1000.0, 1e-9);
  EXPECT_NEAR(p.gamma_n, 600.0, 0);
  EXPECT_NEAR(p.gamma_t, 600.0, 0);
  EXPECT_NEAR(p.k_t, 2e5 * 2.0 / 7.0, 1e-9);
  EXPECT_NEAR(p.p_beta, 3.9374, 5e-5);
  EXPECT_NEAR(p.b_study, p.p_beta * 0.03, 1e-12);
  // Measured B = t_col V0 / D_p; Hooke t_col is speed independent.
  EXPECT_NEAR(p.b_measured, tcol * p.v0 / 0.2, 2e-4 * p.b_measured);
}

TEST(Derived, StudyParametersByHand2D) {
  const Scene s = load_scene(std::string(CRATER_SOURCE_DIR) + "/scenes/2d_reference_10000.toml");
  const DerivedParameters p = derive_parameters(s);
  expect_study_parameters(p);
  EXPECT_NEAR(p.grain_mass[1], 4.0 / 3.0 * M_PI * 0.14 * 0.14 * 0.14, 1e-18);
  EXPECT_NEAR(p.inertia_factor, 0.4, 0);
}

TEST(Derived, StudyParametersByHand3D) {
  const Scene s = load_scene(std::string(CRATER_SOURCE_DIR) + "/scenes/3d_reference_50000.toml");
  expect_study_parameters(derive_parameters(s));
}

// The disc variant: the study's m_g given directly; every grain weighs what it does in the
// reference scene (pi R^2 4R/3 = 4/3 pi R^3), the inertia is a disc's, and the intruder, a disc
// of the same areal density, weighs pi 1^2 0.133333 = 0.418879 kg, 100 grain masses.
TEST(Derived, MassPerAreaGivesTheSameGrainsAsDiscs) {
  const Scene s = load_scene(std::string(CRATER_SOURCE_DIR) + "/scenes/2d_reference_10000_disc.toml");
  const DerivedParameters p = derive_parameters(s);
  EXPECT_NEAR(p.m_g, 0.4 / 3.0, 1e-15);
  EXPECT_NEAR(p.m_smallest, 4.0 / 3.0 * M_PI * 1e-3, 1e-17);
  EXPECT_NEAR(p.density, 0.4 / 3.0, 1e-15);  // kg/m^2
  EXPECT_NEAR(p.grain_mass[1], M_PI * 0.14 * 0.14 * 0.4 / 3.0, 1e-17);
  EXPECT_NEAR(p.inertia_factor, 0.5, 0);
  EXPECT_NEAR(p.v_a, 1224.745, 1e-3);
  EXPECT_NEAR(p.restitution, 0.908017, 1e-6);
  EXPECT_NEAR(p.intruder_mass, M_PI * 0.4 / 3.0, 1e-14);
  EXPECT_NEAR(p.intruder_mass / p.m_smallest, 100.0, 1e-9);
}

// Grains given by their mass in kg (the key's SI meaning is unchanged): m_g is still that mass
// over pi R_p^2, so V_a, and V0 at a given V0/V_a, follow from the areal mass.
TEST(Derived, MassSmallestKeepsItsMeaningInKg) {
  Scene s = load_scene(std::string(CRATER_SOURCE_DIR) + "/scenes/demo_2d_1000.toml");
  const DerivedParameters p = derive_parameters(s);
  EXPECT_DOUBLE_EQ(p.m_smallest, 0.133);
  EXPECT_NEAR(p.m_g, 0.133 / (M_PI * 0.01), 1e-13);
  EXPECT_NEAR(p.v_a, std::sqrt(2e5 * M_PI * 0.01 / 0.133), 1e-9);
  EXPECT_NEAR(p.grain_speed, 0.2 * std::sqrt(2e5 / 0.133), 1e-9);
  EXPECT_NEAR(p.v0, 0.03 * p.v_a, 1e-12);
  // e = 0.9 given: gamma_n = 2 sqrt(k/m_eff)(-ln e)/sqrt(pi^2 + ln^2 e), m_eff = 0.0665
  const double w0 = std::sqrt(2e5 / 0.0665), l = std::log(0.9);
  EXPECT_NEAR(p.gamma_n, 2 * w0 * (-l) / std::sqrt(M_PI * M_PI + l * l), 1e-10);
  EXPECT_NEAR(p.restitution, 0.9, 1e-12);
}

TEST(Derived, InfoPrintsTheStudyNumbers) {
  for (const char* scene : {"2d_reference_10000", "3d_reference_50000"}) {
    SCOPED_TRACE(scene);
    int status = 0;
    std::string out =
        run_capture(std::string(CRATER_BINARY) + " info " + CRATER_SOURCE_DIR + "/scenes/" + scene + ".toml", &status);
    EXPECT_EQ(status, 0) << out;
    EXPECT_NE(out.find("m                0.00418879 kg (smallest grain)"), std::string::npos) << out;
    EXPECT_NE(out.find("m_g              0.133333 kg/m^2"), std::string::npos) << out;
    EXPECT_NE(out.find("V_a              1224.74 m/s = sqrt(k_n/m_g)"), std::string::npos) << out;
    EXPECT_NE(out.find("grain speed      1381.98 m/s = D_p sqrt(k_n/m)"), std::string::npos) << out;
    EXPECT_NE(out.find("e                0.908017 (derived from gamma_n)"), std::string::npos) << out;
    EXPECT_NE(out.find("dt               6.43278e-06 s = t_col/50"), std::string::npos) << out;
    EXPECT_NE(out.find("V0               36.7423 m/s, V0/V_a = 0.03, V0/(D_p sqrt(k_n/m)) = 0.0265868 (grain units)"),
              std::string::npos)
        << out;
    EXPECT_NE(out.find("P(beta)          3.93740"), std::string::npos) << out;
    EXPECT_NE(out.find("intruder         D = 2 m (10 D_p), mass 4.18879 kg"), std::string::npos) << out;
  }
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
  s.contact.gamma_n_given = false;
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
