// SPDX-License-Identifier: GPL-2.0-only
// Copyright (c) 2026 the DUSTAGG developers (LICENSE)
/* -*- c++ -*- ----------------------------------------------------------
   DUSTAGG: contact events located inside the time step (docs/design.md, "Events inside the step";
   docs/pair_dust_jkr.rst, "Events").  Part of the device-agnostic contact core: include dust_contact_core.h.

   In velocity Verlet the force F_n evaluated at t_n acts as the impulse dt F_n over the window
   [t_n - dt/2, t_n + dt/2].  The normal force of a contact jumps at its creation (delta = 0: from 0 to F(0),
   -8/9 F_c for JKR) and at its break (delta = -delta_c: from F(-delta_c), -5/9 F_c for JKR, to 0); with the plain
   step scheme the impulse of the step holding the event is off by O(dt F), a first-order error in the
   restitution and the sticking velocity that depends on where the event falls in the step.  The located scheme
   finds the fraction of the step at which delta crossed the event on the step's path
   x_{n-1} = x_n - dt v_{n-1/2} and sets the force of the step that detects the event so that the pair continues
   on the level of the energy that velocity Verlet conserves in a smooth contact (its modified energy, below), as
   the exact motion continues on its energy:
     creation (theta, the part of the step after the crossing): the kick that puts (x_n, u_n) on
       H~ = E_free (shadow_creation_force; the located impulse theta dt (F(0) + F_n)/2 + dt F_n/2 where that
       has no solution);
     break (phi, the part of the step before the crossing): the kick that leaves the pair with the free energy
       H~ - U_N(-delta_c), with H~ from the contact's last steps run backwards past the fold of the JKR force
       (shadow_energy_before_fold, shadow_break_force; the fold-aware located impulse where that has no solution).
   The contact flag h[0] carries theta or phi for one step and the history slot EVENT_SLOT the elastic force
   applied on the event step, so that the setup of a following run (restart, 'run N' again) re-applies the same
   force and the next step books its second half-kick: |h0| = 1 contact, 2 + theta contact created on the last
   step, 4 + phi contact broken on the last step (no contact for every other purpose; zeroed on the next step).
------------------------------------------------------------------------- */

#ifndef DUSTAGG_DUST_CONTACT_EVENTS_H
#define DUSTAGG_DUST_CONTACT_EVENTS_H

#include "dust_core_booking.h"
#include "dust_core_damping.h"
#include "dust_core_normal.h"

#include <cmath>

namespace DustAgg {

// The plain step scheme for the normal law N (pair_style ... events step): a wrapper type, so that the scheme is
// a template argument of the kernels, chosen once per run with the law.
template <class N> struct EventsStep : N {};

// break_entry_signed: a break's whole entry below zero marks a break the step did not resolve (break_total_entry)
template <class N> struct EventScheme {
  static constexpr bool located = true;
  static constexpr bool break_entry_signed = N::beyond_contact;
};
template <class N> struct EventScheme<EventsStep<N>> {
  static constexpr bool located = false;
  static constexpr bool break_entry_signed = false;
};

// contact-flag codes (absolute value of h[0]; the sign is the tag order); OPEN: a live contact whose shadow chain is
// open (the event slot holds the chained self part of its Phi, dust_core_shadow.h; the CPU kernels with SHADOW)
namespace EventFlag {
  constexpr double CONTACT = 1.0, OPEN = 1.25, CREATED = 2.0, BROKEN = 4.0;
}
// a live contact: 1, 1.25 or 2 + theta (a zero row and a row broken on the last step are none)
DUST_INLINE bool flag_is_contact(double h0)
{
  const double a = fabs(h0);
  return a != 0.0 && a < 3.5;
}
DUST_INLINE bool flag_is_broken(double h0) { return fabs(h0) > 3.5; }
DUST_INLINE bool flag_is_created(double h0)
{
  const double a = fabs(h0);
  return a > 1.5 && a < 3.5;
}

// the history slot of the elastic force applied on an event step (sign-tagged in the pair's rows); it is the
// normal law's history block of the registry (one double, right after the flag)
constexpr int EVENT_SLOT = 1;

// the fraction as the flag code + fraction stores it (rounded to the spacing of doubles near the code), so that the
// step and the setup of a following run use the same value bitwise
DUST_INLINE double flag_fraction(double code, double frac) { return (code + frac) - code; }

/* The fraction tau in [0, 1] of the step at which g(tau) = g0 + tau (g1 - g0) + A tau (1 - tau) crosses zero,
   g0 >= 0 > g1 (one root in [0, 1]).  A = 0: linear interpolation.  The parabola is the constant-acceleration
   path through both end points (A = a dt^2/2 for the relative acceleration a along delta), which the velocity
   Verlet position update reproduces exactly.  Stable root form (no cancellation at A -> 0). */
DUST_INLINE double event_fraction(double g0, double g1, double A)
{
  if (!(g0 > 0.0)) return 0.0;
  if (!(g1 < 0.0)) return 1.0;
  const double B = (g1 - g0) + A;    // g = g0 + B tau - A tau^2
  const double disc = B * B + 4.0 * A * g0;
  const double den = -B + sqrt(disc > 0.0 ? disc : 0.0);
  const double t = (den > 0.0) ? 2.0 * g0 / den : 1.0;
  return t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
}

// theta: the fraction of the creation step after the crossing of delta = 0, from delta_{n-1} < 0 <= delta_n
DUST_INLINE double creation_fraction(double delta_prev, double delta) { return 1.0 - event_fraction(-delta_prev, -delta, 0.0); }

/* phi: the fraction of the break step before delta = -delta_c, from delta_{n-1} >= -delta_c > delta_n, with the
   curvature of the path from the last force F_{n-1} (> 0 repulsive): d^2 delta/dt^2 = -F inv_mu. */
DUST_INLINE double break_fraction(double delta_prev, double delta, double delta_c, double F_last, double inv_mu,
                                  double dt)
{
  return event_fraction(delta_prev + delta_c, delta + delta_c, -0.5 * F_last * inv_mu * dt * dt);
}

// the elastic force applied on the creation step: impulse theta dt (F(0) + F_n)/2 + dt F_n/2
DUST_INLINE double creation_force(double theta, double F_n, double F_touch)
{
  return 0.5 * F_n + 0.5 * theta * (F_touch + F_n);
}

/* ----------------------------------------------------------------------
   The modified energy of velocity Verlet (backward error analysis; Hairer, Lubich & Wanner 2006, Geometric
   Numerical Integration, ch. IX): on a smooth contact the scheme conserves, for the pair's normal motion,
     H~ = mu u_n^2/2 + U + dt^2 (k u_n^2/12 - F^2/(24 mu)) + O(dt^4)
   (u_n the full-step separation speed, F = dU/ddelta, k = dF/ddelta), and the discrete energy
   E_n = mu u_{n-1/2} u_{n+1/2}/2 + U(delta_n) = H~ - dt^2 (F^2/mu + k u^2)/12 changes per step by the trapezoid
   error of the integral of F over the step.  Free flight has H~ = E = mu u^2/2.  The exact motion keeps its
   energy across a creation (U(0) = 0) and loses U_N(-delta_c) at a break; the located events keep the scheme's:
   an impulse that is exact over the step still leaves the pair O(dt^2) off the level of H~ (the dt^2 terms of
   H~ jump with F at the event), a first-moment (position) error of the late impulse adds O(dt^2 F^2/mu).
------------------------------------------------------------------------- */

/* Creation: the elastic force of the creation step n that puts the pair on H~ = mu u_{n-1/2}^2/2 (its free
   energy): with the full-step speed u~ = u_{n+1/2} - dt F_n/(2 mu) that the following smooth steps carry,
     u~^2 (1 + dt^2 k_n/(6 mu)) = u^2 - 2 U_n/mu + dt^2 F_n^2/(12 mu^2),   F_app = mu (u~ - u)/dt + F_n/2,
   u = u_{n-1/2} < 0 (approach).  F_located where there is no such state (no approach, or no real root). */
DUST_INLINE double shadow_creation_force(double u, double F_n, double U_n, double k_n, double inv_mu, double dt,
                                         double F_located)
{
  const double h2 = dt * dt;
  const double den = 1.0 + h2 * k_n * inv_mu / 6.0;
  const double rhs = (u * u - 2.0 * U_n * inv_mu + h2 * F_n * F_n * inv_mu * inv_mu / 12.0) / den;
  if (!(u < 0.0) || !(den > 0.0) || !(rhs > 0.0)) return F_located;
  return (-sqrt(rhs) - u) / (dt * inv_mu) + 0.5 * F_n;
}

/* Hurwitz zeta(-1/2, a) for a in [0, 1]: sum_{k<4} (a + k)^{1/2} plus the Euler-Maclaurin tail at x = a + 4,
   -(2/3) x^{3/2} + x^{1/2}/2 - x^{-1/2}/24 + x^{-5/2}/1920 - x^{-9/2}/9216 (next term < 1e-8). */
DUST_INLINE double zeta_minus_half(double a)
{
  const double x = a + 4.0, rx = sqrt(x), x2 = x * x;
  const double sum = sqrt(a) + sqrt(a + 1.0) + sqrt(a + 2.0) + sqrt(a + 3.0);
  return sum + rx * (0.5 - x * (2.0 / 3.0)) - 1.0 / (24.0 * rx) + 1.0 / (1920.0 * x2 * rx) -
      1.0 / (9216.0 * x2 * x2 * rx);
}

/* The singular part of H~ - E at the last contact sample before a fold, in closed form (for
   shadow_energy_closed_form, below): with the samples e_j = w dt (phi + j) of the path, the trapezoid errors of
   the integral of A e^{1/2} summed from far (where the smooth relation holds) to the last sample are
   A (w dt)^{3/2} [(2/3) phi^{3/2} - phi^{1/2}/2 + zeta(-1/2, phi)] beyond the smooth k u^2 dt^2/12 term, whose
   k = A/(2 e^{1/2}) diverges there. */
DUST_INLINE double fold_shadow_energy(double A, double wdt, double phi)
{
  const double rp = sqrt(phi);
  return A * wdt * sqrt(wdt) * ((2.0 / 3.0) * phi * rp - 0.5 * rp + zeta_minus_half(phi));
}

/* The fold-aware located break force (the fallback of shadow_break_force): (phi - 1/2) F(-delta_c), the impulse
   beyond the dt F_{n-1} of the last step, minus the error of the midpoint sums of A e^{1/2} over the last
   windows, A (w dt)^{1/2} dt zeta(-1/2, phi) (e_j = w dt (phi + j)). */
DUST_INLINE double break_force(double phi, double F_break, double A, double wdt)
{
  return (phi - 0.5) * F_break - A * sqrt(wdt) * zeta_minus_half(phi);
}

/* H~ of the pair's normal motion at its last contact sample n-1, from the smooth relation
     H~ = E_k + dt^2 (F_k^2/mu + k_k u_k^2)/12,   E_k = mu u_{k-1/2} u_{k+1/2}/2 + U_N(delta_k),
   taken at a sample k before n-1 on the velocity Verlet path of the pair run backwards from (delta_{n-1},
   u_{n-1/2}, F_{n-1}) (the scheme is time-reversible: u_{k-1/2} = u_{k+1/2} - dt F_k/mu, delta_{k-1} = delta_k +
   dt u_{k-1/2}).  Next to the fold k = dF/ddelta ~ e^{-1/2} diverges and the smooth relation fails (all higher terms
   of H~ are singular there); the steps between the fold and sample k are carried exactly instead, since E changes
   per step by the trapezoid error of the integral of F over the step, which the path reproduces.  A last sample
   in compression (delta_{n-1} >= 0: the step jumps the whole tensile branch) is read as it is; else the path goes
   back to the first sample in compression (delta >= 0, the far side of the tensile branch, which also keeps it after
   the contact's creation) or FOLD_BACK_STEPS steps (the path is the isolated pair's: in an aggregate, the fewer
   steps the closer to the real one).  Measured (two silicate monomers, 16 phases, 1.05 to 10 v_s, a 1-D model of the scheme): the restitution
   error at T_n/30 falls from 1.7e-3 ... 5.2e-3 (the closed form below) to 4e-5 ... 2e-4, order > 3 to T_n/480. */
constexpr int FOLD_BACK_STEPS = 4;
// the smooth relation (its dt^2 series) means something only where the step resolves the contact: omega dt <= 1
DUST_INLINE bool smooth_relation_resolved(double k, double inv_mu, double dt) { return dt * dt * k * inv_mu <= 1.0; }
template <class Normal>
DUST_INLINE double shadow_energy_before_fold(double delta_last, double u_half, double F_last, const ContactScales &sc,
                                             double inv_mu, double dt, bool &resolved)
{
  double d = delta_last, uh = u_half, F = F_last;
  for (int j = 0; j < FOLD_BACK_STEPS && d < 0.0; ++j) {
    const double um = uh - dt * F * inv_mu;
    const double dn = d + dt * um;
    if (!(dn >= -sc.delta_c)) break;    // not on the contact's path (round-off at a fold crossing)
    d = dn;
    uh = um;
    F = Normal::template evaluate<false>(dn, sc).force;
  }
  const NormalState ns = Normal::evaluate(d, sc);
  const double um = uh - dt * F * inv_mu, uf = 0.5 * (um + uh), k = Normal::stiffness(ns, sc);
  resolved = smooth_relation_resolved(k, inv_mu, dt);    // at the sample the smooth relation is read at
  return 0.5 * um * uh / inv_mu + ns.energy + dt * dt * (F * F * inv_mu + k * uf * uf) / 12.0;
}

/* H~ at the last contact sample n-1 in closed form, for laws without a fold (DMT; the JKR law reads it from the
   backward path, which measured 100x closer on a break step that jumps the whole tensile branch, 1 m/s at
   T_n/30): E_{n-1} = mu u_{n-3/2} u_{n-1/2}/2 + U_{n-1} (u_{n-3/2} = u -
   dt F_last/mu) plus the smooth term with the fold's linear stiffness B and the leading fold sum,
   H~ = E_{n-1} + dt^2 (F_last^2/mu + B w^2)/12 - fold_shadow_energy, w dt = delta_{n-1} - delta_n. */
DUST_INLINE double shadow_energy_closed_form(double u, double F_last, double U_last, double wdt, double phi,
                                             const FoldExpansion &fold, double inv_mu, double dt)
{
  const double mu = 1.0 / inv_mu, w = wdt / dt;
  const double E = 0.5 * mu * (u - dt * F_last * inv_mu) * u + U_last;
  return E + dt * dt * (F_last * F_last * inv_mu + fold.B * w * w) / 12.0 - fold_shadow_energy(fold.A, wdt, phi);
}

/* Break: the elastic force of the break step n that leaves the pair with the free energy H~ - U_N(-delta_c),
   u = u_{n-1/2} > 0 (separation).  F_located where the energy does not reach (it sticks by energy). */
DUST_INLINE double shadow_break_force(double u, double H, double U_break, double inv_mu, double dt, double F_located)
{
  const double mu = 1.0 / inv_mu;
  const double K = H - U_break;
  if (!(u > 0.0) || !(K > 0.0)) return F_located;
  return (sqrt(2.0 * K * inv_mu) - u) * mu / dt;
}

/* The book of a located event follows the modified energy: the kicks put the pair on a level of H~ (above), so
   the event's entry is the jump of H~ (0 at a creation on H~ = E_free, U_N(-delta_c) at a break on H~ - U_N(-delta_c))
   and E_tot - E_tot(0) holds Verlet's instantaneous E - H~ of the live contacts only.  The discrete works below
   (what the step's kicks did) keep E_tot continuous across the event; the shadow offset added to them, E - H~ at
   the event sample, removes the E - H~ they would freeze in: at a creation the smooth dt^2 (F^2/(24 mu) - k u^2/12)
   of the full-step energy E = mu u^2/2 + U (with the applied force's half-kicks), at a break H~ (the backward
   path) minus E at the last contact sample, which next to the fold, where k ~ e^{-1/2}, is O(dt^{3/2}) and made the many-contact closure of order ~1.5
   (a closure frozen at each event sample).  Not with damping (no H~ level; the located impulse is applied). */
DUST_INLINE double creation_shadow_offset(double F_app, double F_n, double k_n, double u_tilde, double inv_mu,
                                          double dt)
{
  // E - H~ = dt^2 (F_n^2/(24 mu) - k u~^2/12) at (x_n, u~), plus dt^2 (F_app^2 - F_n^2)/(8 mu): the works booked
  // for the creation step's half-kicks (the applied F_app) against those of a smooth step (F_n)
  return dt * dt * (inv_mu * (0.125 * F_app * F_app - F_n * F_n / 12.0) - k_n * u_tilde * u_tilde / 12.0);
}
/* The creation sample's H~ - E against what element 14 of compute dust/energy reads there (the smooth k u^2 term
   and the atoms' -dt^2 F_app^2/(24 mu) of the applied force): creation_shadow_offset is E - H~ at (x_n, u~) for the
   steps after, and at the sample itself, with u_n, the two differ by dt^2 (F_app^2 - F_n^2)/(12 mu) + O(dt^3)
   (a one-step dip of the total at every creation; the pair's pending estimate holds it for that step). */
DUST_INLINE double creation_live_offset(double F_app, double F_n, double inv_mu, double dt)
{
  return dt * dt * (F_app * F_app - F_n * F_n) * inv_mu / 12.0;
}
DUST_INLINE double break_shadow_offset(double H, double u, double F_last, double U_last, double inv_mu, double dt)
{
  const double uf = u - 0.5 * dt * F_last * inv_mu;    // the full-step speed u_{n-1}
  return H - (0.5 * uf * uf / inv_mu + U_last);
}

/* The live counterpart of break_shadow_offset (compute dust/energy, element 14): the contact's part of the normal
   H~ - E at a sample (delta, full-step separation speed u, state ns), as a break there would book it.  At
   delta >= 0, and for laws without a fold, the smooth (dt^2/12) k u^2; in tension (the JKR law) the 1-D pair's
   H~ from its path back past the fold (shadow_energy_before_fold, read at the sample as the break reads it at its
   last one) minus E, without the atoms' part -dt^2 F^2/(24 mu) that the atoms' sum of element 14 holds (the two
   agree to O(dt^4) away from the fold).  Next to the fold k ~ e^{-1/2} diverges and the smooth term is off by
   O(dt^{3/2}): it made a one-step dip of the total at the sample before a break, which the break then took back
   (-2.4e-6 of the dissipation on the 2 x 2000 collision at T_fast/120, bench/README). */
template <class Normal>
DUST_INLINE double live_normal_shadow(double delta, double u, const NormalState &ns, const ContactScales &sc,
                                      double inv_mu, double dt)
{
  const double smooth = dt * dt / 12.0 * Normal::stiffness(ns, sc) * u * u;
  if (!Normal::beyond_contact || delta >= 0.0) return smooth;
  bool resolved = true;
  const double u_next = u + 0.5 * dt * ns.force * inv_mu;    // the pair's own next half-step speed
  const double H = shadow_energy_before_fold<Normal>(delta, u_next, ns.force, sc, inv_mu, dt, resolved);
  if (!resolved) return smooth;    // as the break: no H~ where the step does not resolve the contact
  return break_shadow_offset(H, u_next, ns.force, ns.energy, inv_mu, dt) + dt * dt * ns.force * ns.force * inv_mu / 24.0;
}

/* Energy book of the located events (docs/design.md), each work booked on the step whose kick does it, so the
   closure has no one-step transient:
   creation step n: U_n and the first half-kick of the applied force (half_kick_work, as for the step scheme);
   step n+1:        the second half-kick adds (dt/2)(F_app - F_n) u_{n+1/2} beyond what the trapezoid of the
                    potential over step n -> n+1 accounts for (creation_late_work; the creation entry is O(dt^2));
   break step n:    the first half-kick of the applied break force; step n+1: its second half-kick. */
DUST_INLINE double creation_late_work(double F_app, double F_n, double u_half, double dt)
{
  return 0.5 * dt * (F_app - F_n) * u_half;
}

/* The check of a break (the pair and wall styles stop the run where it is below zero; docs/pair_dust_jkr.rst,
   "Checks").  Both schemes book U_N(delta_n) minus the work of the last half-kick of the contact force (what the
   step removed, so the book closes).
   Located: the break force leaves the pair with the free energy H~ - U_N(-delta_c), so the break's whole entry is the
   adhesion loss up to the step's error; it is below zero only where that has no solution (the located impulse
   instead).  The entry is booked over two steps, the break step and the second half-kick of the break force on the
   next one: on a fast rebound (dt u > delta_c, the last contact state in the repulsive or well range) the break
   force is attractive and large, the break step's share alone is negative and the whole entry positive (silicate
   0.6 um at 4.4 m/s, T_fast/30: -0.28 and +1.11 F_c delta_c), so the check reads the whole entry, the second
   half-kick's work predicted for the pair alone (the velocity after the first half-kick, u + J/mu):
     break_total = break step's entry - (dt/2) F_el (u + 3 J/(2 mu)).
   Step: there is no break force; the contact force ends inside the last window, and the entry holds that window's
   trapezoid error, W - U_N(delta_n) ~ (dt/2) F_n u - U_N(delta_n) (F = dU/ddelta), of either sign and O(dt u F):
   a fast rebound that leaves the repulsive or well range past -delta_c in one step books a negative entry with a
   closing book (the scheme's first-order event error; the creation entry -U_N(delta_1) - W_1 carries the error of
   the first window, of the opposite sign).  Not checked (break_entry_signed false), nor DMT (no adhesive range). */
DUST_INLINE double located_break_late_work(double F_el, double J, double u, double inv_mu, double dt)
{
  return half_kick_work(0.5 * dt * F_el, J, u + J * inv_mu, inv_mu);
}
template <class Normal> DUST_INLINE double break_total_entry(double entry, double late)
{
  return EventScheme<Normal>::break_entry_signed ? entry - late : 0.0;
}

/* The force applied on the break step, from its elastic part F_el (stored in EVENT_SLOT): with damping, plus the
   damping of the part phi of the step before the break at the rate of the step (the damping scheme's lag, as on
   every step), F_d(a(-delta_c), phi (delta_n - delta_{n-1})/dt).  The same at the setup of a run. */
template <class Normal, class Damping>
DUST_INLINE double located_break_total(double F_el, double phi, double delta, double delta_prev,
                                       const ContactScales &sc, const ContactMaterial &cm, double dt)
{
  if (!Damping::enabled) return F_el;
  const NormalState nb = Normal::evaluate(-sc.delta_c, sc);
  return F_el + Damping::force(nb.a, phi * (delta - delta_prev) / dt, cm);
}

/* The elastic force of the break step, at the step that detects it: phi from the path, the fold-aware located
   force and the shadow-energy force (above).  last: the normal state at x_{n-1}; F_last the force applied there
   (damping included); u the separation speed u_{n-1/2}.  H~ from the backward path (JKR), in closed form (DMT);
   shadow: the book's offset H~ - E of the last sample (break_shadow_offset).  With damping the pair does not keep
   H~ and the located force is applied (measured: the shadow-energy force doubles the restitution error at T_n/30, bench/events). */
template <class Normal, class Damping>
DUST_INLINE double located_break_elastic(double delta_prev, double delta, const NormalState &last, double F_last,
                                         double u, const ContactScales &sc, double inv_mu, double dt, double &phi,
                                         double &shadow)
{
  shadow = 0.0;
  phi = flag_fraction(EventFlag::BROKEN, break_fraction(delta_prev, delta, sc.delta_c, F_last, inv_mu, dt));
  const NormalState nb = Normal::evaluate(-sc.delta_c, sc);
  const FoldExpansion fold = Normal::fold(sc);
  const double wdt = (delta_prev - delta > 0.0) ? delta_prev - delta : 0.0;    // > 0 but for round-off
  const double F_loc = break_force(phi, nb.force, fold.A, wdt);
  if (Damping::enabled) return F_loc;
  bool resolved = true;
  const double H = Normal::beyond_contact
      ? shadow_energy_before_fold<Normal>(delta_prev, u, F_last, sc, inv_mu, dt, resolved)
      : shadow_energy_closed_form(u, F_last, last.energy, wdt, phi, fold, inv_mu, dt);
  // a contact the step does not resolve (omega dt > 1 where H~ is read: its series is meaningless there): the
  // located impulse and the book of the step's works, whose sign the break check reads
  if (!resolved) return F_loc;
  shadow = break_shadow_offset(H, u, F_last, last.energy, inv_mu, dt);
  return shadow_break_force(u, H, nb.energy, inv_mu, dt, F_loc);
}

/* The elastic force of the creation step, at the step that detects it: theta from the path (returned), the
   located impulse and the shadow-energy force (the located impulse with damping, as at the break).  ns: the normal
   state at x_n; u = u_{n-1/2}. */
template <class Normal, class Damping>
DUST_INLINE double located_creation_elastic(double delta_prev, double delta, const NormalState &ns, double u,
                                            const ContactScales &sc, double inv_mu, double dt, double &theta,
                                            double &shadow)
{
  theta = flag_fraction(EventFlag::CREATED, creation_fraction(delta_prev, delta));
  shadow = 0.0;
  const double F_loc = creation_force(theta, ns.force, Normal::evaluate(0.0, sc).force);
  if (Damping::enabled) return F_loc;
  const double k = Normal::stiffness(ns, sc);
  if (!smooth_relation_resolved(k, inv_mu, dt)) return F_loc;    // as at the break
  const double F = shadow_creation_force(u, ns.force, ns.energy, k, inv_mu, dt, F_loc);
  // the full-step speed the following smooth steps carry: u_{n+1/2} - dt F_n/(2 mu)
  shadow = creation_shadow_offset(F, ns.force, k, u + dt * (F - 0.5 * ns.force) * inv_mu, inv_mu, dt);
  return F;
}

}    // namespace DustAgg

#endif
