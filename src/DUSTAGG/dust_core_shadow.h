// SPDX-License-Identifier: GPL-2.0-only
// Copyright (c) 2026 the DUSTAGG developers (LICENSE)
/* -*- c++ -*- ----------------------------------------------------------
   DUSTAGG: the modified-energy (shadow) part of the tangential channels of one contact, for the bookings of its
   events and pointer corrections (pair_contact).
   Part of the device-agnostic contact core: include dust_contact_core.h, not this file.
------------------------------------------------------------------------- */

#ifndef DUSTAGG_DUST_CORE_SHADOW_H
#define DUSTAGG_DUST_CORE_SHADOW_H

#include "dust_core_tangential.h"

namespace DustAgg {

/* ----------------------------------------------------------------------
   Velocity Verlet keeps the staggered energy E_s = sum m v_{n-1/2}.v_{n+1/2}/2 + U plus
     Phi = (h^2/12) [sum over contacts of U_c''(v, v) + sum over atoms of |F|^2/m + |T|^2/I]
   constant to O(h^4) per smooth step (the modified energy of the Stormer-Verlet scheme; Hairer, Lubich & Wanner
   2006, Geometric Numerical Integration, ch. IX).  A creation, a break or a pointer correction makes Phi jump; what
   the book misses is that jump, O(h^2) per event, which summed over an aggregate's events is an O(dt) closure error.
   One contact's share of Phi in its tangential springs:
     self  = (1/12)[U_P(x + h v) + U_P(x - h v) - 2 U_P(x)] + (h^2/12) k_t ((w_a - w_b).n)^2
             + (h^2/12) [|F1|^2 (1/m_a + 1/m_b) + |M1|^2/I_a + |M2|^2/I_b]        (U_P the pointer springs)
     cross = (h^2/12) 2 [G_a.C/m_a - G_b.C/m_b + G'_a.M1/I_a + G'_b.M2/I_b]
   with C = F1 + F_n n the contact's force on a, and G, G' the force and torque of everything else on the atom, from
   the previous step's totals: G_a = F_a,prev - C_prev.  The bookings (pair_contact) chain the self part through a
   run of corrected steps (in the event slot, flag EventFlag::OPEN), and book the cross part on each corrected step with
   that step's G held fixed: the cross term's rate G.dC/dt + C.dG/dt is this contact's (the first part) and the
   other contacts' (the second), and chaining the whole Phi would book the second part twice.
------------------------------------------------------------------------- */

// h^2 U''(v, v)/12 of a spring whose energy is U0 at the state and Uf, Ub one step forward and back along the
// velocities: the three-point difference, finite where the spring's stiffness is not (the JKR fold at -delta_c)
DUST_INLINE double shadow_curvature3(double Uf, double Ub, double U0)
{
  return (Uf + Ub - 2.0 * U0) / 12.0;
}

// the normal spring's h^2 U_N''(v, v)/12 = (h^2/12)(k_n v_n^2 - F_n |v_t|^2/r), U_N of the centre distance r
// (k_n = dF_n/ddelta, F_n > 0 repulsive; v_n, v2: the normal component and the square of the relative velocity); the
// curvature of the 1-D model whose H~ the located normal events book (dust_core_events.h); live_normal_shadow
// takes the k_n part where a contact is in tension (k_n = 0 here then gives the curvature of the line alone)
DUST_INLINE double shadow_normal_curvature(double dt, double k_n, double F_n, double r, double v_n, double v2)
{
  return dt * dt / 12.0 * (k_n * v_n * v_n - F_n * (v2 - v_n * v_n) / r);
}

struct ShadowPart {
  double self, cross;
};

struct ShadowOwn {    // a contact's force on a and torques on a and b at a state (its share of the atoms' totals)
  double C[3], Ma[3], Mb[3];
};

// the full-step velocities around the step: of state n (sign -1, from the half-step ones v_{n+1/2} and the
// previous step's forces) or the estimate of state n+1 (sign +1, with the same forces); vr = v_i - v_j, s = +1 if
// i is a (the velocities of a, b themselves from in.wa, in.wb; Fa, Fb: force then torque)
template <class In>
DUST_INLINE void shadow_full_velocities(const In &in, double sign, const double *vr, double *vf, double *waf,
                                        double *wbf)
{
  const double h2 = 0.5 * in.dt * sign;
  const double Ia = 0.4 * in.ma * in.ra * in.ra, Ib = 0.4 * in.mb * in.rb * in.rb;
  for (int k = 0; k < 3; ++k) {
    vf[k] = vr[k] + h2 * in.s * (in.Fa[k] / in.ma - in.Fb[k] / in.mb);
    waf[k] = in.wa[k] + h2 * in.Fa[3 + k] / Ia;
    wbf[k] = in.wb[k] + h2 * in.Fb[3 + k] / Ib;
  }
}

/* The springs' curvature along the velocities, h^2 U''(v, v)/12 of the pointer springs (a three-point difference
   along the full-step velocities: (1/12)[U_P(x + h v) + U_P(x - h v) - 2 U_P(x)], U0 = U_P(x)) and of the twist
   spring ((h^2/12) k_t ((w_a - w_b).n)^2), at separation dxs (x_i - x_j), velocities vf (v_i - v_j), waf, wbf and
   lab pointers n1, n2. */
template <int CH, class Rolling, class In>
DUST_INLINE double shadow_spring_curvature(const In &in, double R, const TangentialParams &tp, const double *dxs,
                                           const double *vf, const double *n1, const double *n2, const double *waf,
                                           const double *wbf, double U0)
{
  const double s = in.s, dt = in.dt;
  double H = 0.0;
  if (CH & (CH_ROLL | CH_SLIDE)) {
    const double pf[3] = {dxs[0] + dt * vf[0], dxs[1] + dt * vf[1], dxs[2] + dt * vf[2]};
    const double pb[3] = {dxs[0] - dt * vf[0], dxs[1] - dt * vf[1], dxs[2] - dt * vf[2]};
    const double rf = sqrt(dot3(pf, pf)), rb = sqrt(dot3(pb, pb));
    const double nbf[3] = {s * pf[0] / rf, s * pf[1] / rf, s * pf[2] / rf};
    const double nbb[3] = {s * pb[0] / rb, s * pb[1] / rb, s * pb[2] / rb};
    const double mwa[3] = {-waf[0], -waf[1], -waf[2]}, mwb[3] = {-wbf[0], -wbf[1], -wbf[2]};
    double af[3], bf[3], ab[3], bb[3];
    rotate_step_back(n1, mwa, dt, af);    // one step forward
    rotate_step_back(n2, mwb, dt, bf);
    rotate_step_back(n1, waf, dt, ab);
    rotate_step_back(n2, wbf, dt, bb);
    TangentialOut of, ob;
    tangential_zero(of);
    tangential_zero(ob);
    pointer_forces<CH, Rolling>(af, bf, nbf, in.ra, in.rb, R, 1.0 / rf, tp, of);
    pointer_forces<CH, Rolling>(ab, bb, nbb, in.ra, in.rb, R, 1.0 / rb, tp, ob);
    H += 12.0 * shadow_curvature3(of.U_r + of.U_s, ob.U_r + ob.U_s, U0);
  }
  if (CH & CH_TWIST) {
    const double r0 = sqrt(dot3(dxs, dxs));
    const double wr = s * ((waf[0] - wbf[0]) * dxs[0] + (waf[1] - wbf[1]) * dxs[1] + (waf[2] - wbf[2]) * dxs[2]) / r0;
    H += tp.k_t * dt * dt * wr * wr;
  }
  return H / 12.0;
}

/* The contact's Phi at a state: separation dxs, full-step velocities vf, waf, wbf, lab pointers n1, n2, twist angle
   phi_t (of a), normal force Fn (along dxs); Csub, MsA, MsB: the contact's force on a and torques in the previous
   step's totals (G = F_prev - Csub). */
template <int CH, class Rolling, class In>
DUST_INLINE ShadowPart shadow_phi(const In &in, double R, const TangentialParams &tp, const double *dxs,
                                  const double *vf, const double *n1, const double *n2, const double *waf,
                                  const double *wbf, double phi_t, double Fn, const double *Csub, const double *MsA,
                                  const double *MsB)
{
  const double s = in.s, dt = in.dt;
  const double Ia = 0.4 * in.ma * in.ra * in.ra, Ib = 0.4 * in.mb * in.rb * in.rb;
  const double r0 = sqrt(dot3(dxs, dxs));
  const double nb[3] = {s * dxs[0] / r0, s * dxs[1] / r0, s * dxs[2] / r0};
  TangentialOut o0;
  tangential_zero(o0);
  if (CH & (CH_ROLL | CH_SLIDE)) pointer_forces<CH, Rolling>(n1, n2, nb, in.ra, in.rb, R, 1.0 / r0, tp, o0);
  const double H = shadow_spring_curvature<CH, Rolling>(in, R, tp, dxs, vf, n1, n2, waf, wbf, o0.U_r + o0.U_s);
  if (CH & CH_TWIST) twisting_forces(phi_t, nb, tp, o0);
  const double S = dot3(o0.F1, o0.F1) * (1.0 / in.ma + 1.0 / in.mb) + dot3(o0.M1, o0.M1) / Ia + dot3(o0.M2, o0.M2) / Ib;
  double X = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double C = o0.F1[k] + Fn * nb[k];
    X += (in.Fa[k] - Csub[k]) * C / in.ma - (in.Fb[k] + Csub[k]) * C / in.mb;
    X += (in.Fa[3 + k] - MsA[k]) * o0.M1[k] / Ia + (in.Fb[3 + k] - MsB[k]) * o0.M2[k] / Ib;
  }
  return ShadowPart{H + dt * dt / 12.0 * S, dt * dt / 6.0 * X};
}

/* Phi at a state whose full-step velocities are known: separation dxs, velocities vf (v_i - v_j), waf, wbf, lab
   pointers n1, n2, twist angle phi_t, normal force fn; in.Fa, in.Fb hold the totals of that state, so the contact's
   own share (into own) is subtracted from them. */
template <int CH, class Rolling, class In>
DUST_INLINE ShadowPart shadow_phi_at(const In &in, double R, const TangentialParams &tp, const double *dxs,
                                     const double *vf, const double *waf, const double *wbf, const double *n1,
                                     const double *n2, double fn, double phi_t, ShadowOwn &own)
{
  const double s = in.s;
  const double rp = sqrt(dot3(dxs, dxs));
  const double nb[3] = {s * dxs[0] / rp, s * dxs[1] / rp, s * dxs[2] / rp};
  TangentialOut o0;
  tangential_zero(o0);
  if (CH & (CH_ROLL | CH_SLIDE)) pointer_forces<CH, Rolling>(n1, n2, nb, in.ra, in.rb, R, 1.0 / rp, tp, o0);
  if (CH & CH_TWIST) twisting_forces(phi_t, nb, tp, o0);
  for (int k = 0; k < 3; ++k) {
    own.C[k] = o0.F1[k] + fn * nb[k];
    own.Ma[k] = o0.M1[k];
    own.Mb[k] = o0.M2[k];
  }
  return shadow_phi<CH, Rolling>(in, R, tp, dxs, vf, n1, n2, waf, wbf, phi_t, fn, own.C, own.Ma, own.Mb);
}

/* Phi of the state n this step starts from, rebuilt exactly: x_n = x_{n+1} - dt v_{n+1/2}, the stored pointers t1,
   t2 (lab frame at n+1) one rotation step back, the twist angle phi_t before this step's increment; the contact's
   own share of the previous totals with the normal force fn of this step (into own). */
template <int CH, class Rolling, class In>
DUST_INLINE ShadowPart shadow_phi_before(const In &in, double R, const TangentialParams &tp, const double *t1,
                                         const double *t2, double fn, double phi_t, ShadowOwn &own)
{
  const double dt = in.dt;
  const double *dx = in.dx, *vr = in.vij;
  double a0[3] = {0.0, 0.0, 0.0}, b0[3] = {0.0, 0.0, 0.0};
  if (CH & (CH_ROLL | CH_SLIDE)) {
    rotate_step_back(t1, in.wa, dt, a0);
    rotate_step_back(t2, in.wb, dt, b0);
  }
  const double p0[3] = {dx[0] - dt * vr[0], dx[1] - dt * vr[1], dx[2] - dt * vr[2]};
  double vf[3], waf[3], wbf[3];
  shadow_full_velocities(in, -1.0, vr, vf, waf, wbf);
  return shadow_phi_at<CH, Rolling>(in, R, tp, p0, vf, waf, wbf, a0, b0, fn, phi_t, own);
}

}    // namespace DustAgg

#endif
