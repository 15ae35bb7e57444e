// SPDX-License-Identifier: GPL-2.0-only
// Copyright (c) 2026 the DUSTAGG developers (LICENSE)
/* -*- c++ -*- ----------------------------------------------------------
   DUSTAGG: contact mechanics of micron-sized dust aggregates for LAMMPS.

   Wall evaluator of the contact core: wall_contact<Normal, Damping, CH>, one particle-wall contact, one
   force evaluation.
   Part of the device-agnostic contact core: include dust_contact_core.h, not this file.
------------------------------------------------------------------------- */

#ifndef DUSTAGG_DUST_CORE_WALL_H
#define DUSTAGG_DUST_CORE_WALL_H

#include "dust_core_booking.h"
#include "dust_core_events.h"
#include "dust_core_damping.h"
#include "dust_core_normal.h"
#include "dust_core_rotation.h"
#include "dust_core_shadow.h"
#include "dust_core_tangential.h"

namespace DustAgg {

/* ======================================================================
   One particle-wall contact, one force evaluation (Seizinger et al. 2012): the evaluator of fix wall/dust.
   As pair_contact with the wall forms: R_w = r, infinite wall mass, the wall pointer is nw, sliding is measured
   from an anchor on the wall (stored relative to the wall point P, so it co-moves).  A glued contact never breaks;
   beyond its limit the normal force continues linearly with the equilibrium stiffness (6/5) E* a0.
   History h (per atom and wall, not sign-tagged): flag | event force | damping 4 | pointer n1 (3) | anchor (3) | twist.
   ====================================================================== */
struct WallLayout {
  int damp, ptr, anchor, twist, size;
};

/* The position a wall contact sees: x unwrapped along the wall plane only, x + (sh - (sh.nw) nw) with sh the
   atom's periodic image shift (Domain::unmap(x) - x).  The sliding anchor (a point of the plane, stored relative
   to the wall point) stays valid when the atom is wrapped across a periodic boundary parallel to the wall; the
   shift along the normal is dropped, so the normal distance is that of x itself. */
DUST_INLINE void wall_plane_unwrap(const double *x, const double *sh, const double *nw, double *xu)
{
  const double sn = dot3(sh, nw);
  for (int d = 0; d < 3; ++d) xu[d] = x[d] + (sh[d] - sn * nw[d]);
}

struct WallContactInput {
  const double *x;       // particle position
  double vr[3];          // particle velocity minus wall velocity
  const double *q, *w;   // particle orientation and angular velocity
  double r, inv_m;       // radius and 1/mass
  const double *nw;      // unit wall normal, towards the particle
  const double *P;       // the wall's reference point now
  double dt;
  bool history_update;
  bool glue;
  // the shadow bookings (kernels with SHADOW): the previous step's total force and torque on the particle (6) and
  // its mass
  const double *F = nullptr;
  double m = 0.0;
};

struct WallContactResult {
  bool touch;
  double f[3], t[3];     // force and torque on the particle
  double u_normal, u_tan[3];
  double book[Book::N];
  double break_total;    // a break's whole entry (break_total_entry); < 0: not resolved by the step; 0: none
  double pending;        // [shadow] a contact created here: the estimate of its Phi, booked on the next step
};

template <class Normal>
DUST_INLINE NormalState wall_normal(double delta, const ContactScales &sc, bool beyond)
{
  if (!beyond) return Normal::evaluate(delta, sc);
  // glue: F = F(lim) + k (delta - lim), U = U(lim) + F(lim) (delta - lim) + k (delta - lim)^2/2
  const double lim = -sc.delta_c;
  const NormalState at = Normal::evaluate(lim, sc);
  const double kg = jkr_stiffness(1.0, sc), e = delta - lim;
  NormalState ns;
  ns.a = at.a;
  ns.force = at.force + kg * e;
  ns.energy = at.energy + at.force * e + 0.5 * kg * e * e;
  return ns;
}

template <int CH, class Rolling = RollingPointer>
DUST_INLINE void wall_pointer_forces(const double *x, const double *n1, const double *anchor, const double *nw,
                                     double r, const TangentialParams &tp, TangentialOut &o)
{
  if (CH & CH_ROLL) Rolling::wall_forces(n1, nw, r, tp, o);
  if (CH & CH_SLIDE) wall_sliding_forces(x, n1, anchor, nw, r, tp, o);
}

/* pointer_step_defect of a wall contact: the state of step n is x_n - anchor = (x - anchor) - dt v_r (the anchor
   co-moves with the wall) and the pointer one rotation step back */
template <int CH, class Rolling>
DUST_INLINE double wall_pointer_step_defect(const double *x, const double *n1, const double *anchor,
                                            const WallContactInput &in, const TangentialParams &tp,
                                            const TangentialOut &o)
{
  const double xp[3] = {x[0] - in.dt * in.vr[0], x[1] - in.dt * in.vr[1], x[2] - in.dt * in.vr[2]};
  double n1p[3];
  rotate_step_back(n1, in.w, in.dt, n1p);
  TangentialOut op;
  tangential_zero(op);
  wall_pointer_forces<CH, Rolling>(xp, n1p, anchor, in.nw, in.r, tp, op);
  const double zero[3] = {0, 0, 0};    // the wall does not rotate
  return step_defect(op, o, in.vr, in.w, zero, in.dt);
}

/* [shadow] A wall contact's part of the modified energy Phi (dust_core_shadow.h) with the wall's forms: the particle
   alone moves (mass m, I = 2/5 m r^2), its velocity relative to the wall, the anchor co-moving with the wall.
   Full-step velocities of state n (sign -1) or the estimate of n+1 (+1) from the half-step ones and in.F. */
DUST_INLINE void wall_shadow_velocities(const WallContactInput &in, double sign, double *vf, double *wf)
{
  const double h2 = 0.5 * in.dt * sign, I = 0.4 * in.m * in.r * in.r;
  for (int k = 0; k < 3; ++k) {
    vf[k] = in.vr[k] + h2 * in.F[k] * in.inv_m;
    wf[k] = in.w[k] + h2 * in.F[3 + k] / I;
  }
}

// h^2 U''(v, v)/12 of the wall springs at position xs, pointer n1 (lab), anchor: the three-point difference along
// vf, wf (U0 the springs' energy at the state) and the twist spring's (h^2/12) k_t (w.nw)^2
template <int CH, class Rolling>
DUST_INLINE double wall_spring_curvature(const WallContactInput &in, const TangentialParams &tp, const double *xs,
                                         const double *vf, const double *wf, const double *n1,
                                         const double *anchor, double U0)
{
  const double dt = in.dt;
  double H = 0.0;
  if (CH & (CH_ROLL | CH_SLIDE)) {
    const double xf[3] = {xs[0] + dt * vf[0], xs[1] + dt * vf[1], xs[2] + dt * vf[2]};
    const double xb[3] = {xs[0] - dt * vf[0], xs[1] - dt * vf[1], xs[2] - dt * vf[2]};
    const double mw[3] = {-wf[0], -wf[1], -wf[2]};
    double nf[3], nb[3];
    rotate_step_back(n1, mw, dt, nf);    // one step forward
    rotate_step_back(n1, wf, dt, nb);
    TangentialOut of, ob;
    tangential_zero(of);
    tangential_zero(ob);
    wall_pointer_forces<CH, Rolling>(xf, nf, anchor, in.nw, in.r, tp, of);
    wall_pointer_forces<CH, Rolling>(xb, nb, anchor, in.nw, in.r, tp, ob);
    H += 12.0 * shadow_curvature3(of.U_r + of.U_s, ob.U_r + ob.U_s, U0);
  }
  if (CH & CH_TWIST) {
    const double wn = dot3(wf, in.nw);
    H += tp.k_t * dt * dt * wn * wn;
  }
  return H / 12.0;
}

/* Phi of a wall contact at a state (xs, vf, wf, n1, anchor, twist angle phi_t, normal force Fn): self and cross part
   with G = F_prev - Csub (Csub, Msub: the contact's force and torque in the previous totals; nullptr: this state's,
   returned in own either way) */
template <int CH, class Rolling>
DUST_INLINE ShadowPart wall_shadow_phi(const WallContactInput &in, const TangentialParams &tp, const double *xs,
                                       const double *vf, const double *wf, const double *n1, const double *anchor,
                                       double phi_t, double Fn, const double *Csub, const double *Msub,
                                       ShadowOwn &own)
{
  const double dt = in.dt, I = 0.4 * in.m * in.r * in.r;
  TangentialOut o;
  tangential_zero(o);
  if (CH & (CH_ROLL | CH_SLIDE)) wall_pointer_forces<CH, Rolling>(xs, n1, anchor, in.nw, in.r, tp, o);
  const double H = wall_spring_curvature<CH, Rolling>(in, tp, xs, vf, wf, n1, anchor, o.U_r + o.U_s);
  if (CH & CH_TWIST) wall_twisting_forces(phi_t, in.nw, tp, o);
  for (int k = 0; k < 3; ++k) {
    own.C[k] = o.F1[k] + Fn * in.nw[k];
    own.Ma[k] = o.M1[k];
    own.Mb[k] = 0.0;
  }
  const double *Cs = Csub ? Csub : own.C, *Ms = Msub ? Msub : own.Ma;
  double X = 0.0;
  for (int k = 0; k < 3; ++k) X += (in.F[k] - Cs[k]) * own.C[k] * in.inv_m + (in.F[3 + k] - Ms[k]) * own.Ma[k] / I;
  return ShadowPart{H + dt * dt / 12.0 * (dot3(o.F1, o.F1) * in.inv_m + dot3(o.M1, o.M1) / I), dt * dt / 6.0 * X};
}

// Phi of the state n this step starts from, rebuilt: x_n = x - dt v_r, the trial pointer t1 (lab, n+1) one rotation
// step back, the anchor of the row, phi_t before this step's increment, fn this step's normal force
template <int CH, class Rolling>
DUST_INLINE ShadowPart wall_shadow_phi_before(const WallContactInput &in, const TangentialParams &tp,
                                              const double *t1, const double *anchor, double fn, double phi_t,
                                              ShadowOwn &own)
{
  const double dt = in.dt;
  const double xs[3] = {in.x[0] - dt * in.vr[0], in.x[1] - dt * in.vr[1], in.x[2] - dt * in.vr[2]};
  double n1p[3] = {0.0, 0.0, 0.0};
  if (CH & (CH_ROLL | CH_SLIDE)) rotate_step_back(t1, in.w, dt, n1p);
  double vf[3], wf[3];
  wall_shadow_velocities(in, -1.0, vf, wf);
  return wall_shadow_phi<CH, Rolling>(in, tp, xs, vf, wf, n1p, anchor, phi_t, fn, nullptr, nullptr, own);
}

// the lab pointer and the anchor of a wall row (zero where the channel is off)
template <int CH>
DUST_INLINE void wall_row_pointer(const WallContactInput &in, const WallLayout &L, const double *h, double *n1,
                                  double *anchor)
{
  for (int d = 0; d < 3; ++d) n1[d] = anchor[d] = 0.0;
  if (CH & (CH_ROLL | CH_SLIDE)) body_to_space(in.q, &h[L.ptr], n1);
  if (CH & CH_SLIDE)
    for (int d = 0; d < 3; ++d) anchor[d] = in.P[d] + h[L.anchor + d];
}

/* SHADOW: book the jumps of the tangential channels' share of Phi (as pair_contact; it needs in.F and in.m) */
template <class Normal, class Damping, int CH, class Rolling = RollingPointer, bool SHADOW = false>
DUST_FORCE_INLINE void wall_contact(const WallContactInput &in, const ContactScales &sc, const ContactMaterial &cm,
                                    const TangentialParams &tp, const WallLayout &L, double *h,
                                    WallContactResult &out)
{
  constexpr bool POINTERS = (CH & (CH_ROLL | CH_SLIDE)) != 0;
  constexpr bool LOCATED = EventScheme<Normal>::located;    // [events]
  constexpr bool SH = SHADOW && CH != 0;
  for (int k = 0; k < 3; ++k) out.f[k] = out.t[k] = out.u_tan[k] = 0.0;
  for (int k = 0; k < Book::N; ++k) out.book[k] = 0.0;
  out.u_normal = 0.0;
  out.break_total = 0.0;
  out.pending = 0.0;
  out.touch = false;
  const double *nw = in.nw, *P = in.P, *x = in.x;
  const double r = in.r, dt = in.dt, inv_m = in.inv_m;
  const double delta = r - ((x[0] - P[0]) * nw[0] + (x[1] - P[1]) * nw[1] + (x[2] - P[2]) * nw[2]);
  // [events] a row broken on the last step: its force again at the setup of a run (touch stays false), else cleared
  if (flag_is_broken(h[0])) {
    if (!in.history_update) {
      const double F = located_break_total<Normal, Damping>(h[EVENT_SLOT], fabs(h[0]) - EventFlag::BROKEN, delta,
                                                            Damping::enabled ? h[L.damp] : 0.0, sc, cm, dt);
      for (int d = 0; d < 3; ++d) out.f[d] = F * nw[d];
      return;
    }
    // the second half-kick of the break step's force (as pair_contact)
    const double u = dot3(in.vr, nw);
    const double F_el = h[EVENT_SLOT];
    const double F = located_break_total<Normal, Damping>(F_el, fabs(h[0]) - EventFlag::BROKEN, delta + dt * u,
                                                          Damping::enabled ? h[L.damp] : 0.0, sc, cm, dt);
    const double J = 0.5 * dt * F, u_before = u - J * inv_m;
    out.book[Book::BREAK] -= half_kick_work(0.5 * dt * F_el, J, u_before, inv_m);
    if (Damping::enabled) out.book[Book::DAMP] -= half_kick_work(J - 0.5 * dt * F_el, J, u_before, inv_m);
    for (int m = 0; m < L.size; ++m) h[m] = 0.0;
  }
  const bool had = (h[0] != 0.0);
  if (!had && delta < 0.0) return;
  // [shadow] as pair_contact: created on the last step, or a chain open (the event slot holds S)
  const bool was_created = SH && had && flag_is_created(h[0]);
  const bool open = SH && had && h[0] == EventFlag::OPEN;
  const double S_open = open ? h[EVENT_SLOT] : 0.0;
  const double u = dot3(in.vr, nw);    // separation speed from the wall
  const bool beyond = !Normal::keeps_contact(delta, sc);

  if (had && beyond && !in.glue) {
    // breaking: as pair_contact, with the wall's last position and infinite wall mass
    double flag = 0.0;    // [events]
    double late = 0.0;    // [events] the work of the located break force's second half-kick (next step)
    double F_last = 0.0;    // the elastic force of the last state
    if (in.history_update) {
      const NormalState last = Normal::evaluate(delta + dt * u, sc);    // state at x_n
      F_last = last.force;
      const double J_el = 0.5 * dt * last.force;
      const double J_d = Damping::enabled ? 0.5 * dt * h[L.damp + 2] : 0.0;
      const double J = J_el + J_d;
      const double u_before = u - J * inv_m;
      out.book[Book::BREAK] += last.energy - half_kick_work(J_el, J, u_before, inv_m);
      if (Damping::enabled) out.book[Book::DAMP] -= half_kick_work(J_d, J, u_before, inv_m);
      if (LOCATED) {
        // [events] as pair_contact
        const double delta_prev = Damping::enabled ? h[L.damp] : delta + dt * u;
        double phi, shadow;
        const double F_el = located_break_elastic<Normal, Damping>(delta + dt * u, delta, last, 2.0 * J / dt, u, sc,
                                                                   inv_m, dt, phi, shadow);
        out.book[Book::BREAK] += shadow;
        const double F = located_break_total<Normal, Damping>(F_el, phi, delta, delta_prev, sc, cm, dt);
        h[EVENT_SLOT] = F_el;
        const double Jb = 0.5 * dt * F;    // the first half-kick now, the second one on the next step
        out.book[Book::BREAK] -= half_kick_work(0.5 * dt * F_el, Jb, u, inv_m);
        if (Damping::enabled) out.book[Book::DAMP] -= half_kick_work(Jb - 0.5 * dt * F_el, Jb, u, inv_m);
        late = located_break_late_work(F_el, Jb, u, inv_m, dt);
        for (int d = 0; d < 3; ++d) out.f[d] = F * nw[d];
        flag = EventFlag::BROKEN + phi;
      }
    } else {
      out.book[Book::BREAK] += Normal::evaluate(delta, sc).energy;
    }
    if (CH) {
      TangentialOut o;
      tangential_zero(o);
      double eps = 0.0;
      if (POINTERS) {
        double n1[3];
        body_to_space(in.q, &h[L.ptr], n1);
        double anchor[3] = {0, 0, 0};
        if (CH & CH_SLIDE)
          for (int d = 0; d < 3; ++d) anchor[d] = P[d] + h[L.anchor + d];
        wall_pointer_forces<CH, Rolling>(x, n1, anchor, nw, r, tp, o);
        // [events] as pair_contact: pointer springs as a correction to nothing (the step's work deficit)
        if (in.history_update) eps = wall_pointer_step_defect<CH, Rolling>(x, n1, anchor, in, tp, o);
      }
      // twist at the last angle
      double U = o.U_r + o.U_s - eps;
      if (in.history_update) U += 0.5 * dt * (dot3(o.F1, in.vr) + dot3(o.M1, in.w));
      if (CH & CH_TWIST) {
        TangentialOut ot;
        tangential_zero(ot);
        wall_twisting_forces(h[L.twist], nw, tp, ot);
        U += ot.U_t;
        if (in.history_update) U -= 0.5 * dt * dot3(ot.M1, in.w);
      }
      out.book[Book::BREAK] += U;
      if (SH && in.history_update && !was_created) {
        // [shadow] the contact's share of Phi leaves with it (as pair_contact)
        double n1[3], anchor[3];
        wall_row_pointer<CH>(in, L, h, n1, anchor);
        ShadowOwn own;
        const ShadowPart Pn = wall_shadow_phi_before<CH, Rolling>(in, tp, n1, anchor, F_last,
                                                                  (CH & CH_TWIST) ? h[L.twist] : 0.0, own);
        out.book[Book::BREAK] += (open ? S_open : Pn.self) + Pn.cross;
      }
    }
    if (in.history_update) out.break_total = break_total_entry<Normal>(out.book[Book::BREAK], late);
    if (LOCATED && flag != 0.0) h[0] = flag;    // [events] kept one step, flagged with phi
    else
      for (int m = 0; m < L.size; ++m) h[m] = 0.0;
    return;
  }

  const NormalState ns = wall_normal<Normal>(delta, sc, beyond);
  // [events] the elastic force applied on this step, as pair_contact
  double fel = ns.force;
  double flag = EventFlag::CONTACT;
  double f_created = 0.0;    // [shadow] created on the last step: the elastic force it applied there
  double created_live = 0.0;    // [shadow] the creation sample's own H~ - E (creation_live_offset, as pair_contact)
  if (LOCATED && !had && in.history_update) {
    double theta, shadow;
    fel = located_creation_elastic<Normal, Damping>(delta + dt * u, delta, ns, u, sc, inv_m, dt, theta, shadow);
    out.book[Book::CREATE] += shadow;
    if (SH && shadow != 0.0) created_live = creation_live_offset(fel, ns.force, inv_m, dt);
    flag = EventFlag::CREATED + theta;
  } else if (SH && !had && in.history_update) {
    flag = EventFlag::CREATED;    // [shadow] events step: the next step books the creation's Phi
  } else if (had && flag_is_created(h[0])) {
    if (in.history_update) {
      if (LOCATED) {    // the late work of the located impulse (as pair_contact)
        const double F_last = Normal::evaluate(delta + dt * u, sc).force;
        out.book[Book::CREATE] -= creation_late_work(h[EVENT_SLOT], F_last, u, dt);
        f_created = h[EVENT_SLOT];
      } else if (SH) {
        f_created = wall_normal<Normal>(delta + dt * u, sc, !Normal::keeps_contact(delta + dt * u, sc)).force;
      }
      h[0] = EventFlag::CONTACT;
    } else if (LOCATED) {
      fel = h[EVENT_SLOT];
    }
  }
  double fn = fel;
  if (!had) {
    h[0] = flag;
    if (LOCATED) h[EVENT_SLOT] = fel;    // [events]
    if (POINTERS) {
      // new contact: n1 = -nw (towards the wall), anchor at the contact point, relative to the wall point
      const double n1[3] = {-nw[0], -nw[1], -nw[2]};
      space_to_body(in.q, n1, &h[L.ptr]);
      if (CH & CH_SLIDE)
        for (int d = 0; d < 3; ++d) h[L.anchor + d] = x[d] + r * n1[d] - P[d];
    }
    if (CH & CH_TWIST) h[L.twist] = 0.0;
    if (SH && in.history_update) {
      // [shadow] the estimate of the new contact's Phi until the next step books it (as pair_contact)
      double n1[3], anchor[3], vf[3], wf[3];
      wall_row_pointer<CH>(in, L, h, n1, anchor);
      wall_shadow_velocities(in, +1.0, vf, wf);
      const double Z[3] = {0.0, 0.0, 0.0};
      ShadowOwn own;
      const ShadowPart Pc = wall_shadow_phi<CH, Rolling>(in, tp, x, vf, wf, n1, anchor, 0.0, fel, Z, Z, own);
      out.pending = Pc.self + Pc.cross + created_live;
    }
  }
  out.touch = true;

  if (Damping::enabled) {
    const int od = L.damp;
    double ddelta;
    if (!had) ddelta = (LOCATED && in.history_update) ? delta / dt : -u;    // [events]
    else if (in.history_update) ddelta = (delta - h[od]) / dt;
    else ddelta = h[od + 1];
    const double fd = Damping::force(ns.a, ddelta, cm);
    fn += fd;
    if (in.history_update) {
      double work = half_kick_work(0.5 * dt * fd, 0.5 * dt * fn, u, inv_m);
      if (had) {
        const double J_d = 0.5 * dt * h[od + 2], J = 0.5 * dt * h[od + 3];
        work += half_kick_work(J_d, J, u - J * inv_m, inv_m);
      }
      out.book[Book::DAMP] -= work;
    }
    if (in.history_update || !had) {
      h[od] = delta;
      h[od + 1] = ddelta;
      h[od + 2] = fd;
      h[od + 3] = fn;
    }
  }
  if (!had) {
    const double kick = in.history_update ? half_kick_work(0.5 * dt * fel, 0.5 * dt * fn, u, inv_m) : 0.0;    // [events] fel
    out.book[Book::CREATE] -= ns.energy + kick;
  }
  for (int d = 0; d < 3; ++d) out.f[d] = fn * nw[d];
  out.u_normal = ns.energy;

  if (CH) {
    TangentialOut o;
    tangential_zero(o);
    bool jump_booked = false;    // [shadow] this step booked the jump of Phi (a correction)
    const double dphi = ((CH & CH_TWIST) && in.history_update && had) ? dt * dot3(in.w, nw) : 0.0;
    if (POINTERS) {
      double n1[3], anchor[3] = {0, 0, 0};
      body_to_space(in.q, &h[L.ptr], n1);
      if (CH & CH_SLIDE)
        for (int d = 0; d < 3; ++d) anchor[d] = P[d] + h[L.anchor + d];
      wall_pointer_forces<CH, Rolling>(x, n1, anchor, nw, r, tp, o);
      if (in.history_update && had) {
        // sliding, then rolling, as in pair_contact; each correction books what the kicks miss
        const double zero[3] = {0, 0, 0};
        bool corrected = false;
        int first = Book::ROLL;    // the entry of the first correction
        // the trial pointer and anchor: the step's defect is booked with the first correction (pointer_step_defect)
        const double n1t[3] = {n1[0], n1[1], n1[2]}, at[3] = {anchor[0], anchor[1], anchor[2]};
        for (int pass = 0; pass < 2; ++pass) {
          const bool fired = (pass == 0) ? ((CH & CH_SLIDE) && wall_correct_sliding(x, n1, anchor, nw, r, tp) > 0.0)
                                         : ((CH & CH_ROLL) && Rolling::wall_correct(n1, anchor, nw, r, tp) > 0.0);
          if (!fired) continue;
          TangentialOut after;
          tangential_zero(after);
          wall_pointer_forces<CH, Rolling>(x, n1, anchor, nw, r, tp, after);
          const double eps = corrected ? 0.0 : wall_pointer_step_defect<CH, Rolling>(x, n1t, at, in, tp, o);
          out.book[pass == 0 ? Book::SLIDE : Book::ROLL] += correction_booking(o, after, in.vr, in.w, zero, dt) - eps;
          o = after;
          if (!corrected) first = (pass == 0) ? Book::SLIDE : Book::ROLL;
          corrected = true;
        }
        if (SH && corrected) {
          // [shadow] the jump of Phi over the corrected step (as pair_contact)
          const double pht = (CH & CH_TWIST) ? h[L.twist] : 0.0;
          ShadowOwn own, own1;
          const ShadowPart Pk = wall_shadow_phi_before<CH, Rolling>(in, tp, n1t, at, was_created ? f_created : fn, pht,
                                                                    own);
          double vf[3], wf[3];
          wall_shadow_velocities(in, +1.0, vf, wf);
          const ShadowPart P1 = wall_shadow_phi<CH, Rolling>(in, tp, x, vf, wf, n1, anchor, pht + dphi, fn, own.C,
                                                             own.Ma, own1);
          if (was_created) out.book[Book::CREATE] -= Pk.self + Pk.cross;
          out.book[first] += (open ? S_open : Pk.self) + Pk.cross - P1.self - P1.cross;
          h[EVENT_SLOT] = P1.self;
          h[0] = EventFlag::OPEN;
          jump_booked = true;
        }
        if (corrected) {
          space_to_body(in.q, n1, &h[L.ptr]);
          if (CH & CH_SLIDE)
            for (int d = 0; d < 3; ++d) h[L.anchor + d] = anchor[d] - P[d];
        }
      }
    }
    if (SH && in.history_update && (was_created || open) && !jump_booked) {
      // [shadow] the step after a creation or after a run of corrections (as pair_contact)
      double n1[3], anchor[3];
      wall_row_pointer<CH>(in, L, h, n1, anchor);
      ShadowOwn own;
      const ShadowPart Pk = wall_shadow_phi_before<CH, Rolling>(in, tp, n1, anchor, was_created ? f_created : fn,
                                                                (CH & CH_TWIST) ? h[L.twist] : 0.0, own);
      if (was_created) out.book[Book::CREATE] -= Pk.self + Pk.cross;
      if (open) {
        out.book[(CH & CH_SLIDE) ? Book::SLIDE : Book::ROLL] += S_open - Pk.self;
        h[0] = EventFlag::CONTACT;
      }
    }
    if (CH & CH_TWIST) {
      double phi = h[L.twist];
      if (in.history_update && had) {
        phi += dphi;    // phi = int w1.nw dt with w(t+dt/2)
        out.book[Book::TWIST] += correct_twisting(phi, tp);
        h[L.twist] = phi;
      }
      wall_twisting_forces(phi, nw, tp, o);
    }
    for (int d = 0; d < 3; ++d) {
      out.f[d] += o.F1[d];
      out.t[d] = o.M1[d];
    }
    out.u_tan[0] = o.U_r;
    out.u_tan[1] = o.U_s;
    out.u_tan[2] = o.U_t;
  }
}

}    // namespace DustAgg

#endif
