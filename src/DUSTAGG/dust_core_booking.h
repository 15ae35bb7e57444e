// SPDX-License-Identifier: GPL-2.0-only
// Copyright (c) 2026 the DUSTAGG developers (LICENSE)
/* -*- c++ -*- ----------------------------------------------------------
   DUSTAGG: contact mechanics of micron-sized dust aggregates for LAMMPS.

   Energy booking of the contact core: the book entries, the energy of a pointer correction inside a step
   and the work of a half-kick.
   Part of the device-agnostic contact core: include dust_contact_core.h, not this file.
------------------------------------------------------------------------- */

#ifndef DUSTAGG_DUST_CORE_BOOKING_H
#define DUSTAGG_DUST_CORE_BOOKING_H

#include "dust_core_tangential.h"

namespace DustAgg {

namespace Book {
  enum { BREAK = 0, CREATE = 1, DAMP = 2, ROLL = 3, SLIDE = 4, TWIST = 5, WALL_WORK = 6, N = 7 };
}

/* Energy booked for one pointer correction inside a velocity-Verlet step: the potential drop minus half the change
   of the generalized force times the step's displacement (dt v_ab, dt w_a, dt w_b at half-step velocities).  The
   kicks of the step use the corrected forces, so this is what the kinetic energy actually loses; in steady plastic
   flow it equals the plastic work k x_c (|x| - x_c), and the closure holds to O(dt^2) without drift. */
DUST_INLINE double correction_booking(const TangentialOut &before, const TangentialOut &after, const double *v_ab,
                                      const double *w_a, const double *w_b, double dt)
{
  double W = 0.0;
  for (int k = 0; k < 3; ++k)
    W += (after.F1[k] - before.F1[k]) * v_ab[k] + (after.M1[k] - before.M1[k]) * w_a[k] +
        (after.M2[k] - before.M2[k]) * w_b[k];
  return (before.U_r + before.U_s) - (after.U_r + after.U_s) - 0.5 * dt * W;
}

/* The trapezoid defect of the pointer springs over one step from state n (prev) to the trial state of this step:
   eps = U_trial - U_n + (dt/2)(Q_n + Q_trial).(v_ab, w_a, w_b), Q = (F1, M1, M2).  A step that corrects the
   pointers books correction_booking() minus eps, i.e. its whole work deficit U_n - U_c - (dt/2)(Q_n + Q_c).(v, w)
   (pointer_step_defect, wall_pointer_step_defect rebuild state n). */
DUST_INLINE double step_defect(const TangentialOut &prev, const TangentialOut &trial, const double *v_ab,
                               const double *w_a, const double *w_b, double dt)
{
  double W = 0.0;
  for (int k = 0; k < 3; ++k)
    W += (prev.F1[k] + trial.F1[k]) * v_ab[k] + (prev.M1[k] + trial.M1[k]) * w_a[k] +
        (prev.M2[k] + trial.M2[k]) * w_b[k];
  return (trial.U_r + trial.U_s) - (prev.U_r + prev.U_s) + 0.5 * dt * W;
}

/* ----------------------------------------------------------------------
   Energy book of events (docs/design.md).  In velocity Verlet a contact force F acts as two half-kicks
   J = (dt/2) F along n (one at the end of its step, one at the start of the next).  The work of the part J_part
   of a half-kick of total J_total on a pair with separation speed u_before (before the kick) and reduced mass mu
   is J_part (u_before + J_total/(2 mu)).  Booking these works at contact creation, breaking and for damping
   makes the closure hold to O(dt^2) for an isolated pair.
------------------------------------------------------------------------- */
DUST_INLINE double half_kick_work(double J_part, double J_total, double u_before, double inv_mu)
{
  return J_part * (u_before + 0.5 * J_total * inv_mu);
}

}    // namespace DustAgg

#endif
