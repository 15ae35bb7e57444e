// SPDX-License-Identifier: GPL-2.0-only
// Copyright (c) 2026 the DUSTAGG developers (LICENSE)
/* -*- c++ -*- ----------------------------------------------------------
   DUSTAGG: contact mechanics of micron-sized dust aggregates for LAMMPS.

   Orientation and pointer geometry of the contact core: quaternion rotation matrix, body/space transforms,
   the rotation step, and the sign-tagged body-frame pointers of a pair.
   Part of the device-agnostic contact core: include dust_contact_core.h, not this file.
------------------------------------------------------------------------- */

#ifndef DUSTAGG_DUST_CORE_ROTATION_H
#define DUSTAGG_DUST_CORE_ROTATION_H

#include "dust_core_base.h"

namespace DustAgg {

/* ======================================================================
   Orientation and contact pointers (Dominik & Tielens 1995; Wada et al. 2007; Seizinger et al. 2012).
   Quaternions q = (e0, e1, e2, e3) map body to space frame, v_space = A(q) v_body, with A the Goldstein
   rotation matrix (Goldstein, Classical Mechanics, eq. 4-47'); the Kley & Seizinger (2013) slides print A/2.
   ====================================================================== */

/* A(q) for a unit quaternion, row-major in 9 doubles A[3 k + l] = A_kl: the layout of the per-atom rotation
   matrices the pair style computes once per step (PairContactInput::Ra, Rb), so that a contact transforms its two
   pointers with two matrix-vector products instead of building two matrices */
DUST_FORCE_INLINE void quat_to_rotation(const double *q, double *A)
{
  const double e0 = q[0], e1 = q[1], e2 = q[2], e3 = q[3];
  A[0] = e0 * e0 + e1 * e1 - e2 * e2 - e3 * e3;
  A[1] = 2.0 * (e1 * e2 - e0 * e3);
  A[2] = 2.0 * (e1 * e3 + e0 * e2);
  A[3] = 2.0 * (e1 * e2 + e0 * e3);
  A[4] = e0 * e0 - e1 * e1 + e2 * e2 - e3 * e3;
  A[5] = 2.0 * (e2 * e3 - e0 * e1);
  A[6] = 2.0 * (e1 * e3 - e0 * e2);
  A[7] = 2.0 * (e2 * e3 + e0 * e1);
  A[8] = e0 * e0 - e1 * e1 - e2 * e2 + e3 * e3;
}

// the same as A[3][3]
DUST_FORCE_INLINE void quat_to_matrix(const double *q, double A[3][3]) { quat_to_rotation(q, &A[0][0]); }

// v_space = A v_body, A row-major (quat_to_rotation)
DUST_FORCE_INLINE void rotation_body_to_space(const double *A, const double *vb, double *vs)
{
  for (int k = 0; k < 3; ++k) vs[k] = A[3 * k] * vb[0] + A[3 * k + 1] * vb[1] + A[3 * k + 2] * vb[2];
}

// v_body = A^T v_space
DUST_FORCE_INLINE void rotation_space_to_body(const double *A, const double *vs, double *vb)
{
  for (int k = 0; k < 3; ++k) vb[k] = A[k] * vs[0] + A[3 + k] * vs[1] + A[6 + k] * vs[2];
}

// v_space = A(q) v_body
DUST_FORCE_INLINE void body_to_space(const double *q, const double *vb, double *vs)
{
  double A[9];
  quat_to_rotation(q, A);
  rotation_body_to_space(A, vb, vs);
}

// v_body = A(q)^T v_space
DUST_INLINE void space_to_body(const double *q, const double *vs, double *vb)
{
  double A[9];
  quat_to_rotation(q, A);
  rotation_space_to_body(A, vs, vb);
}

DUST_INLINE void quat_normalize(double *q)
{
  const double n = 1.0 / sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (int k = 0; k < 4; ++k) q[k] *= n;
}

/* One time step of dq/dt = 1/2 (0, omega) (x) q with the mid-step angular velocity omega(t + dt/2) of velocity
   Verlet: q <- (cos(|w| dt/2), sin(|w| dt/2) w/|w|) (x) q, the exact rotation by |w| dt about w (second order in
   dt for varying w, exact for constant w; the norm is kept to round-off and renormalized).
   For |w| dt/2 < 1/4 (every step of a resolved contact) cos x and sin(x)/x are their Taylor series to x^12, whose
   remainder is below 5e-20: exact to round-off without the library calls; larger angles use cos and sin. */
// the rotation of one step, q(t+dt) = r q(t): r = (c, sx w) with c = cos(|w| dt/2), sx = sin(|w| dt/2)/|w|
DUST_FORCE_INLINE void rotation_step_half(const double *w, double dt, double &c, double &sx)
{
  const double wn = sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
  const double half = 0.5 * wn * dt;
  if (half < 0.25) {
    const double x2 = half * half;
    c = 1.0 - x2 * (1.0 / 2 - x2 * (1.0 / 24 - x2 * (1.0 / 720 - x2 * (1.0 / 40320 - x2 * (1.0 / 3628800 -
                                                                                        x2 * (1.0 / 479001600))))));
    const double sinc = 1.0 - x2 * (1.0 / 6 - x2 * (1.0 / 120 - x2 * (1.0 / 5040 - x2 * (1.0 / 362880 -
                                                   x2 * (1.0 / 39916800 - x2 * (1.0 / 6227020800.0))))));
    sx = 0.5 * dt * sinc;    // sin(half)/|w|
  } else {
    c = cos(half);
    sx = sin(half) / wn;
  }
}

DUST_INLINE void quat_rotate_step(double *q, const double *w, double dt)
{
  double c, sx;
  rotation_step_half(w, dt, c, sx);
  const double r0 = c, r1 = sx * w[0], r2 = sx * w[1], r3 = sx * w[2];
  const double q0 = q[0], q1 = q[1], q2 = q[2], q3 = q[3];
  q[0] = r0 * q0 - r1 * q1 - r2 * q2 - r3 * q3;
  q[1] = r0 * q1 + r1 * q0 + r2 * q3 - r3 * q2;
  q[2] = r0 * q2 - r1 * q3 + r2 * q0 + r3 * q1;
  q[3] = r0 * q3 + r1 * q2 - r2 * q1 + r3 * q0;
  quat_normalize(q);
}

// a body-fixed vector one step back: v(t) = r^-1 v(t+dt) for the step rotation r of quat_rotate_step (exact)
DUST_INLINE void rotate_step_back(const double *v, const double *w, double dt, double *out)
{
  double c, sx;
  rotation_step_half(w, dt, c, sx);
  const double u[3] = {-sx * w[0], -sx * w[1], -sx * w[2]};
  double uv[3], uuv[3];
  cross3(u, v, uv);
  cross3(u, uv, uuv);
  for (int k = 0; k < 3; ++k) out[k] = v[k] + 2.0 * (c * uv[k] + uuv[k]);
}

// lab-frame pointers n_a, n_b from the sign-tagged body-frame pointers h[0..5]; Aa, Ab: the rotation matrices of a
// and b (quat_to_rotation)
DUST_FORCE_INLINE void load_pointers(const double *h, double s, const double *Aa, const double *Ab, double *n1,
                                     double *n2)
{
  const double nb1[3] = {s * h[0], s * h[1], s * h[2]}, nb2[3] = {s * h[3], s * h[4], s * h[5]};
  rotation_body_to_space(Aa, nb1, n1);
  rotation_body_to_space(Ab, nb2, n2);
}

DUST_INLINE void store_pointers(double *h, double s, const double *Aa, const double *Ab, const double *n1,
                                const double *n2)
{
  double nb1[3], nb2[3];
  rotation_space_to_body(Aa, n1, nb1);
  rotation_space_to_body(Ab, n2, nb2);
  for (int k = 0; k < 3; ++k) {
    h[k] = s * nb1[k];
    h[3 + k] = s * nb2[k];
  }
}

}    // namespace DustAgg

#endif
