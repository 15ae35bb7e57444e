// SPDX-License-Identifier: GPL-2.0-only
// Copyright (c) 2026 the DUSTAGG developers (LICENSE)
/* -*- c++ -*- ----------------------------------------------------------
   DUSTAGG: contact mechanics of micron-sized dust aggregates for LAMMPS.

   Normal laws of the contact core: contact scales, JKR in reduced variables and the a(delta) solve, the
   normal laws NormalJKR and NormalDMT (value types with static functions), and the normal stiffness.
   Part of the device-agnostic contact core: include dust_contact_core.h, not this file.
------------------------------------------------------------------------- */

#ifndef DUSTAGG_DUST_CORE_NORMAL_H
#define DUSTAGG_DUST_CORE_NORMAL_H

#include "dust_core_material.h"

namespace DustAgg {

/* ----------------------------------------------------------------------
   Contact scales from (R, E*, gamma) (Johnson, Kendall & Roberts 1971; Wada et al. 2007).
------------------------------------------------------------------------- */
struct ContactScales {
  double R;         // reduced radius
  double Fc;        // pull-off force scale
  double a0;        // equilibrium contact radius
  double delta0;    // equilibrium compression
  double delta_c;   // critical separation: contact breaks at delta < -delta_c
};

// JKR: F_c = 3 pi gamma R, a0 = (9 pi gamma R^2/E*)^{1/3}, delta0 = a0^2/(3R), delta_c = a0^2/(2 6^{1/3} R)
DUST_INLINE ContactScales jkr_scales(double R, double Estar, double gamma)
{
  ContactScales s;
  s.R = R;
  s.Fc = 3.0 * JkrConst::pi * gamma * R;
  s.a0 = cbrt(9.0 * JkrConst::pi * gamma * R * R / Estar);
  s.delta0 = s.a0 * s.a0 / (3.0 * R);
  s.delta_c = s.a0 * s.a0 / (2.0 * JkrConst::cbrt6 * R);
  return s;
}

// DMT (Derjaguin, Muller & Toporov 1975): F = (4/3) E* R^{1/2} delta^{3/2} - 4 pi gamma R, a = (R delta)^{1/2}.
// Pull-off force F_c = 4 pi gamma R; equilibrium where F = 0; the contact ends at delta = 0 (delta_c = 0).
DUST_INLINE ContactScales dmt_scales(double R, double Estar, double gamma)
{
  ContactScales s;
  s.R = R;
  s.Fc = 4.0 * JkrConst::pi * gamma * R;
  s.delta0 = cbrt(3.0 * JkrConst::pi * gamma * sqrt(R) / Estar);
  s.delta0 *= s.delta0;
  s.a0 = sqrt(R * s.delta0);
  s.delta_c = 0.0;
  return s;
}

/* ----------------------------------------------------------------------
   JKR in reduced variables s = a/a0 (Johnson et al. 1971; Wada et al. 2007 eq. 4):
     delta/delta0 = 3 s^2 - 2 s^{1/2}
     F/F_c        = 4 (s^3 - s^{3/2})
     U/(F_c delta_c) = 4 6^{1/3} [ (4/5) s^5 - (4/3) s^{7/2} + (1/3) s^2 ] - U_raw(s_touch)
------------------------------------------------------------------------- */
DUST_INLINE double jkr_delta_ratio(double s) { return 3.0 * s * s - 2.0 * sqrt(s); }

// with rs = sqrt(s) given (the solve returns it: sqrt(y*y) == y in IEEE arithmetic, so the values are the same)
DUST_FORCE_INLINE double jkr_force_ratio(double s, double rs) { return 4.0 * (s * s * s - s * rs); }
DUST_INLINE double jkr_force_ratio(double s) { return jkr_force_ratio(s, sqrt(s)); }

DUST_FORCE_INLINE double jkr_energy_ratio(double s, double rs)
{
  const double s2 = s * s;
  return 4.0 * JkrConst::cbrt6 * (0.8 * s2 * s2 * s - (4.0 / 3.0) * s2 * s * rs + s2 / 3.0) -
      JkrConst::u_raw_touch;
}
DUST_INLINE double jkr_energy_ratio(double s) { return jkr_energy_ratio(s, sqrt(s)); }

/* Inverse a(delta) on the stable branch a >= a(-delta_c).
   Input e = (delta + delta_c)/delta0 >= 0, the distance from the breaking point.  With y = sqrt(a/a0) and
   y_b = 6^{-1/3}, delta/delta0 = 3y^4 - 2y has its minimum (a double root) exactly at y_b, so we solve for
   t = y - y_b >= 0 the exact shifted quartic
       h(t) = 3 t^4 + 12 y_b t^3 + 18 y_b^2 t^2 = e        (uses 12 y_b^3 = 2),
   which is well conditioned in t.  h is convex and increasing on t >= 0, and t is analytic in u = sqrt(e).
   Start: for e < 9 (delta < 8.2 delta0) the polynomial t/u = P(2u/3 - 1) of degree 13 (Chebyshev interpolant of
   the exact root, relative error < 5e-10); above, the smaller of the two one-term bounds (above the root) refined
   once by the fixed point t = sqrt(e/(c2 + c3 t + 3 t^2)) (now below it).  Newton then converges quadratically
   with an error after a step of at most 1.5 step^2/t (t h''/(2 h') lies in [1/2, 3/2]), so a step below 1e-8 t
   leaves an error < 2e-16 t and ends the loop: about 4 steps from the bounds.  From the polynomial start one
   step suffices (below 5e-10 t), taken without a division: h/h' = u H R with H = h/u^2 and R ~ u/h' a second
   polynomial in the same x (degree 12, relative error < 4e-8, so the step is Newton's to 2e-17 t; the division's
   latency was the largest single cost of the contact after the square roots).
   Returns y = sqrt(a/a0) (jkr_contact_radius_ratio returns s = y^2). */
DUST_FORCE_INLINE double jkr_contact_radius_sqrt_ratio(double e)
{
  constexpr double yb = JkrConst::y_break;
  if (!(e > 0.0)) return sqrt(JkrConst::s_break);    // the breaking point (a constant)
  const double c3 = 12.0 * yb, c2 = 18.0 * yb * yb;
  double t;
  if (e < 9.0) {
    // P in monomials of x = 2u/3 - 1 on [-1, 1] (Estrin's scheme: short dependency chains)
    constexpr double p0 = 0.3261590798341123, p1 = -0.064863170445613003, p2 = 0.021995194481937388,
                     p3 = -0.0086751399413460654, p4 = 0.0036692466331425607, p5 = -0.0016118124795723168,
                     p6 = 0.00072216903535997953, p7 = -0.00032840975515213694, p8 = 0.00015400819167155075,
                     p9 = -6.9251840009800154e-05, p10 = 2.5133077041264838e-05, p11 = -1.2546371884525341e-05,
                     p12 = 1.042873508692667e-05, p13 = -3.8402409399753064e-06;
    // R ~ 1/(P (12 t^2 + 3 c3 t + 2 c2)) = u/h'(t) at t = u P (degree 12, relative error < 4e-8)
    constexpr double w0 = 0.13064795453819508, w1 = -0.04286790151989036, w2 = 0.019980082815661195,
                     w3 = -0.010013926503954919, w4 = 0.005143692807382809, w5 = -0.002651391668500576,
                     w6 = 0.0013771927385711454, w7 = -0.0007591264605484631, w8 = 0.00038423683380415884,
                     w9 = -0.00011580229861082612, w10 = 6.584702142512141e-05, w11 = -9.831559202604296e-05,
                     w12 = 4.423805002187396e-05;
    const double u = sqrt(e);
    const double x = u * (2.0 / 3.0) - 1.0, x2 = x * x, x4 = x2 * x2, x8 = x4 * x4;
    const double q0 = p0 + p1 * x, q1 = p2 + p3 * x, q2 = p4 + p5 * x, q3 = p6 + p7 * x;
    const double q4 = p8 + p9 * x, q5 = p10 + p11 * x, q6 = p12 + p13 * x;
    const double r0 = q0 + q1 * x2, r1 = q2 + q3 * x2, r2 = q4 + q5 * x2;
    const double P = (r0 + r1 * x4) + (r2 + q6 * x4) * x8;
    const double v0 = w0 + w1 * x, v1 = w2 + w3 * x, v2 = w4 + w5 * x, v3 = w6 + w7 * x, v4 = w8 + w9 * x,
                 v5 = w10 + w11 * x;
    const double R = ((v0 + v1 * x2) + (v2 + v3 * x2) * x4) + ((v4 + v5 * x2) + w12 * x4) * x8;
    // one Newton step t - h/h' with h/h' = u H R, H = h/u^2 = P^2 (3 t^2 + c3 t + c2) - 1 (e = u^2): no division
    // on the path, the same step as Newton's to a relative 4e-8 of a step below 1e-9 t
    t = u * P;
    const double H = P * P * ((3.0 * t + c3) * t + c2) - 1.0;
    return yb + (t - (u * R) * H);
  } else {
    const double t_quartic = sqrt(sqrt(e / 3.0));
    const double t_quadratic = sqrt(e / c2);
    t = (t_quartic < t_quadratic) ? t_quartic : t_quadratic;
    t = sqrt(e / (c2 + t * (c3 + 3.0 * t)));
  }
  for (int it = 0; it < 60; ++it) {
    const double h = t * t * (3.0 * t * t + c3 * t + c2) - e;
    const double dh = t * (12.0 * t * t + 3.0 * c3 * t + 2.0 * c2);
    const double step = h / dh;
    t -= step;
    if (!(fabs(step) > 1.0e-8 * t)) break;
  }
  return yb + t;
}

// s = a/a0 for e = (delta + delta_c)/delta0 (see above)
DUST_INLINE double jkr_contact_radius_ratio(double e)
{
  if (!(e > 0.0)) return JkrConst::s_break;
  const double y = jkr_contact_radius_sqrt_ratio(e);
  return y * y;
}

// Contact radius a for compression delta (stable JKR branch, delta >= -delta_c).
DUST_INLINE double jkr_contact_radius(double delta, const ContactScales &sc)
{
  return sc.a0 * jkr_contact_radius_ratio((delta + sc.delta_c) / sc.delta0);
}

/* ----------------------------------------------------------------------
   Normal laws as value types with one static evaluate(); the pair style is templated on them, so the law is chosen
   once per run.  NormalState holds what one contact needs downstream (rolling/sliding/twisting use a0, a, F).
------------------------------------------------------------------------- */
// The force near the break, F = F(-delta_c) + A e^{1/2} + B e + O(e^{3/2}), e = delta + delta_c (the normal law's
// fold(), used by the located events; A = B = 0 where the force has no fold)
struct FoldExpansion {
  double A, B;
};

struct NormalState {
  double a;        // contact radius
  double force;    // elastic normal force, > 0 repulsive
  double energy;   // U_N, zero at delta = 0
};

struct NormalJKR {
  static constexpr bool beyond_contact = true;
  DUST_INLINE static ContactScales scales(double R, const ContactMaterial &m) { return jkr_scales(R, m.Estar, m.gamma); }
  // dF/ddelta at equilibrium (a = a0): (6/5) F_c/delta0 = (6/5) E* a0 (jkr_stiffness at s = 1; time-step advice)
  DUST_INLINE static double stiffness_eq(const ContactScales &sc);
  // contact exists at delta >= 0 (new) and persists while delta >= -delta_c
  DUST_INLINE static bool keeps_contact(double delta, const ContactScales &sc) { return delta >= -sc.delta_c; }
  // dF/ddelta at the state n (jkr_stiffness at s = a/a0; the event steps)
  DUST_INLINE static double stiffness(const NormalState &n, const ContactScales &sc);
  /* the fold at the break, F = F(-delta_c) + A e^{1/2} + B e + O(e^{3/2}), e = delta + delta_c: with
     y = (a/a0)^{1/2} = y_b + t, e/delta0 = 18 y_b^2 t^2 + 12 y_b t^3 + 3 t^4 gives t = (e/delta0)^{1/2}/(18^{1/2} y_b)
     - e/(9 delta0) + ..., and F/F_c = 4 (y^6 - y^3) = -5/9 - 8 y_b^2 t - 2 y_b t^2 + ... (12 y_b^3 = 2), so
     A = -(8 y_b/18^{1/2}) F_c/delta0^{1/2}, B = (8 y_b^2/9 - 1/(9 y_b)) F_c/delta0 */
  DUST_INLINE static FoldExpansion fold(const ContactScales &sc)
  {
    constexpr double yb = JkrConst::y_break;
    FoldExpansion f;
    f.A = -(8.0 * yb / 4.2426406871192851) * sc.Fc / sqrt(sc.delta0);    // 18^{1/2}
    f.B = (8.0 * yb * yb / 9.0 - 1.0 / (9.0 * yb)) * sc.Fc / sc.delta0;
    return f;
  }
  // ENERGY = false leaves energy 0 (steps that need no U_N: the pair's contacts outside energy steps and events)
  template <bool ENERGY = true> DUST_FORCE_INLINE static NormalState evaluate(double delta, const ContactScales &sc)
  {
    NormalState n;
    const double e = (delta + sc.delta_c) / sc.delta0;
    const double y = jkr_contact_radius_sqrt_ratio(e), s = (e > 0.0) ? y * y : JkrConst::s_break;
    n.a = sc.a0 * s;
    n.force = sc.Fc * jkr_force_ratio(s, y);
    n.energy = ENERGY ? sc.Fc * sc.delta_c * jkr_energy_ratio(s, y) : 0.0;
    return n;
  }
};

struct NormalDMT {
  static constexpr bool beyond_contact = false;
  DUST_INLINE static ContactScales scales(double R, const ContactMaterial &m) { return dmt_scales(R, m.Estar, m.gamma); }
  // dF/ddelta at equilibrium (delta = delta0): (3/2) F_c/delta0
  DUST_INLINE static double stiffness_eq(const ContactScales &sc) { return 1.5 * sc.Fc / sc.delta0; }
  DUST_INLINE static bool keeps_contact(double delta, const ContactScales &) { return delta >= 0.0; }
  // dF/ddelta = (3/2) (F_c/delta0) (delta/delta0)^{1/2} = (3/2) (F_c/delta0) a/a0
  DUST_INLINE static double stiffness(const NormalState &n, const ContactScales &sc)
  {
    return 1.5 * sc.Fc / sc.delta0 * n.a / sc.a0;
  }
  // the force ends at delta = 0 with a finite slope (0): no fold
  DUST_INLINE static FoldExpansion fold(const ContactScales &) { return FoldExpansion{0.0, 0.0}; }
  // F = F_c [ (delta/delta0)^{3/2} - 1 ], U = F_c delta0 [ (2/5)(delta/delta0)^{5/2} - delta/delta0 ]
  template <bool ENERGY = true> DUST_FORCE_INLINE static NormalState evaluate(double delta, const ContactScales &sc)
  {
    NormalState n;
    const double d = (delta > 0.0) ? delta : 0.0;
    const double x = d / sc.delta0, sx = sqrt(x);
    n.a = sqrt(sc.R * d);
    n.force = sc.Fc * (x * sx - 1.0);
    n.energy = ENERGY ? sc.Fc * sc.delta0 * (0.4 * x * x * sx - x) : 0.0;
    return n;
  }
};

/* ----------------------------------------------------------------------
   Normal stiffness dF/d(delta), for time-step advice and the small-oscillation test
   (JkrTest.SmallOscillationStiffnessT4).
   JKR: dF/ddelta = (dF/ds)/(ddelta/ds) = 4 F_c (3 s^2 - 1.5 s^{1/2}) / (delta0 (6 s - s^{-1/2}))
------------------------------------------------------------------------- */
DUST_INLINE double jkr_stiffness(double s, const ContactScales &sc)
{
  const double rs = sqrt(s);
  return 4.0 * sc.Fc * (3.0 * s * s - 1.5 * rs) / (sc.delta0 * (6.0 * s - 1.0 / rs));
}

DUST_INLINE double NormalJKR::stiffness_eq(const ContactScales &sc) { return jkr_stiffness(1.0, sc); }
DUST_INLINE double NormalJKR::stiffness(const NormalState &n, const ContactScales &sc)
{
  return jkr_stiffness(n.a / sc.a0, sc);
}

}    // namespace DustAgg

#endif
