// SPDX-License-Identifier: GPL-2.0-only
// Copyright (c) 2026 the DUSTAGG developers (LICENSE)
/* -*- c++ -*- ----------------------------------------------------------
   DUSTAGG: contact mechanics of micron-sized dust aggregates for LAMMPS.

   Common ground of the contact core: the DUST_INLINE markers (Kokkos-ready), the dimensionless
   JKR constants and small 3-vector helpers.
   Part of the device-agnostic contact core: include dust_contact_core.h, not this file.
------------------------------------------------------------------------- */

#ifndef DUSTAGG_DUST_CORE_BASE_H
#define DUSTAGG_DUST_CORE_BASE_H

#include <cmath>

// in Kokkos builds every translation unit sees the Kokkos function markers, whatever it includes first
#if defined(LMP_KOKKOS) && !defined(KOKKOS_INLINE_FUNCTION)
#include <Kokkos_Core.hpp>
#endif

#if defined(KOKKOS_INLINE_FUNCTION)
#define DUST_INLINE KOKKOS_INLINE_FUNCTION
#if defined(KOKKOS_FORCEINLINE_FUNCTION)
#define DUST_FORCE_INLINE KOKKOS_FORCEINLINE_FUNCTION
#else
#define DUST_FORCE_INLINE KOKKOS_INLINE_FUNCTION
#endif
#else
#define DUST_INLINE inline
#if defined(__GNUC__)
#define DUST_FORCE_INLINE inline __attribute__((always_inline))
#else
#define DUST_FORCE_INLINE inline
#endif
#endif

namespace DustAgg {

// Dimensionless JKR constants (Johnson, Kendall & Roberts 1971; Wada et al. 2007 eq. 4; all exact expressions).
namespace JkrConst {
  constexpr double pi = 3.14159265358979323846;
  constexpr double cbrt6 = 1.8171205928321397;                 // 6^{1/3}
  constexpr double break_ratio = 0.82548181222365667;          // delta_c/delta_0 = (9/16)^{1/3}
  constexpr double y_break = 0.55032120814910445;              // sqrt(a/a0) at delta = -delta_c: 6^{-1/3}
  constexpr double s_touch = 0.76314282836888791;              // a/a0 at delta = 0: (2/3)^{2/3}
  constexpr double s_break = 0.30285343213868994;              // a/a0 at delta = -delta_c: 6^{-2/3}
  constexpr double u_raw_touch = -0.84661389438303972;         // U_raw(s_touch) in F_c delta_c (-0.8466139)
}

DUST_FORCE_INLINE double dot3(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
DUST_FORCE_INLINE void cross3(const double *a, const double *b, double *c)
{
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}
// tangential part P v = v - (v.nc) nc
DUST_FORCE_INLINE void project3(const double *v, const double *nc, double *out)
{
  const double vn = dot3(v, nc);
  for (int k = 0; k < 3; ++k) out[k] = v[k] - vn * nc[k];
}

// the radius check after re-neighboring (pair dust/jkr and its kk variant): an atom larger than the radius r_cut its
// type's neighbor cutoff was computed for (a relative round-off margin of 1e-12)
DUST_INLINE bool radius_beyond_cutoff(double r, double r_cut) { return r > r_cut * (1.0 + 1.0e-12); }

// the overlap check (pair dust/jkr and its kk variant): the overlap of a pair with centres d apart in units of
// the smaller radius, delta/min(r_i, r_j) (>= 1 stops the run; the caller skips pairs with d >= r_i + r_j)
DUST_INLINE double overlap_over_smaller(double d, double ri, double rj)
{
  return (ri + rj - d) / (ri < rj ? ri : rj);
}

}    // namespace DustAgg

#endif
