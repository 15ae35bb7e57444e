// SPDX-License-Identifier: GPL-2.0-only
// Copyright (c) 2026 the DUSTAGG developers (LICENSE)
/* -*- c++ -*- ----------------------------------------------------------
   DUSTAGG: contact mechanics of micron-sized dust aggregates for LAMMPS.

   Pair evaluator of the contact core: pair_contact<Normal, Damping, CH>, one particle-particle contact, one
   force evaluation.
   Part of the device-agnostic contact core: include dust_contact_core.h, not this file.
------------------------------------------------------------------------- */

#ifndef DUSTAGG_DUST_CORE_PAIR_H
#define DUSTAGG_DUST_CORE_PAIR_H

#include "dust_core_booking.h"
#include "dust_core_events.h"
#include "dust_core_damping.h"
#include "dust_core_normal.h"
#include "dust_core_rotation.h"
#include "dust_core_shadow.h"
#include "dust_core_tangential.h"

namespace DustAgg {

/* ======================================================================
   One particle-particle contact, one force evaluation: the evaluator that pair dust/jkr (and later its Kokkos
   functor) calls per neighbor pair.  It does what the step of Seizinger et al. (2012) does for a contact
   (velocity Verlet): creation at delta >= 0 / breaking at delta < -delta_c with the energy booked, JKR/DMT normal force
   and damping, then (channels CH) sliding and rolling corrections on the pointers, twisting integrated and
   clamped, forces and torques.  The caller gathers the inputs, owns the loops and scatters the results.
   History block h (size from ContactLayout), stored tag-canonical and sign-tagged: h = s * C (docs/design.md).
   ====================================================================== */

struct ContactLayout {    // offsets of the history blocks
  int damp, ptr, twist, size;
};

/* The layout of a damping law's block (its doubles, dust_core_registry.h) and the channel bits: [flag | event force
   | damping | pointers n_a^b, n_b^b (6, rolling or sliding) | twist angle (1)]; a disabled channel has no block.
   pair dust/jkr sizes its history fix with it at run time; the kernels take it as a compile-time constant of their
   law and channel template, so that a device kernel keeps the row in registers. */
DUST_INLINE constexpr ContactLayout contact_layout(int damping_doubles, int channels)
{
  const int damp = EVENT_SLOT + 1, ptr = damp + damping_doubles;
  const int twist = ptr + ((channels & (CH_ROLL | CH_SLIDE)) ? 6 : 0);
  return ContactLayout{damp, ptr, twist, twist + ((channels & CH_TWIST) ? 1 : 0)};
}

struct PairContactInput {
  double dx[3];              // x_i - x_j
  double vij[3];             // v_i - v_j (half-step velocities inside a step, full-step at setup)
  const double *Ra, *Rb;     // rotation matrices A(q) of a (the lower tag) and b, 9 doubles row-major
                             // (quat_to_rotation: the callers build them once per atom and step); unused without
                             // rolling and sliding
  const double *wa, *wb;     // angular velocities of a and b
  double ra, rb;             // radii of a and b
  double inv_mu;             // 1/m_i + 1/m_j
  double s;                  // +1 if i is a, else -1
  double dt;
  double weight;             // share of this copy of the pair in global sums (1/2 for newton-off ghost pairs)
  bool history_update;       // false during the setup of a run
  bool need_energy = true;   // U_N wanted in the result (energy steps); events compute what they book regardless
  // the shadow bookings (kernels with SHADOW, dust_core_shadow.h): the previous step's total force and torque on a
  // and b (6 doubles each) and their masses
  const double *Fa = nullptr, *Fb = nullptr;
  double ma = 0.0, mb = 0.0;
  double shadow_weight = 0.0;    // the weight of the shadow bookings (weight, or 0: pair_style ... shadow no)
};

struct PairContactResult {
  bool touch;                // the contact exists after this evaluation
  double f_i[3];             // force on i (j gets -f_i)
  double t_i[3], t_j[3];     // torques on i and j
  double u_normal;           // U_N (0 where the input asked for no energy)
  double u_tan[3];           // U_r, U_s, U_t
  double book[Book::N];      // energy booked by this evaluation (weighted)
  double break_total;        // a break's whole entry (break_total_entry); < 0: not resolved by the step; 0: none
  double pending;            // [shadow] a contact created here: the estimate of its Phi, booked on the next step
                             // (weighted; compute dust/energy holds it until then)
};

// after a pointer correction: re-evaluate the pointer forces (into o) and return the energy to book
template <int CH, class Rolling = RollingPointer>
DUST_INLINE double rebook_pointer_forces(const double *n1, const double *n2, const double *nab,
                                         const PairContactInput &in, double R, double inv_r,
                                         const TangentialParams &tp, const double *vab, TangentialOut &o)
{
  TangentialOut after;
  tangential_zero(after);
  pointer_forces<CH, Rolling>(n1, n2, nab, in.ra, in.rb, R, inv_r, tp, after);
  const double booked = correction_booking(o, after, vab, in.wa, in.wb, in.dt);
  o = after;
  return booked;
}

/* The trapezoid defect of the pointer springs over the step n -> n+1 at the trial pointers (o, n1, n2 of this step),
   eps = U(trial) - U_n + (dt/2) (Q_n + Q(trial)).(v_ab, w_a, w_b), Q = (F1, M1, M2): the state of step n rebuilt
   exactly (x_n = x_{n+1} - dt v_{n+1/2}, the body-fixed pointers one rotation step back, rotate_step_back).  Velocity
   Verlet makes the kinetic energy change by the trapezoid work of the applied forces (up to dt^2 |F|^2/8m, which
   telescopes), so a step that corrects the pointers books U_n - U_c - (dt/2)(Q_n + Q_c).(v, w): its
   correction_booking minus eps.  Without it the O(dt^3) defect of every step of steady slipping is lost (it
   telescopes only between corrections): -6e-4 of the sliding work at T_fast/30 on a sliding contact. */
template <int CH, class Rolling = RollingPointer>
DUST_INLINE double pointer_step_defect(const double *n1, const double *n2, const PairContactInput &in, double R,
                                       const TangentialParams &tp, const double *vab, const TangentialOut &o)
{
  const double dt = in.dt;
  const double p[3] = {in.dx[0] - dt * in.vij[0], in.dx[1] - dt * in.vij[1], in.dx[2] - dt * in.vij[2]};
  const double inv_rp = 1.0 / sqrt(dot3(p, p));
  const double nabp[3] = {in.s * inv_rp * p[0], in.s * inv_rp * p[1], in.s * inv_rp * p[2]};
  double n1p[3], n2p[3];
  rotate_step_back(n1, in.wa, dt, n1p);
  rotate_step_back(n2, in.wb, dt, n2p);
  TangentialOut op;
  tangential_zero(op);
  pointer_forces<CH, Rolling>(n1p, n2p, nabp, in.ra, in.rb, R, inv_rp, tp, op);
  return step_defect(op, o, vab, in.wa, in.wb, dt);
}

/* SHADOW: book the jumps of the tangential channels' share of the modified energy Phi at creations, breaks and
   pointer corrections (dust_core_shadow.h; it needs in.Fa, in.Fb, in.ma, in.mb).  Without it the closure of an
   aggregate is first order in dt (2 x 2000 monomers: -2.3e-4 of the dissipation at T_fast/30, -1.1e-5 with it). */
template <class Normal, class Damping, int CH, class Rolling = RollingPointer, bool SHADOW = false>
DUST_FORCE_INLINE void pair_contact(const PairContactInput &in, const ContactScales &sc, const ContactMaterial &cm,
                              const TangentialParams &tp, const ContactLayout &L, double *h, PairContactResult &out)
{
  constexpr bool POINTERS = (CH & (CH_ROLL | CH_SLIDE)) != 0;
  constexpr bool SH = SHADOW && CH != 0;
  constexpr bool LOCATED = EventScheme<Normal>::located;    // [events]
  for (int k = 0; k < 3; ++k) out.f_i[k] = out.t_i[k] = out.t_j[k] = out.u_tan[k] = 0.0;
  for (int k = 0; k < Book::N; ++k) out.book[k] = 0.0;
  out.u_normal = 0.0;
  out.break_total = 0.0;
  out.pending = 0.0;
  out.touch = false;

  const double *dx = in.dx, *vr = in.vij;
  const double s = in.s, dt = in.dt, w = in.weight, inv_mu = in.inv_mu;
  const double rsq = dot3(dx, dx);
  const double radsum = in.ra + in.rb;
  // [events] a row broken on the last step (dust_core_events.h): at the setup of a run it gives the break
  // step's force again, else it is cleared
  if (flag_is_broken(h[0])) {
    if (!in.history_update) {
      const double r = sqrt(rsq);
      const double F = located_break_total<Normal, Damping>(s * h[EVENT_SLOT], fabs(h[0]) - EventFlag::BROKEN,
                                                            radsum - r, Damping::enabled ? s * h[L.damp] : 0.0, sc,
                                                            cm, dt);
      for (int k = 0; k < 3; ++k) out.f_i[k] = F / r * dx[k];
      out.touch = true;
      return;
    }
    // the second half-kick of the break step's force, done at the start of this step (state x_n from x_{n+1})
    const double p[3] = {dx[0] - dt * vr[0], dx[1] - dt * vr[1], dx[2] - dt * vr[2]};
    const double rp = sqrt(dot3(p, p));
    const double F_el = s * h[EVENT_SLOT];
    const double F = located_break_total<Normal, Damping>(F_el, fabs(h[0]) - EventFlag::BROKEN, radsum - rp,
                                                          Damping::enabled ? s * h[L.damp] : 0.0, sc, cm, dt);
    const double J = 0.5 * dt * F, u_before = dot3(vr, p) / rp - J * inv_mu;
    out.book[Book::BREAK] -= w * half_kick_work(0.5 * dt * F_el, J, u_before, inv_mu);
    if (Damping::enabled) out.book[Book::DAMP] -= w * half_kick_work(J - 0.5 * dt * F_el, J, u_before, inv_mu);
    for (int k = 0; k < L.size; ++k) h[k] = 0.0;
  }
  const bool had = (h[0] != 0.0);
  if (!had && rsq >= radsum * radsum) return;    // no contact, none to be made
  // [shadow] created on the last step (its Phi is booked on this one), or a chain open (the event slot holds s S)
  const bool was_created = SH && had && flag_is_created(h[0]);
  const bool open = SH && had && fabs(h[0]) == EventFlag::OPEN;
  const double S_open = open ? s * h[EVENT_SLOT] : 0.0;
  const double r = sqrt(rsq);
  const double delta = radsum - r;
  const double inv_r = 1.0 / r;
  const double nab[3] = {s * inv_r * dx[0], s * inv_r * dx[1], s * inv_r * dx[2]};    // (x_a - x_b)/r

  if (had && !Normal::keeps_contact(delta, sc)) {
    // breaking (delta < -delta_c): the stored elastic energy is lost (Wada et al. 2007).  Inside a step we book what
    // the discrete step removed: U_N at the last state x_n = x_{n+1} - dt v_{n+1/2} (exact for velocity Verlet)
    // minus the work of the last half-kick; the tangential springs as the break's correction (below)
    double flag = 0.0;    // [events]
    double late = 0.0;    // [events] the work of the located break force's second half-kick (next step)
    double F_last = 0.0;    // the elastic force of the last state
    if (in.history_update) {
      const double p[3] = {dx[0] - dt * vr[0], dx[1] - dt * vr[1], dx[2] - dt * vr[2]};
      const double rp = sqrt(dot3(p, p));
      const NormalState last = Normal::evaluate(radsum - rp, sc);
      F_last = last.force;
      const double u_half = dot3(vr, p) / rp;    // after the half-kick
      const double J_el = 0.5 * dt * last.force;
      const double J_d = Damping::enabled ? 0.5 * dt * s * h[L.damp + 2] : 0.0;
      const double J = J_el + J_d;
      const double u_before = u_half - J * inv_mu;
      out.book[Book::BREAK] += w * (last.energy - half_kick_work(J_el, J, u_before, inv_mu));
      if (Damping::enabled) out.book[Book::DAMP] -= w * half_kick_work(J_d, J, u_before, inv_mu);
      if (LOCATED) {
        // [events] the break force of the step (dust_core_events.h: shadow energy and fold), and the work of its
        // two half-kicks; its elastic part kept in the row for the next step and the setup of a run
        const double delta_prev = Damping::enabled ? s * h[L.damp] : radsum - rp;
        const double u_now = dot3(vr, dx) / r;
        double phi, shadow;
        const double F_el = located_break_elastic<Normal, Damping>(radsum - rp, delta, last, (J_el + J_d) * 2.0 / dt, u_now,
                                                          sc, inv_mu, dt, phi, shadow);
        out.book[Book::BREAK] += w * shadow;    // H~ - E of the last sample (break_shadow_offset)
        const double F = located_break_total<Normal, Damping>(F_el, phi, delta, delta_prev, sc, cm, dt);
        h[EVENT_SLOT] = s * F_el;
        // the first half-kick now, the second one on the next step (the row is kept)
        const double J = 0.5 * dt * F;
        out.book[Book::BREAK] -= w * half_kick_work(0.5 * dt * F_el, J, u_now, inv_mu);
        if (Damping::enabled) out.book[Book::DAMP] -= w * half_kick_work(J - 0.5 * dt * F_el, J, u_now, inv_mu);
        late = w * located_break_late_work(F_el, J, u_now, inv_mu, dt);
        for (int k = 0; k < 3; ++k) out.f_i[k] = F / r * dx[k];
        out.touch = true;    // the row is kept for one step: its flag holds phi
        flag = s * (EventFlag::BROKEN + phi);
      }
    } else {
      out.book[Book::BREAK] += w * Normal::evaluate(delta, sc).energy;
    }
    if (CH) {
      // [events] the pointer springs as a correction to nothing: the work deficit of the step,
      // U_n - (dt/2) Q_n.(v, w) (correction_booking() to nothing minus pointer_step_defect); the twist spring at the
      // last step's angle minus the half-kick it gave
      double U = 0.0;
      if (POINTERS) {
        TangentialOut o;
        tangential_zero(o);
        double n1[3], n2[3];
        load_pointers(&h[L.ptr], s, in.Ra, in.Rb, n1, n2);
        pointer_forces<CH, Rolling>(n1, n2, nab, in.ra, in.rb, sc.R, inv_r, tp, o);
        U = o.U_r + o.U_s;
        if (in.history_update) {
          const double vab[3] = {s * vr[0], s * vr[1], s * vr[2]};
          U += 0.5 * dt * (dot3(o.F1, vab) + dot3(o.M1, in.wa) + dot3(o.M2, in.wb)) -
               pointer_step_defect<CH, Rolling>(n1, n2, in, sc.R, tp, vab, o);
        }
      }
      if (CH & CH_TWIST) {
        TangentialOut ot;
        tangential_zero(ot);
        twisting_forces(s * h[L.twist], nab, tp, ot);
        U += ot.U_t;
        if (in.history_update) U -= 0.5 * dt * (dot3(ot.M1, in.wa) + dot3(ot.M2, in.wb));
      }
      out.book[Book::BREAK] += w * U;
      if (SH && in.history_update && !was_created) {
        // the contact's share of Phi leaves with it: the last state rebuilt, or the self part chained by a run (a
        // contact created on the last step has booked none yet: nothing)
        double n1[3] = {0.0, 0.0, 0.0}, n2[3] = {0.0, 0.0, 0.0};
        if (POINTERS) load_pointers(&h[L.ptr], s, in.Ra, in.Rb, n1, n2);
        ShadowOwn own;
        const ShadowPart P = shadow_phi_before<CH, Rolling>(in, sc.R, tp, n1, n2, F_last,
                                                            (CH & CH_TWIST) ? s * h[L.twist] : 0.0, own);
        out.book[Book::BREAK] += in.shadow_weight * ((open ? S_open : P.self) + P.cross);
      }
    }
    if (in.history_update) out.break_total = break_total_entry<Normal>(out.book[Book::BREAK], late);
    // [events] a located break keeps the row one step, flagged with phi (damping: delta_{n-1} for the setup)
    if (LOCATED && flag != 0.0) h[0] = flag;
    else
      for (int k = 0; k < L.size; ++k) h[k] = 0.0;
    return;
  }

  // U_N only where it is used: the creation booking and the energy steps (u_normal); the force is the same
  const NormalState ns =
      (had && !in.need_energy) ? Normal::template evaluate<false>(delta, sc) : Normal::evaluate(delta, sc);
  // [events] the elastic force applied on this step: located creation (its fraction theta in the flag for one step)
  double fel = ns.force;
  double flag = s;
  double f_created = 0.0;    // [shadow] created on the last step: the elastic force it applied there
  double created_live = 0.0;    // [shadow] the creation sample's own H~ - E beyond element 14's smooth term
  if (LOCATED && !had && in.history_update) {
    // the creation force of the step (dust_core_events.h: shadow energy), kept in the row for one step
    const double p[3] = {dx[0] - dt * vr[0], dx[1] - dt * vr[1], dx[2] - dt * vr[2]};
    double theta, shadow;
    fel = located_creation_elastic<Normal, Damping>(radsum - sqrt(dot3(p, p)), delta, ns, dot3(vr, dx) * inv_r, sc, inv_mu,
                                           dt, theta, shadow);
    out.book[Book::CREATE] += w * shadow;    // E - H~ of the creation sample (creation_shadow_offset)
    if (SH && shadow != 0.0) created_live = creation_live_offset(fel, ns.force, inv_mu, dt);
    flag = s * (EventFlag::CREATED + theta);
  } else if (SH && !had && in.history_update) {
    flag = s * EventFlag::CREATED;    // [shadow] events step: the next step books the creation's Phi
  } else if (had && flag_is_created(h[0])) {
    if (in.history_update) {
      // created on the last step: the late work of its located impulse (creation_late_work), then an ordinary contact
      if (LOCATED) {
        const double p[3] = {dx[0] - dt * vr[0], dx[1] - dt * vr[1], dx[2] - dt * vr[2]};
        const double F_last = Normal::evaluate(radsum - sqrt(dot3(p, p)), sc).force;
        out.book[Book::CREATE] -= w * creation_late_work(s * h[EVENT_SLOT], F_last, dot3(vr, dx) * inv_r, dt);
        f_created = s * h[EVENT_SLOT];
      } else if (SH) {
        const double p[3] = {dx[0] - dt * vr[0], dx[1] - dt * vr[1], dx[2] - dt * vr[2]};
        f_created = Normal::evaluate(radsum - sqrt(dot3(p, p)), sc).force;
      }
      h[0] = s;
    } else if (LOCATED) {
      fel = s * h[EVENT_SLOT];
    }
  }
  double fn = fel;
  if (!had) {
    h[0] = flag;
    if (LOCATED) h[EVENT_SLOT] = s * fel;    // [events]
    if (POINTERS) {
      // new contact: n_a = -n_ab, n_b = +n_ab, stored in the body frames (Dominik & Tielens 1995)
      const double na[3] = {-nab[0], -nab[1], -nab[2]};
      store_pointers(&h[L.ptr], s, in.Ra, in.Rb, na, nab);
    }
    if (CH & CH_TWIST) h[L.twist] = 0.0;
    if (SH && in.history_update) {
      // the new contact's Phi is booked on the next step, from this state rebuilt exactly; until then its
      // estimate (the full-step velocities from the last forces) stands in for it in compute dust/energy
      double n1[3] = {0.0, 0.0, 0.0}, n2[3] = {0.0, 0.0, 0.0};
      if (POINTERS) load_pointers(&h[L.ptr], s, in.Ra, in.Rb, n1, n2);
      double vf[3], waf[3], wbf[3];
      shadow_full_velocities(in, +1.0, vr, vf, waf, wbf);
      const double Z[3] = {0.0, 0.0, 0.0};
      const ShadowPart P = shadow_phi<CH, Rolling>(in, sc.R, tp, dx, vf, n1, n2, waf, wbf, 0.0, fel, Z, Z, Z);
      out.pending = in.shadow_weight * (P.self + P.cross + created_live);
    }
  }
  out.touch = true;
  const double u_half = dot3(vr, dx) * inv_r;    // separation speed along dx

  if (Damping::enabled) {
    const int od = L.damp;
    double ddelta;
    if (!had) ddelta = (LOCATED && in.history_update) ? delta / dt : -u_half;    // [events] located: the partial step
    else if (in.history_update) ddelta = (delta - s * h[od]) / dt;    // (delta_n - delta_{n-1})/dt (Seizinger code)
    else ddelta = s * h[od + 1];    // setup of a run: the value this step had when it was integrated
    const double fd = Damping::force(ns.a, ddelta, cm);
    fn += fd;
    if (in.history_update) {
      // damping work of the half-kicks around this step: the second one of the last step's force (stored) and
      // the first one of this step's
      double work = half_kick_work(0.5 * dt * fd, 0.5 * dt * fn, u_half, inv_mu);
      if (had) {
        const double J_d = 0.5 * dt * s * h[od + 2], J = 0.5 * dt * s * h[od + 3];
        work += half_kick_work(J_d, J, u_half - J * inv_mu, inv_mu);
      }
      out.book[Book::DAMP] -= w * work;
    }
    if (in.history_update || !had) {
      h[od] = s * delta;
      h[od + 1] = s * ddelta;
      h[od + 2] = s * fd;
      h[od + 3] = s * fn;
    }
  }

  if (!had) {
    // creation (delta >= 0): U_N jumps from 0 to U_N(delta) and, inside a step, the next half-kick of the elastic
    // force does work; both are booked (they vanish as dt -> 0), so the closure holds to O(dt^2)
    // [events] located: the half-kick of the applied force fel (its late work on the next step)
    const double kick = in.history_update ? half_kick_work(0.5 * dt * fel, 0.5 * dt * fn, u_half, inv_mu) : 0.0;
    out.book[Book::CREATE] -= w * (ns.energy + kick);
  }

  // normal force along dx = x_i - x_j
  for (int k = 0; k < 3; ++k) out.f_i[k] = fn * inv_r * dx[k];
  out.u_normal = ns.energy;

  if (CH) {
    // the order of Seizinger et al. (2012): sliding, then rolling correction on the updated pointers, store the
    // pointers, then forces and torques; twisting integrated (midpoint) and clamped
    // the twist increment first: its square root and division then overlap the pointer work (the same arithmetic)
    double dphi = 0.0;
    if ((CH & CH_TWIST) && in.history_update && had) {
      // midpoint rule with omega(t+dt/2) and the mid-step normal from x_n = x_{n+1} - dt v_{n+1/2}
      double nm[3];
      for (int k = 0; k < 3; ++k) nm[k] = 2.0 * r * nab[k] - dt * s * vr[k];
      const double wab[3] = {in.wa[0] - in.wb[0], in.wa[1] - in.wb[1], in.wa[2] - in.wb[2]};
      dphi = dt * dot3(wab, nm) / sqrt(dot3(nm, nm));
    }
    TangentialOut o;
    tangential_zero(o);
    bool jump_booked = false;    // SH: this step booked the jump of Phi (a correction)
    if (POINTERS) {
      double n1[3], n2[3];
      load_pointers(&h[L.ptr], s, in.Ra, in.Rb, n1, n2);
      pointer_forces<CH, Rolling>(n1, n2, nab, in.ra, in.rb, sc.R, inv_r, tp, o);    // the trial state of this step
      if (in.history_update && had) {
        const double vab[3] = {s * vr[0], s * vr[1], s * vr[2]};
        const bool over_s = (CH & CH_SLIDE) && o.zeta2 > tp.zeta_crit * tp.zeta_crit;
        const bool over_r = (CH & CH_ROLL) && o.xi2 > tp.xi_crit * tp.xi_crit;    // (unchanged by sliding)
        if (over_s || over_r) {
          // each correction books what the step's kicks miss (correction_booking), the first one also the step's
          // defect (pointer_step_defect); forces are then re-evaluated (the checks read |zeta|^2, |xi|^2 of the
          // forces just evaluated: no displacement is recomputed)
          const double eps = pointer_step_defect<CH, Rolling>(n1, n2, in, sc.R, tp, vab, o);
          bool corrected = false;
          if (over_s && correct_sliding_at(n1, n2, nab, in.ra, in.rb, tp, o.zeta2) > 0.0) {
            out.book[Book::SLIDE] +=
                w * (rebook_pointer_forces<CH, Rolling>(n1, n2, nab, in, sc.R, inv_r, tp, vab, o) - eps);
            corrected = true;
          }
          // xi is unchanged by the sliding correction; the check reads it from the forces just evaluated
          if ((CH & CH_ROLL) && o.xi2 > tp.xi_crit * tp.xi_crit &&
              Rolling::correct_at(n1, n2, nab, in.ra, in.rb, tp, o.xi2) > 0.0) {
            out.book[Book::ROLL] += w * (rebook_pointer_forces<CH, Rolling>(n1, n2, nab, in, sc.R, inv_r, tp, vab, o) -
                                         (corrected ? 0.0 : eps));
            corrected = true;
          }
          if (SH && corrected) {
            // the jump of Phi over the corrected step: state n rebuilt with the trial pointers, the estimate of
            // state n+1 with the corrected ones, G of this step; the self part chained through a run (kept in the
            // event slot, the flag OPEN); a contact created on the last step books its appearance at n first
            double t1[3], t2[3];
            load_pointers(&h[L.ptr], s, in.Ra, in.Rb, t1, t2);
            const double pht = (CH & CH_TWIST) ? s * h[L.twist] : 0.0;
            ShadowOwn own;
            const ShadowPart Pk = shadow_phi_before<CH, Rolling>(in, sc.R, tp, t1, t2, was_created ? f_created : fn,
                                                                 pht, own);
            double vf[3], waf[3], wbf[3];
            shadow_full_velocities(in, +1.0, vr, vf, waf, wbf);
            const ShadowPart P1 = shadow_phi<CH, Rolling>(in, sc.R, tp, dx, vf, n1, n2, waf, wbf, pht + dphi, fn,
                                                          own.C, own.Ma, own.Mb);
            const double ws = in.shadow_weight;
            if (was_created) out.book[Book::CREATE] -= ws * (Pk.self + Pk.cross);
            out.book[over_s ? Book::SLIDE : Book::ROLL] +=
                ws * ((open ? S_open : Pk.self) + Pk.cross - P1.self - P1.cross);
            h[EVENT_SLOT] = s * P1.self;
            h[0] = s * EventFlag::OPEN;
            jump_booked = true;
          }
          if (corrected) store_pointers(&h[L.ptr], s, in.Ra, in.Rb, n1, n2);
        }
      }
    }
    if (SH && in.history_update && (was_created || open) && !jump_booked) {
      // the step after a creation: the new contact's share of Phi at its first state, rebuilt exactly; the first
      // step after a run of corrections: the kept estimate of the self part against the state rebuilt exactly
      double t1[3] = {0.0, 0.0, 0.0}, t2[3] = {0.0, 0.0, 0.0};
      if (POINTERS) load_pointers(&h[L.ptr], s, in.Ra, in.Rb, t1, t2);
      ShadowOwn own;
      const ShadowPart Pk = shadow_phi_before<CH, Rolling>(in, sc.R, tp, t1, t2, was_created ? f_created : fn,
                                                           (CH & CH_TWIST) ? s * h[L.twist] : 0.0, own);
      if (was_created) out.book[Book::CREATE] -= in.shadow_weight * (Pk.self + Pk.cross);
      if (open) {
        out.book[(CH & CH_SLIDE) ? Book::SLIDE : Book::ROLL] += in.shadow_weight * (S_open - Pk.self);
        h[0] = s * EventFlag::CONTACT;
      }
    }
    if (CH & CH_TWIST) {
      double phi = s * h[L.twist];
      if (in.history_update && had) {
        phi += dphi;
        out.book[Book::TWIST] += w * correct_twisting(phi, tp);
        h[L.twist] = s * phi;
      }
      twisting_forces(phi, nab, tp, o);
    }
    // F1 and M1 act on a; map to i (s > 0: i = a)
    for (int k = 0; k < 3; ++k) {
      out.f_i[k] += s * o.F1[k];
      out.t_i[k] = (s > 0.0) ? o.M1[k] : o.M2[k];
      out.t_j[k] = (s > 0.0) ? o.M2[k] : o.M1[k];
    }
    out.u_tan[0] = o.U_r;
    out.u_tan[1] = o.U_s;
    out.u_tan[2] = o.U_t;
  }
}

}    // namespace DustAgg

#endif
