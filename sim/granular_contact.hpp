#pragma once
// The contact kernel shared by grain-grain, grain-intruder and grain-wall contacts: the
// arithmetic of LAMMPS pair gran/hooke/history (and hertz) and fix wall/gran, in the same
// operation order so that results agree to round-off. Generic in the law (a value type
// supplying pair_scale / wall_scale) and in the dimension; Friction = false compiles the
// tangential part and the history away.
#include <cmath>

namespace crater {

// Components of the spin (and torque) vector: z only in 2D.
template <int Dim>
inline constexpr int kSpinComponents = Dim == 2 ? 1 : 3;

// Input of one contact evaluation. del = r_i - r_j (or r_i - wall point), rsq = |del|^2.
template <int Dim>
struct ContactInput {
  double del[Dim];
  double rsq;
  double radi, radj;          // radj = 0 for a wall
  double vr[Dim];             // v_i - v_j
  double wi[kSpinComponents<Dim>], wj[kSpinComponents<Dim>];  // spins (wj = 0 for a wall)
  double meff;
  // The velocities the dashpots see when Law::full_step_dashpot (full_step_dashpot.hpp):
  // predicted end-of-step v_i - v_j and spins. Not read (nor set) otherwise.
  double vd[Dim];
  double wdi[kSpinComponents<Dim>], wdj[kSpinComponents<Dim>];
};

// Tangential velocity at the contact, v_t - (radi w_i + radj w_j) x n (m/s), from the
// relative velocity vr and its normal rate vnnr = vr.del; LAMMPS's arithmetic. T: double
// (In: ContactInput), or lanes of them (ContactLanesInput, granular_contact_lanes.hpp).
template <int Dim, bool IsWall, class In, class T>
[[gnu::always_inline]] inline void contact_tangential_velocity(const In& in, const T* vr, const T* wi, const T* wj,
                                                               T vnnr, T rinv, T rsqinv, T* vtr) {
  T vt[Dim];
  for (int d = 0; d < Dim; ++d) vt[d] = vr[d] - in.del[d] * vnnr * rsqinv;
  if constexpr (Dim == 2) {
    // only wr3 is non-zero: vtr1 = vt1 - (delz*wr2 - dely*wr3) = vt1 - (0 - dely*wr3)
    const T wr3 = IsWall ? in.radi * wi[0] * rinv : (in.radi * wi[0] + in.radj * wj[0]) * rinv;
    vtr[0] = vt[0] - (0.0 - in.del[1] * wr3);
    vtr[1] = vt[1] - (in.del[0] * wr3 - 0.0);
  } else {
    T wr[3];
    for (int d = 0; d < 3; ++d) wr[d] = IsWall ? in.radi * wi[d] * rinv : (in.radi * wi[d] + in.radj * wj[d]) * rinv;
    vtr[0] = vt[0] - (in.del[2] * wr[1] - in.del[1] * wr[2]);
    vtr[1] = vt[1] - (in.del[0] * wr[2] - in.del[2] * wr[0]);
    vtr[2] = vt[2] - (in.del[1] * wr[0] - in.del[0] * wr[1]);
  }
}

// Output: force on i (on j it is the opposite), the torque factor tor (torque_i -= radi*tor,
// torque_j -= radj*tor), and what the energy ledger needs.
//
// Ledger terms. The applied force splits exactly into springs and dashpots: normal
// del*ccel = spring + fdn, tangential fs = -scale*k_t*s_post + fdt, where s_post is the
// stored shear after this step (after a Coulomb rewind, k_t s_post + m gamma_t v_t equals
// the scaled total, so the dashpot part stays the unscaled -scale*m_eff*gamma_t*v_t). The
// engine charges the dashpots' work with the end-of-step velocities (see
// EngineImpl::account_damping). slide_loss is the shear-spring energy that the history
// update does not return as work: over a step the spring's discrete (velocity-Verlet)
// work is -1/2 k (s_old + s_post).(s_inc - s_old) with s_inc = s_old + v_t dt, its energy
// changes by 1/2 k (|s_post|^2 - |s_old|^2), and the difference is
//   slide_loss = 1/2 k (s_inc - s_post).(s_old + s_post) >= 0,
// the Coulomb rewind plus the rotation of the history into the new tangent plane
// (exact for Hooke; for Hertz the factor `scale` changes with the overlap, so the stiffness
// of the shear spring is not constant and the balance is exact only to that change).
template <int Dim>
struct ContactOutput {
  double f[Dim];
  double tor[kSpinComponents<Dim>];
  double overlap;
  double scale;               // 1 (Hooke) or the Hertz factor
  double vn_rate;             // vnnr / r = relative normal speed (m/s), > 0 separating
  double vtr_sq;              // |v_t|^2 at the contact (m^2/s^2)
  double ft_scale;            // mu|F_n|/|F_t| when sliding, else 1
  double slide_loss;          // J: shear-spring energy removed by the history update (above)
  double fdn[Dim];            // N: normal dashpot force on i (part of f)
  double fdt[Dim];            // N: tangential dashpot force on i (part of f)
  double fst[Dim];            // N: the rest of the tangential force on i (the shear spring,
                              // Coulomb-capped when sliding; part of f), for the ledger
  double rinv;                // 1/m: 1/|del|
  bool sliding;
};

// |F_t|^2 > kCoulombNear (mu |F_n|)^2: the contact is within rounding of the Coulomb
// limit or beyond, and |F_t| is worked out for LAMMPS's test |F_t| > mu |F_n|.
inline constexpr double kCoulombNear = 1.0 - 1e-12;

// Evaluates a touching contact (rsq < radsum^2 checked by the caller). `shear` points at
// Dim history components (ignored when !Friction). `is_wall` selects the wall form of the
// Hertz factor and radsum = radi. `update` is false during set-up (LAMMPS setupflag).
// `Ledger` false skips what only the energy ledger reads (the dashpot and spring parts of
// the force, slide_loss, vn_rate, vtr_sq, scale, ft_scale); the forces are the same.
template <int Dim, class Law, bool Friction, bool IsWall, bool Ledger = true>
[[gnu::always_inline]] inline void evaluate_contact(const Law& law, const ContactInput<Dim>& in, double* shear, double dt,
                             bool update, ContactOutput<Dim>& out) {
  const double r = std::sqrt(in.rsq);
  const double rinv = 1.0 / r;
  const double rsqinv = 1.0 / in.rsq;
  const double radsum = IsWall ? in.radi : in.radi + in.radj;

  // normal component of the relative velocity
  double vnnr = 0;
  for (int d = 0; d < Dim; ++d) vnnr += in.vr[d] * in.del[d];
  // LAMMPS sums vr1*delx + vr2*dely + vr3*delz left to right; the loop above does the same.

  // the dashpots' normal rate: LAMMPS's (half-step) one, or the predicted full-step one
  double vnnr_d = vnnr;
  if constexpr (Law::full_step_dashpot) {
    vnnr_d = 0;
    for (int d = 0; d < Dim; ++d) vnnr_d += in.vd[d] * in.del[d];
  }

  // normal force = contact + damping (times the Hertz factor)
  double damp = in.meff * law.gamma_n * vnnr_d * rsqinv;
  double ccel = law.k_n * (radsum - r) * rinv - damp;
  const double poly = IsWall ? Law::wall_scale(radsum - r, in.radi)
                             : Law::pair_scale(radsum - r, in.radi, in.radj, radsum);
  if constexpr (Law::is_hertz) ccel *= poly;
  // clipped: no attraction; the dashpot's part is then minus the spring's (for the ledger)
  if (law.clip_normal && ccel < 0) {
    ccel = 0;
    damp = law.k_n * (radsum - r) * rinv;
  }

  out.overlap = radsum - r;
  out.sliding = false;
  if constexpr (Ledger) {
    out.rinv = rinv;
    out.scale = poly;
    out.vn_rate = vnnr * rinv;
    out.ft_scale = 1.0;
    out.vtr_sq = 0;
    out.slide_loss = 0;
    const double dn = Law::is_hertz ? damp * poly : damp;
    for (int d = 0; d < Dim; ++d) { out.fdn[d] = -in.del[d] * dn; out.fdt[d] = 0.0; out.fst[d] = 0.0; }
  }

  if constexpr (!Friction) {
    for (int d = 0; d < Dim; ++d) out.f[d] = in.del[d] * ccel;
    for (int d = 0; d < kSpinComponents<Dim>; ++d) out.tor[d] = 0;
    return;
  } else {
    // tangential velocity at the contact: vtr moves the shear spring (the half-step velocity
    // is the step's exact displacement), vtd drives the tangential dashpot
    double vtr[Dim];
    contact_tangential_velocity<Dim, IsWall>(in, in.vr, in.wi, in.wj, vnnr, rinv, rsqinv, vtr);
    double vtd[Dim];  // (a copy the compiler folds away when it is vtr)
    if constexpr (Law::full_step_dashpot)
      contact_tangential_velocity<Dim, IsWall>(in, in.vd, in.wdi, in.wdj, vnnr_d, rinv, rsqinv, vtd);
    else
      for (int d = 0; d < Dim; ++d) vtd[d] = vtr[d];

    double s_old[Dim], s_inc[Dim];
    for (int d = 0; d < Dim; ++d) s_old[d] = shear[d];
    if (update)
      for (int d = 0; d < Dim; ++d) shear[d] += vtr[d] * dt;
    for (int d = 0; d < Dim; ++d) s_inc[d] = shear[d];
    // LAMMPS's shrmag = |shear| is only tested against 0: its square answers the same
    double shrmag2 = 0;
    for (int d = 0; d < Dim; ++d) shrmag2 += shear[d] * shear[d];

    // rotate the shear displacement into the tangent plane
    double rsht = 0;
    for (int d = 0; d < Dim; ++d) rsht += shear[d] * in.del[d];
    rsht *= rsqinv;
    if (update)
      for (int d = 0; d < Dim; ++d) shear[d] -= rsht * in.del[d];

    // tangential force = shear spring + damping (times the Hertz factor)
    double fs[Dim];
    for (int d = 0; d < Dim; ++d) {
      if constexpr (Law::is_hertz) fs[d] = -poly * (law.k_t * shear[d] + in.meff * law.gamma_t * vtd[d]);
      else fs[d] = -(law.k_t * shear[d] + in.meff * law.gamma_t * vtd[d]);
    }
    double fs2 = 0;
    for (int d = 0; d < Dim; ++d) fs2 += fs[d] * fs[d];
    const double fn = law.mu * std::fabs(ccel * r);
    // LAMMPS compares fs = |F_t| with fn; |F_t| is taken only where the squares say the two
    // may be within rounding of each other or beyond (then the test is LAMMPS's, exactly):
    // a sticking contact, the common case, needs no square root
    const bool near_or_over = fs2 > fn * fn * kCoulombNear;
    const double fsm = near_or_over ? std::sqrt(fs2) : 0.0;

    // the dashpot part of fs (computed as fs is, so the split is exact)
    if constexpr (Ledger) {
      for (int d = 0; d < Dim; ++d) {
        if constexpr (Law::is_hertz) out.fdt[d] = -poly * (in.meff * law.gamma_t * vtd[d]);
        else out.fdt[d] = -(in.meff * law.gamma_t * vtd[d]);
      }
    }
    if (near_or_over && fsm > fn) {
      out.sliding = true;
      if (shrmag2 != 0.0) {
        const double ratio = fn / fsm;
        for (int d = 0; d < Dim; ++d) {
          shear[d] = (fn / fsm) * (shear[d] + in.meff * law.gamma_t * vtd[d] / law.k_t) -
                     in.meff * law.gamma_t * vtd[d] / law.k_t;
          fs[d] *= fn / fsm;
        }
        if constexpr (Ledger) out.ft_scale = ratio;
        (void)ratio;
      } else {
        for (int d = 0; d < Dim; ++d) fs[d] = 0.0;
        if constexpr (Ledger) {
          for (int d = 0; d < Dim; ++d) out.fdt[d] = 0.0;
          out.ft_scale = 0.0;
        }
      }
    }
    if (Ledger && update) {
      double loss = 0;
      for (int d = 0; d < Dim; ++d) loss += (s_inc[d] - shear[d]) * (s_old[d] + shear[d]);
      out.slide_loss = 0.5 * law.k_t * poly * loss;
    }

    for (int d = 0; d < Dim; ++d) out.f[d] = in.del[d] * ccel + fs[d];
    if constexpr (Ledger) for (int d = 0; d < Dim; ++d) out.fst[d] = fs[d] - out.fdt[d];
    if constexpr (Dim == 2) {
      out.tor[0] = rinv * (in.del[0] * fs[1] - in.del[1] * fs[0]);
    } else {
      out.tor[0] = rinv * (in.del[1] * fs[2] - in.del[2] * fs[1]);
      out.tor[1] = rinv * (in.del[2] * fs[0] - in.del[0] * fs[2]);
      out.tor[2] = rinv * (in.del[0] * fs[1] - in.del[1] * fs[0]);
    }
    if constexpr (Ledger) {
      double v2 = 0;
      for (int d = 0; d < Dim; ++d) v2 += vtr[d] * vtr[d];
      out.vtr_sq = v2;
    }
  }
}

}  // namespace crater
