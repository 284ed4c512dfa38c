// evaluate_contact_lanes (sim/granular_contact_lanes.hpp) against evaluate_contact lane by
// lane: forces, torque factors, overlaps and updated shear histories bitwise equal, for
// sticking contacts, contacts sliding with a history (the Coulomb rewind), contacts sliding
// with an all-zero history (the tangential force cleared), clipped normal forces, and
// groups of 4 and of 8 lanes (with AVX-512) that mix them with open (not live) lanes, which
// the pair loop selects away.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <type_traits>
#include <random>

#include "sim/granular_contact.hpp"
#include "sim/granular_contact_lanes.hpp"
#include "sim/hertz_contact.hpp"
#include "sim/hooke_contact.hpp"

using namespace crater;

namespace {

template <int Dim>
constexpr int kR = kSpinComponents<Dim>;

struct Paths {
  int sticking = 0, rewound = 0, cleared = 0;
};

bool same(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// One lane's contact: grains of radii ~1 mm, overlap up to 2% of the sum of radii (some
// lanes apart), velocities up to `speed` m/s; with `zero_history` the stored history is
// minus the step's increment, so that the updated one is exactly zero (the normal is along
// the last axis, the relative velocity tangential and the spins zero, so the tangential
// velocity is the relative velocity itself).
template <int Dim>
void random_lane(std::mt19937_64& rng, double dt, bool zero_history, double speed, ContactInput<Dim>& in,
                 double* sh) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.0, 1.0);
  in.radi = 1e-3 * (0.8 + 0.4 * pos(rng));
  in.radj = 1e-3 * (0.8 + 0.4 * pos(rng));
  const double gap = (in.radi + in.radj) * (1.0 - 0.02 * pos(rng) + (pos(rng) < 0.2 ? 0.05 : 0.0));
  double n[Dim], nn = 0;
  for (int d = 0; d < Dim; ++d) { n[d] = zero_history ? (d == Dim - 1 ? 1.0 : 0.0) : u(rng); nn += n[d] * n[d]; }
  for (int d = 0; d < Dim; ++d) in.del[d] = gap * n[d] / std::sqrt(nn);
  in.rsq = 0;
  for (int d = 0; d < Dim; ++d) in.rsq += in.del[d] * in.del[d];
  for (int d = 0; d < Dim; ++d) in.vr[d] = speed * u(rng);
  if (zero_history) in.vr[Dim - 1] = 0.0;
  for (int d = 0; d < kR<Dim>; ++d) {
    in.wi[d] = zero_history ? 0.0 : 50.0 * speed * u(rng);
    in.wj[d] = zero_history ? 0.0 : 50.0 * speed * u(rng);
  }
  in.meff = 1e-5 * (0.5 + pos(rng));
  for (int d = 0; d < Dim; ++d) sh[d] = zero_history ? -(in.vr[d] * dt) : 1e-5 * u(rng);
}

template <int Dim, class L, class Law>
void compare(const Law& law, Paths& paths) {
  using V = typename L::V;
  constexpr int W = L::width;
  std::mt19937_64 rng(12345 + Dim);
  const double dt = 1e-6;  // s
  for (int group = 0; group < 16000 / W; ++group) {
    ContactInput<Dim> one[W];
    double sh[W][Dim];
    for (int l = 0; l < W; ++l) {
      const int kind = (group + l) % 4;  // slow, fast, very fast with a zero history, very fast
      const double speed = kind == 0 ? 1e-3 : (kind == 1 ? 0.5 : (kind == 2 ? 20.0 : 10.0));
      random_lane<Dim>(rng, dt, kind == 2, speed, one[l], sh[l]);
    }
    ContactLanesInput<Dim, L> in;
    V shv[Dim];
    for (int l = 0; l < W; ++l) {
      for (int d = 0; d < Dim; ++d) {
        in.del[d][l] = one[l].del[d];
        in.vr[d][l] = one[l].vr[d];
        shv[d][l] = sh[l][d];
      }
      for (int d = 0; d < kR<Dim>; ++d) { in.wi[d][l] = one[l].wi[d]; in.wj[d][l] = one[l].wj[d]; }
      in.rsq[l] = one[l].rsq;
      in.radi[l] = one[l].radi;
      in.radj[l] = one[l].radj;
      in.meff[l] = one[l].meff;
    }
    const V radsum = in.radi + in.radj;
    in.live = in.rsq < radsum * radsum;
    ContactLanesOutput<Dim, L> out;
    evaluate_contact_lanes<Dim, L>(law, in, shv, dt, out);
    for (int l = 0; l < W; ++l) {
      if (!in.live[l]) continue;
      ContactOutput<Dim> co;
      evaluate_contact<Dim, Law, true, false, false>(law, one[l], sh[l], dt, true, co);
      for (int d = 0; d < Dim; ++d) {
        ASSERT_TRUE(same(out.f[d][l], co.f[d])) << "group " << group << " lane " << l << " f" << d;
        ASSERT_TRUE(same(shv[d][l], sh[l][d])) << "group " << group << " lane " << l << " shear" << d;
      }
      for (int d = 0; d < kR<Dim>; ++d)
        ASSERT_TRUE(same(out.tor[d][l], co.tor[d])) << "group " << group << " lane " << l << " torque" << d;
      ASSERT_TRUE(same(out.overlap[l], co.overlap)) << "group " << group << " lane " << l;
      double s2 = 0;
      for (int d = 0; d < Dim; ++d) s2 += sh[l][d] * sh[l][d];
      if (!co.sliding) ++paths.sticking;
      else if (s2 != 0.0) ++paths.rewound;
      else ++paths.cleared;
    }
  }
}

template <class Law>
Law make_law(bool clip) {
  Law law;
  // N/m; for Hertz (Pa) about the same force at 2e-5 m overlap of 1 mm grains
  // (Hertz's factor sqrt(overlap R_eff) scales the dashpots too: 1/(s m))
  const double hertz = std::is_same_v<Law, HertzContact> ? 1.0 / std::sqrt(2e-5 * 0.5e-3) : 1.0;
  law.k_n = 2e5 * hertz;
  law.k_t = law.k_n * 2.0 / 7.0;
  law.gamma_n = 5e4 * hertz;  // 1/s
  law.gamma_t = 2.5e4 * hertz;
  law.mu = 0.5;
  law.clip_normal = clip;
  return law;
}

template <int Dim, class Law, int W>
void check_width() {
  for (bool clip : {false, true}) {
    Paths paths;
    compare<Dim, lanes::Lanes<W>>(make_law<Law>(clip), paths);
    std::printf("  %d lanes, %dD %s%s: %d sticking, %d sliding with a history, %d sliding with none\n", W, Dim,
                std::is_same_v<Law, HertzContact> ? "Hertz" : "Hooke", clip ? ", clipped" : "", paths.sticking,
                paths.rewound, paths.cleared);
    // every path of the kernel taken, so that the comparison covers it
    EXPECT_GT(paths.sticking, 100);
    EXPECT_GT(paths.rewound, 100);
    EXPECT_GT(paths.cleared, 100);
  }
}

// both widths this build has (8 lanes only with AVX-512; the engine runs kKernelLanes)
template <int Dim, class Law>
void check() {
  check_width<Dim, Law, 4>();
#ifdef __AVX512F__
  check_width<Dim, Law, 8>();
#endif
}

}  // namespace

TEST(GranularContactLanes, BitwiseEvaluateContact2DHooke) { check<2, HookeContact>(); }
TEST(GranularContactLanes, BitwiseEvaluateContact3DHooke) { check<3, HookeContact>(); }
TEST(GranularContactLanes, BitwiseEvaluateContact2DHertz) { check<2, HertzContact>(); }
TEST(GranularContactLanes, BitwiseEvaluateContact3DHertz) { check<3, HertzContact>(); }
