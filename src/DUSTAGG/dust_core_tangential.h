// SPDX-License-Identifier: GPL-2.0-only
// Copyright (c) 2026 the DUSTAGG developers (LICENSE)
/* -*- c++ -*- ----------------------------------------------------------
   DUSTAGG: contact mechanics of micron-sized dust aggregates for LAMMPS.

   Tangential channels of the contact core: stiffnesses and limits, displacements, the exact inelastic
   corrections, forces and torques of rolling, sliding and twisting, their wall forms, and the rolling laws.
   Part of the device-agnostic contact core: include dust_contact_core.h, not this file.
------------------------------------------------------------------------- */

#ifndef DUSTAGG_DUST_CORE_TANGENTIAL_H
#define DUSTAGG_DUST_CORE_TANGENTIAL_H

#include "dust_core_normal.h"
#include "dust_core_rotation.h"

#include <type_traits>

namespace DustAgg {

/* ----------------------------------------------------------------------
   Tangential channels of one contact between particle 1 and 2 (Dominik & Tielens 1995, 1996; Wada et al. 2007),
   in the lab frame: n1, n2 contact pointers (unit), nc = (x1 - x2)/d, radii r1, r2, R = r1 r2/(r1 + r2).
     rolling   xi   = R P (n1 + n2)                  (projected as in DustCollider; P = I - nc nc)
     sliding   zeta = P (r1 n1 - r2 n2)               (= zeta_0 - (zeta_0.nc) nc, zeta_0 = r1 n1 - r2 n2 + (r1 + r2) nc)
     twisting  phi  = int (w1 - w2).nc dt             (integrated by the pair)
   Potentials U = k |.|^2 / 2; forces and torques are their exact gradients at fixed pointers, so energy and
   angular momentum are conserved.
------------------------------------------------------------------------- */
struct TangentialParams {
  double k_r, xi_crit;       // rolling stiffness (4 F_c/R x modifier = 12 pi gamma x modifier) and limit
  double k_s, zeta_crit;     // sliding stiffness 8 a0 G* x modifier, limit (2 - nu) a0/(16 pi) x modifier
  double k_t, phi_crit;      // twisting stiffness (16/3) G_t a0^3 x modifier, limit 1/(16 pi)
};

enum TwistStiffness { TWIST_SERIES = 0, TWIST_MINDLIN = 1 };

/* Stiffnesses and limits (Dominik & Tielens 1995, 1996; Wada et al. 2007; k_r: Seizinger et al. 2012 eq. 17).
   G_t for twisting: TWIST_SERIES uses G1 G2/(G1 + G2) (G/2 for one material; the current Seizinger code and
   DustCollider), TWIST_MINDLIN uses G*_M (Seizinger's original).
   xi_crit, modifiers: material values for this pair (mixed by the caller).  An infinite limit makes a channel
   elastic. */
DUST_INLINE TangentialParams tangential_params(const ContactScales &sc, const ContactMaterial &m, double xi_crit,
                                               double rolling_mod, double sliding_mod, double twisting_mod,
                                               double crit_sliding_mod, int twist_stiffness,
                                               bool twist_inelastic = true)
{
  TangentialParams p;
  p.k_r = rolling_mod * 12.0 * JkrConst::pi * m.gamma;    // 4 F_c/R with F_c = 3 pi gamma R (Seizinger 2012 eq. 17)
  p.xi_crit = xi_crit;
  p.k_s = sliding_mod * 8.0 * sc.a0 * m.Gstar;
  p.zeta_crit = crit_sliding_mod * (2.0 - m.nu_mean) * sc.a0 / (16.0 * JkrConst::pi);
  const double Gt = (twist_stiffness == TWIST_MINDLIN) ? m.Gstar : m.Gseries;
  p.k_t = twisting_mod * 16.0 / 3.0 * Gt * sc.a0 * sc.a0 * sc.a0;
  // elastic twisting (twisting elastic) has no limit; rolling and sliding get theirs as xi_crit, crit_sliding_mod
  p.phi_crit = twist_inelastic ? 1.0 / (16.0 * JkrConst::pi) : INFINITY;
  return p;
}

enum ChannelBits { CH_ROLL = 1, CH_SLIDE = 2, CH_TWIST = 4 };

// tangential parts p_i = P n_i of the two pointers and their normal components c_i = n_i.nc (shared by rolling
// and sliding: both displacements are combinations of p1, p2)
DUST_FORCE_INLINE void pointer_projections(const double *n1, const double *n2, const double *nc, double *p1,
                                           double *p2, double &c1, double &c2)
{
  c1 = dot3(n1, nc);
  c2 = dot3(n2, nc);
  for (int k = 0; k < 3; ++k) {
    p1[k] = n1[k] - c1 * nc[k];
    p2[k] = n2[k] - c2 * nc[k];
  }
}

// xi = R (p1 + p2) = R P (n1 + n2)
DUST_FORCE_INLINE void rolling_displacement_of(const double *p1, const double *p2, double R, double *xi)
{
  for (int k = 0; k < 3; ++k) xi[k] = R * (p1[k] + p2[k]);
}

// zeta = r1 p1 - r2 p2 = P (r1 n1 - r2 n2)
DUST_FORCE_INLINE void sliding_displacement_of(const double *p1, const double *p2, double r1, double r2, double *zeta)
{
  for (int k = 0; k < 3; ++k) zeta[k] = r1 * p1[k] - r2 * p2[k];
}

DUST_FORCE_INLINE void rolling_displacement(const double *n1, const double *n2, const double *nc, double R, double *xi)
{
  double p1[3], p2[3], c1, c2;
  pointer_projections(n1, n2, nc, p1, p2, c1, c2);
  rolling_displacement_of(p1, p2, R, xi);
}

DUST_FORCE_INLINE void sliding_displacement(const double *n1, const double *n2, const double *nc, double r1, double r2,
                                            double *zeta)
{
  double p1[3], p2[3], c1, c2;
  pointer_projections(n1, n2, nc, p1, p2, c1, c2);
  sliding_displacement_of(p1, p2, r1, r2, zeta);
}

/* Set the pointer's tangential part to p_new and restore unit length with the normal component's sign kept:
   n = p_new + sign(n.nc) sqrt(1 - |p_new|^2) nc.  (If |p_new| >= 1 the pointer lies in the contact plane.) */
DUST_INLINE void set_tangential_part(double *n, const double *nc, const double *p_new)
{
  const double z = dot3(n, nc);
  const double pp = dot3(p_new, p_new);
  const double zn = (pp < 1.0) ? sqrt(1.0 - pp) : 0.0;
  const double zs = (z < 0.0) ? -zn : zn;
  for (int k = 0; k < 3; ++k) n[k] = p_new[k] + zs * nc[k];
  if (!(pp < 1.0)) {
    const double inv = 1.0 / sqrt(pp);
    for (int k = 0; k < 3; ++k) n[k] *= inv;
  }
}

/* Inelastic corrections (Dominik & Tielens 1995; Wada et al. 2007, appendix), exact form.  With p_i = P n_i the
   displacements are zeta = r1 p1 - r2 p2 and xi = R (p1 + p2).  Shifting
     sliding:  p1 -= D/(r1 + r2),  p2 += D/(r1 + r2)      -> zeta -= D, xi unchanged
     rolling:  p1 -= D/r1,         p2 -= D/r2             -> xi -= D,   zeta unchanged
   and restoring unit length through the normal components puts the displacement exactly at its critical value
   with its direction kept, for any radii.  To first order this is the Wada et al. (2007, appendix) correction
   n_i <- normalize(n_i -/+ alpha_i D w_i) with the 1/r_i weights; the exact form avoids its O(|D|^2) miss.
   Each returns the plastic work k x_crit (|x| - x_crit) (0 if below critical); the pair style and the wall fix
   book correction_booking() instead, which equals it in steady plastic flow.  The potential drops by
   k (|x|^2 - x_crit^2)/2, which is more by k (|x| - x_crit)^2/2 = O(dt^2), but
   velocity Verlet's kicks use the corrected (critical) force, so the kinetic energy loses exactly the plastic
   work: booking it keeps the closure free of an O(dt) drift.
   correct_*_at take |x|^2 of the current pointers (rolling_forces/sliding_forces leave it in TangentialOut), so
   that the pair's check below the limit costs one compare; the displacement is recomputed only when it fires. */
DUST_INLINE double correct_sliding_at(double *n1, double *n2, const double *nc, double r1, double r2,
                                      const TangentialParams &tp, double z2)
{
  if (!(z2 > tp.zeta_crit * tp.zeta_crit)) return 0.0;
  double p1[3], p2[3], c1, c2, zeta[3];
  pointer_projections(n1, n2, nc, p1, p2, c1, c2);
  sliding_displacement_of(p1, p2, r1, r2, zeta);
  const double f = (1.0 - tp.zeta_crit / sqrt(z2)) / (r1 + r2);
  for (int k = 0; k < 3; ++k) {
    p1[k] -= f * zeta[k];
    p2[k] += f * zeta[k];
  }
  set_tangential_part(n1, nc, p1);
  set_tangential_part(n2, nc, p2);
  return tp.k_s * tp.zeta_crit * (sqrt(z2) - tp.zeta_crit);
}

DUST_INLINE double correct_rolling_at(double *n1, double *n2, const double *nc, double r1, double r2,
                                      const TangentialParams &tp, double x2)
{
  if (!(x2 > tp.xi_crit * tp.xi_crit)) return 0.0;
  const double R = r1 * r2 / (r1 + r2);
  double p1[3], p2[3], c1, c2, xi[3];
  pointer_projections(n1, n2, nc, p1, p2, c1, c2);
  rolling_displacement_of(p1, p2, R, xi);
  const double f = 1.0 - tp.xi_crit / sqrt(x2);
  for (int k = 0; k < 3; ++k) {
    p1[k] -= f * xi[k] / r1;
    p2[k] -= f * xi[k] / r2;
  }
  set_tangential_part(n1, nc, p1);
  set_tangential_part(n2, nc, p2);
  return tp.k_r * tp.xi_crit * (sqrt(x2) - tp.xi_crit);
}

DUST_INLINE double correct_sliding(double *n1, double *n2, const double *nc, double r1, double r2,
                                   const TangentialParams &tp)
{
  double zeta[3];
  sliding_displacement(n1, n2, nc, r1, r2, zeta);
  return correct_sliding_at(n1, n2, nc, r1, r2, tp, dot3(zeta, zeta));
}

DUST_INLINE double correct_rolling(double *n1, double *n2, const double *nc, double r1, double r2,
                                   const TangentialParams &tp)
{
  const double R = r1 * r2 / (r1 + r2);
  double xi[3];
  rolling_displacement(n1, n2, nc, R, xi);
  return correct_rolling_at(n1, n2, nc, r1, r2, tp, dot3(xi, xi));
}

// twisting: clamp |phi| at phi_crit keeping the sign (the Seizinger code clamps only phi > 0); returns the plastic
// work k_t phi_crit (|phi| - phi_crit)
DUST_INLINE double correct_twisting(double &phi, const TangentialParams &tp)
{
  if (!(fabs(phi) > tp.phi_crit)) return 0.0;
  const double removed = tp.k_t * tp.phi_crit * (fabs(phi) - tp.phi_crit);
  phi = (phi > 0.0) ? tp.phi_crit : -tp.phi_crit;
  return removed;
}

/* Forces and torques of the tangential channels (exact gradients).  Adds to F1 (force on 1; F2 = -F1), M1, M2;
   returns the elastic energy.  inv_d = 1/|x1 - x2| (the pair has it: one division per contact). */
struct TangentialOut {
  double F1[3], M1[3], M2[3];
  double U_r, U_s, U_t;
  double xi2, zeta2;    // |xi|^2, |zeta|^2 of the evaluated pointers (the correction checks)
};

DUST_FORCE_INLINE void tangential_zero(TangentialOut &o)
{
  for (int k = 0; k < 3; ++k) o.F1[k] = o.M1[k] = o.M2[k] = 0.0;
  o.U_r = o.U_s = o.U_t = 0.0;
  o.xi2 = o.zeta2 = 0.0;
}

/* rolling and sliding of the pointers, either or both (ROLL, SLIDE), on the shared projections p_i, c_i:
     rolling: U = k_r |xi|^2/2,   F1 = k_r R (c1 + c2) xi/d,       M1 = -k_r R n1 x xi,  M2 = -k_r R n2 x xi
     sliding: U = k_s |zeta|^2/2, F1 = k_s (r1 c1 - r2 c2) zeta/d, M1 = -k_s r1 n1 x zeta, M2 = +k_s r2 n2 x zeta
   with the torques of both as one cross product per pointer: M1 = -n1 x (k_r R xi + k_s r1 zeta),
   M2 = -n2 x (k_r R xi - k_s r2 zeta).  R is used by rolling only, r1, r2 by sliding only. */
template <bool ROLL, bool SLIDE>    // at least one of them
DUST_FORCE_INLINE void pointer_spring_forces(const double *n1, const double *n2, const double *nc, double R, double r1,
                                             double r2, double inv_d, const TangentialParams &tp, TangentialOut &o)
{
  double p1[3], p2[3], c1, c2;
  pointer_projections(n1, n2, nc, p1, p2, c1, c2);
  double g1[3], g2[3], c[3];    // the torque levers: M_i = -n_i x g_i
  if (ROLL) {
    double xi[3];
    rolling_displacement_of(p1, p2, R, xi);
    const double kR = tp.k_r * R, g = kR * (c1 + c2) * inv_d;
    for (int k = 0; k < 3; ++k) {
      o.F1[k] += g * xi[k];
      g1[k] = g2[k] = kR * xi[k];
    }
    o.xi2 = dot3(xi, xi);
    o.U_r = 0.5 * tp.k_r * o.xi2;
  }
  if (SLIDE) {
    double zeta[3];
    sliding_displacement_of(p1, p2, r1, r2, zeta);
    const double g = tp.k_s * (r1 * c1 - r2 * c2) * inv_d, k1 = tp.k_s * r1, k2 = tp.k_s * r2;
    for (int k = 0; k < 3; ++k) {
      o.F1[k] += g * zeta[k];
      g1[k] = ROLL ? g1[k] + k1 * zeta[k] : k1 * zeta[k];
      g2[k] = ROLL ? g2[k] - k2 * zeta[k] : -k2 * zeta[k];
    }
    o.zeta2 = dot3(zeta, zeta);
    o.U_s = 0.5 * tp.k_s * o.zeta2;
  }
  cross3(n1, g1, c);
  for (int k = 0; k < 3; ++k) o.M1[k] -= c[k];
  cross3(n2, g2, c);
  for (int k = 0; k < 3; ++k) o.M2[k] -= c[k];
}

// rolling alone (pointer_spring_forces)
DUST_FORCE_INLINE void rolling_forces(const double *n1, const double *n2, const double *nc, double R, double inv_d,
                                      const TangentialParams &tp, TangentialOut &o)
{
  pointer_spring_forces<true, false>(n1, n2, nc, R, 0.0, 0.0, inv_d, tp, o);
}

// sliding alone (pointer_spring_forces)
DUST_FORCE_INLINE void sliding_forces(const double *n1, const double *n2, const double *nc, double r1, double r2,
                                      double inv_d, const TangentialParams &tp, TangentialOut &o)
{
  pointer_spring_forces<false, true>(n1, n2, nc, 0.0, r1, r2, inv_d, tp, o);
}

// twisting: U = k_t phi^2/2, M1 = -k_t phi nc, M2 = +k_t phi nc
DUST_FORCE_INLINE void twisting_forces(double phi, const double *nc, const TangentialParams &tp, TangentialOut &o)
{
  for (int k = 0; k < 3; ++k) {
    o.M1[k] -= tp.k_t * phi * nc[k];
    o.M2[k] += tp.k_t * phi * nc[k];
  }
  o.U_t = 0.5 * tp.k_t * phi * phi;
}


/* ----------------------------------------------------------------------
   Walls: the r2 -> infinity limit (Seizinger et al. 2012).  A flat wall with unit normal
   nw pointing from the wall towards the particle; R_w = r (so F_c,w = 3 pi gamma r), the wall pointer is nw
   itself and does not rotate, and sliding uses an anchor point on the wall that co-moves with it:
     rolling   xi   = r P n1                (P nw = 0)
     sliding   zeta = P (x + r n1 - anchor)
     twisting  phi  = int w1.nw dt
   Forces and torques on the particle are the exact gradients (the wall normal does not depend on x).
------------------------------------------------------------------------- */
DUST_INLINE void wall_sliding_displacement(const double *x, const double *n1, const double *anchor, const double *nw,
                                           double r, double *zeta)
{
  const double v[3] = {x[0] + r * n1[0] - anchor[0], x[1] + r * n1[1] - anchor[1], x[2] + r * n1[2] - anchor[2]};
  project3(v, nw, zeta);
}

// rolling on a wall: U = k_r |xi|^2/2, M1 = -k_r r n1 x xi, no force
DUST_INLINE void wall_rolling_forces(const double *n1, const double *nw, double r, const TangentialParams &tp,
                                     TangentialOut &o)
{
  double xi[3], c[3];
  project3(n1, nw, xi);
  for (int k = 0; k < 3; ++k) xi[k] *= r;
  cross3(n1, xi, c);
  for (int k = 0; k < 3; ++k) o.M1[k] -= tp.k_r * r * c[k];
  o.U_r = 0.5 * tp.k_r * dot3(xi, xi);
}

// sliding on a wall: U = k_s |zeta|^2/2, F1 = -k_s zeta, M1 = -k_s r n1 x zeta
DUST_INLINE void wall_sliding_forces(const double *x, const double *n1, const double *anchor, const double *nw,
                                     double r, const TangentialParams &tp, TangentialOut &o)
{
  double zeta[3], c[3];
  wall_sliding_displacement(x, n1, anchor, nw, r, zeta);
  for (int k = 0; k < 3; ++k) o.F1[k] -= tp.k_s * zeta[k];
  cross3(n1, zeta, c);
  for (int k = 0; k < 3; ++k) o.M1[k] -= tp.k_s * r * c[k];
  o.U_s = 0.5 * tp.k_s * dot3(zeta, zeta);
}

// twisting on a wall: U = k_t phi^2/2, M1 = -k_t phi nw
DUST_INLINE void wall_twisting_forces(double phi, const double *nw, const TangentialParams &tp, TangentialOut &o)
{
  for (int k = 0; k < 3; ++k) o.M1[k] -= tp.k_t * phi * nw[k];
  o.U_t = 0.5 * tp.k_t * phi * phi;
}

// wall sliding correction: shift the anchor by D = (1 - zeta_c/|zeta|) zeta, so zeta -> zeta_c exactly (Seizinger
// et al. 2012); returns the plastic work k_s zeta_c (|zeta| - zeta_c)
DUST_INLINE double wall_correct_sliding(const double *x, const double *n1, double *anchor, const double *nw, double r,
                                        const TangentialParams &tp)
{
  double zeta[3];
  wall_sliding_displacement(x, n1, anchor, nw, r, zeta);
  const double z2 = dot3(zeta, zeta);
  if (!(z2 > tp.zeta_crit * tp.zeta_crit)) return 0.0;
  const double z = sqrt(z2), f = 1.0 - tp.zeta_crit / z;
  for (int k = 0; k < 3; ++k) anchor[k] += f * zeta[k];
  return tp.k_s * tp.zeta_crit * (z - tp.zeta_crit);
}

// wall rolling correction: p1 -= D/r puts xi at xi_c exactly; the anchor moves by -D so zeta is unchanged
// (the Seizinger code's wall branch); returns the plastic work k_r xi_c (|xi| - xi_c)
DUST_INLINE double wall_correct_rolling(double *n1, double *anchor, const double *nw, double r,
                                        const TangentialParams &tp)
{
  double p1[3];
  project3(n1, nw, p1);
  const double x2 = r * r * dot3(p1, p1);
  if (!(x2 > tp.xi_crit * tp.xi_crit)) return 0.0;
  const double xi = sqrt(x2), f = 1.0 - tp.xi_crit / xi;
  double D[3];
  for (int k = 0; k < 3; ++k) {
    D[k] = f * r * p1[k];
    p1[k] -= D[k] / r;
    anchor[k] -= D[k];
  }
  set_tangential_part(n1, nw, p1);
  return tp.k_r * tp.xi_crit * (xi - tp.xi_crit);
}


/* ----------------------------------------------------------------------
   Rolling laws as value types with static functions (the evaluators are templated on them, so the law is chosen
   once per run), in the pair form (pointers n1, n2 of two particles) and the wall form (pointer n1, wall normal
   nw).  A law adds its forces and torques to a TangentialOut and returns the plastic work of its correction.
   RollingPointer: the rolling displacement of the contact pointers xi = R P (n1 + n2) with U = k_r |xi|^2/2
   (Dominik & Tielens 1995; Wada et al. 2007), corrected exactly onto |xi| = xi_crit.
------------------------------------------------------------------------- */
struct RollingPointer {
  DUST_INLINE static void displacement(const double *n1, const double *n2, const double *nc, double R, double *xi)
  {
    rolling_displacement(n1, n2, nc, R, xi);
  }
  DUST_FORCE_INLINE static void forces(const double *n1, const double *n2, const double *nc, double R, double inv_d,
                                       const TangentialParams &tp, TangentialOut &o)
  {
    rolling_forces(n1, n2, nc, R, inv_d, tp, o);
  }
  DUST_INLINE static double correct(double *n1, double *n2, const double *nc, double r1, double r2,
                                    const TangentialParams &tp)
  {
    return correct_rolling(n1, n2, nc, r1, r2, tp);
  }
  // the same with |xi|^2 of the forces just evaluated (the check of pair_contact, which has it at hand)
  DUST_FORCE_INLINE static double correct_at(double *n1, double *n2, const double *nc, double r1, double r2,
                                             const TangentialParams &tp, double xi2)
  {
    return correct_rolling_at(n1, n2, nc, r1, r2, tp, xi2);
  }
  DUST_INLINE static void wall_forces(const double *n1, const double *nw, double r, const TangentialParams &tp,
                                      TangentialOut &o)
  {
    wall_rolling_forces(n1, nw, r, tp, o);
  }
  DUST_INLINE static double wall_correct(double *n1, double *anchor, const double *nw, double r,
                                         const TangentialParams &tp)
  {
    return wall_correct_rolling(n1, anchor, nw, r, tp);
  }
};

// the pointer springs of the enabled channels CH (rolling law Rolling, sliding) at pointers n1, n2 and normal nab;
// R: the reduced radius of ra, rb (ContactScales::R); inv_r: 1/|x_a - x_b|
template <int CH, class Rolling = RollingPointer>
DUST_FORCE_INLINE void pointer_forces(const double *n1, const double *n2, const double *nab, double ra, double rb,
                                      double R, double inv_r, const TangentialParams &tp, TangentialOut &o)
{
  if (std::is_same<Rolling, RollingPointer>::value) {
    // the pointer law and sliding on the same projections, with one cross product per pointer
    pointer_spring_forces<(CH & CH_ROLL) != 0, (CH & CH_SLIDE) != 0>(n1, n2, nab, R, ra, rb, inv_r, tp, o);
  } else {
    if (CH & CH_ROLL) Rolling::forces(n1, n2, nab, R, inv_r, tp, o);
    if (CH & CH_SLIDE) sliding_forces(n1, n2, nab, ra, rb, inv_r, tp, o);
  }
}

}    // namespace DustAgg

#endif
