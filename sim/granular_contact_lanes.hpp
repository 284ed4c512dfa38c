#pragma once
// evaluate_contact (granular_contact.hpp) for W grain-grain contacts at once (L =
// lanes::Lanes<W>, W = 4 or 8), written with double_lanes.hpp: the same expressions in the
// same order, lane by lane, so each lane's result is bitwise that of
// evaluate_contact<Dim, Law, true, false, false> with update = true
// (`GranularContactLanes.*` compare them). The case of every step of a run with friction
// and LAMMPS's dashpots (EngineImpl::pair_kernel); set-up steps, full-step dashpots and
// frictionless laws stay with evaluate_contact.
//
// What this form does that the compiler's vectorisation of evaluate_contact cannot: the
// square root of |F_t|^2 and the Coulomb rewind (with its four divisions) are skipped when
// no live lane is near the Coulomb limit, as in most calls. An iteration of the pair loop is
// about 400 instructions, more than the core's reorder window, so the latency of its
// dependency chain is most of its time, and this shortens the chain by a square root and
// a division (docs/engine.md, "The pair loop").
#include "sim/double_lanes.hpp"
#include "sim/granular_contact.hpp"

namespace crater {

template <int Dim, class L>
struct ContactLanesInput {
  using V = typename L::V;
  V del[Dim];  // r_i - r_j (m)
  V rsq;       // |del|^2 (m^2)
  V radi, radj;
  V vr[Dim];   // v_i - v_j (m/s)
  V wi[kSpinComponents<Dim>], wj[kSpinComponents<Dim>];  // spins (rad/s)
  V meff;      // kg
  typename L::Mask live;  // the lanes whose results are used (touching); the others' are any
};

template <int Dim, class L>
struct ContactLanesOutput {
  using V = typename L::V;
  V f[Dim];                        // N, on i
  V tor[kSpinComponents<Dim>];     // torque factor (as ContactOutput::tor)
  V overlap;                       // m
};

// `shear`: the W contacts' Dim history components (m), updated in place.
template <int Dim, class L, class Law>
[[gnu::always_inline]] inline void evaluate_contact_lanes(const Law& law, const ContactLanesInput<Dim, L>& in,
                                                          typename L::V* shear, double dt_s,
                                                          ContactLanesOutput<Dim, L>& out) {
  static_assert(!Law::full_step_dashpot, "full-step dashpots go through evaluate_contact");
  using fl = L;
  using V = typename L::V;
  using M = typename L::Mask;
  const V zero = fl::splat(0.0), one = fl::splat(1.0), dt = fl::splat(dt_s);
  const V k_n = fl::splat(law.k_n), k_t = fl::splat(law.k_t), gamma_n = fl::splat(law.gamma_n),
          gamma_t = fl::splat(law.gamma_t), mu = fl::splat(law.mu);
  const V* del = in.del;
  const V radsum = in.radi + in.radj;
  const V r = fl::sqrt(in.rsq);
  const V rinv = one / r;
  const V rsqinv = one / in.rsq;
  V vnnr = zero;
  for (int d = 0; d < Dim; ++d) vnnr = vnnr + in.vr[d] * del[d];
  const V damp = in.meff * gamma_n * vnnr * rsqinv;
  out.overlap = radsum - r;
  V ccel = k_n * out.overlap * rinv - damp;
  V poly = one;
  if constexpr (Law::is_hertz) {
    poly = Law::pair_scale(out.overlap, in.radi, in.radj, radsum);
    ccel = ccel * poly;
  }
  if (law.clip_normal) ccel = ccel < zero ? zero : ccel;

  V vtr[Dim];
  contact_tangential_velocity<Dim, false>(in, in.vr, in.wi, in.wj, vnnr, rinv, rsqinv, vtr);
  V* sh = shear;
  for (int d = 0; d < Dim; ++d) sh[d] = sh[d] + vtr[d] * dt;
  V shrmag2 = sh[0] * sh[0];  // (evaluate_contact's 0 + s: squares are never -0, so s)
  for (int d = 1; d < Dim; ++d) shrmag2 = shrmag2 + sh[d] * sh[d];
  V rsht = zero;
  for (int d = 0; d < Dim; ++d) rsht = rsht + sh[d] * del[d];
  rsht = rsht * rsqinv;
  for (int d = 0; d < Dim; ++d) sh[d] = sh[d] - rsht * del[d];
  const V mg = in.meff * gamma_t;
  V fs[Dim];
  for (int d = 0; d < Dim; ++d) {
    if constexpr (Law::is_hertz) fs[d] = -poly * (k_t * sh[d] + mg * vtr[d]);
    else fs[d] = -(k_t * sh[d] + mg * vtr[d]);
  }
  V fs2 = fs[0] * fs[0];
  for (int d = 1; d < Dim; ++d) fs2 = fs2 + fs[d] * fs[d];
  const V fn = mu * fl::abs(ccel * r);
  const M near_or_over = (fs2 > fn * fn * fl::splat(kCoulombNear)) & in.live;
  if (fl::any(near_or_over)) [[unlikely]] {
    const V fsm = fl::sqrt(fs2);
    const M slide = near_or_over & (fsm > fn);
    if (fl::any(slide)) {
      const V ratio = fn / fsm;
      const M has_shear = shrmag2 != zero;
      const M rewind = slide & has_shear;
      const M cleared = slide & ~has_shear;
      for (int d = 0; d < Dim; ++d) {
        const V a = mg * vtr[d] / k_t;
        sh[d] = rewind ? ratio * (sh[d] + a) - a : sh[d];
        fs[d] = rewind ? fs[d] * ratio : (cleared ? zero : fs[d]);
      }
    }
  }
  for (int d = 0; d < Dim; ++d) out.f[d] = del[d] * ccel + fs[d];
  if constexpr (Dim == 2) {
    out.tor[0] = rinv * (del[0] * fs[1] - del[1] * fs[0]);
  } else {
    out.tor[0] = rinv * (del[1] * fs[2] - del[2] * fs[1]);
    out.tor[1] = rinv * (del[2] * fs[0] - del[0] * fs[2]);
    out.tor[2] = rinv * (del[0] * fs[1] - del[1] * fs[0]);
  }
}

}  // namespace crater
