// SPDX-License-Identifier: GPL-2.0-only
// Copyright (c) 2026 the DUSTAGG developers (LICENSE)
/* -*- c++ -*- ----------------------------------------------------------
   DUSTAGG: fix wall/dust/kk -- the kernels (instantiated per normal x damping x rolling law in files CMake generates, as
   for pair dust/jkr/kk).
------------------------------------------------------------------------- */

#ifndef LMP_FIX_WALL_DUST_KOKKOS_IMPL_H
#define LMP_FIX_WALL_DUST_KOKKOS_IMPL_H

#include "fix_wall_dust_kokkos.h"

#include "atom_kokkos.h"
#include "domain.h"
#include "dust_lammps.h"
#include "fix_dust_orient_kokkos.h"
#include "update.h"

namespace LAMMPS_NS {
namespace DustKK {

using namespace DustAgg;

// one owned atom against every wall, as FixWallDust::eval does for one atom
template <class DeviceType, class Normal, class Damping, class Rolling, int CH> struct WallFunctor {
  typedef DeviceType device_type;
  typedef ArrayTypes<DeviceType> AT;
  typedef Acc<WALL_ACC> value_type;

  typename AT::t_x_array_randomread x;
  typename AT::t_v_array_randomread v, omega;
  typename AT::t_f_array f, torque;
  typename AT::t_int_1d_randomread type, mask;
  typename AT::t_imageint_1d_randomread image;
  typename AT::t_float_1d_randomread radius, rmass;
  typename AT::t_float_2d whist, quat;
  Kokkos::View<FixWallDust::WallType *, DeviceType> wall_type;
  WallSteps steps;
  WallLayout layout;
  int nwall, ntp1, groupbit, twist_conv;
  int periodic;     // any periodic dimension: contacts see positions unwrapped along the wall plane
  double h[6];      // box shape (orthogonal: h[0..2] = box lengths, h[3..5] = 0), as Domain::unmap uses it
  bool twist_inelastic, history_update;
  double dt;
  // the book, the last step's sums and the last force on the particles, updated from the step's sums in final()
  Kokkos::View<double[Book::N], DeviceType> book;
  Kokkos::View<double[WALL_LAST], DeviceType> last;
  Kokkos::View<double[3 * MAXWALL], DeviceType> prev;

  KOKKOS_INLINE_FUNCTION void init(value_type &a) const
  {
    for (int k = 0; k < WALL_ACC; ++k) a.v[k] = 0.0;
  }
  KOKKOS_INLINE_FUNCTION void join(value_type &a, const value_type &b) const
  {
    for (int k = 0; k < WALL_ACC; ++k) a.v[k] += b.v[k];
  }
  // once, on the step's sums (Kokkos calls it on one thread after the reduction, also for an empty range): the work
  // of moving walls (trapezoid over the step, as FixWallDust::eval), the book and the last sums.  Here instead of a
  // second one-thread kernel: one launch per step less
  KOKKOS_INLINE_FUNCTION void final(value_type &acc) const
  {
    const double *a = acc.v;
    double work = 0.0;
    for (int k = 0; k < nwall; ++k) {
      const double *fs = a + Book::N + 4 + 4 * k;
      if (history_update)
        work -= 0.5 * dt *
            ((prev(3 * k) + fs[0]) * steps.w[k].vw[0] + (prev(3 * k + 1) + fs[1]) * steps.w[k].vw[1] +
             (prev(3 * k + 2) + fs[2]) * steps.w[k].vw[2]);
      for (int d = 0; d < 3; ++d) {
        prev(3 * k + d) = fs[d];
        last(4 * k + d) = -fs[d];    // force on the wall
      }
      last(4 * k + 3) = fs[3];
    }
    for (int m = 0; m < 4; ++m) last(4 * MAXWALL + m) = a[Book::N + m];
    for (int m = 0; m < Book::N; ++m) book(m) += a[m];
    book(Book::WALL_WORK) += work;
  }

  KOKKOS_INLINE_FUNCTION void operator()(const int i, value_type &acc) const
  {
    if (!(mask[i] & groupbit)) return;
    const int hw = layout.size;
    const double r = radius[i];
    const double xi[3] = {x(i, 0), x(i, 1), x(i, 2)};
    // the image shift of the atom (Domain::unmap), applied below only along each wall's plane (wall_plane_unwrap)
    double sh[3] = {0.0, 0.0, 0.0};
    if (periodic) {
      const imageint im = image[i];
      const double xb = (double) ((int) (im & IMGMASK) - IMGMAX);
      const double yb = (double) ((int) ((im >> IMGBITS) & IMGMASK) - IMGMAX);
      const double zb = (double) ((int) (im >> IMG2BITS) - IMGMAX);
      sh[0] = h[0] * xb + h[5] * yb + h[4] * zb;
      sh[1] = h[1] * yb + h[3] * zb;
      sh[2] = h[2] * zb;
    }
    double qi[4] = {1.0, 0.0, 0.0, 0.0};
    if (CH)
      for (int k = 0; k < 4; ++k) qi[k] = quat(i, k);
    const double wi[3] = {omega(i, 0), omega(i, 1), omega(i, 2)};
    double h[12];
    WallContactResult res;

    for (int k = 0; k < nwall; ++k) {
      const WallStep &wl = steps.w[k];
      const double dist = (xi[0] - wl.P[0]) * wl.nw[0] + (xi[1] - wl.P[1]) * wl.nw[1] + (xi[2] - wl.P[2]) * wl.nw[2];
      if (whist(i, k * hw) == 0.0 && r - dist < 0.0) continue;    // no contact, none to be made

      const auto &wt = wall_type(k * ntp1 + type[i]);
      // the wall limit: reduced radius R_w = r (docs/Howto_dust.rst, Walls); from the table where r is the type's radius
      ContactScales sc;
      TangentialParams tp;
      if (wt.r_cached == r) {
        sc = wt.sc;
        if (CH) tp = wt.tp;
      } else {
        sc = Normal::scales(r, wt.cm);
        if (CH) {
          tp = tangential_params(sc, wt.cm, wt.xi_crit, wt.rolling_mod, wt.sliding_mod, wt.twisting_mod,
                                 wt.crit_sliding_mod, twist_conv, twist_inelastic);
        }
      }
      WallContactInput in;
      double xu[3];
      wall_plane_unwrap(xi, sh, wl.nw, xu);
      in.x = xu;
      for (int d = 0; d < 3; ++d) in.vr[d] = v(i, d) - wl.vw[d];
      in.q = qi;
      in.w = wi;
      in.r = r;
      in.inv_m = 1.0 / rmass[i];
      in.nw = wl.nw;
      in.P = wl.P;
      in.dt = dt;
      in.history_update = history_update;
      in.glue = wl.glue;
      for (int m = 0; m < hw; ++m) h[m] = whist(i, k * hw + m);
      wall_contact<Normal, Damping, CH, Rolling>(in, sc, wt.cm, tp, layout, h, res);
      for (int m = 0; m < hw; ++m) whist(i, k * hw + m) = h[m];
      for (int m = 0; m < Book::N; ++m) acc.v[m] += res.book[m];
      double *ws = &acc.v[Book::N + 4 + 4 * k];
      if (!res.touch) {
        // [events] a located break still gives its step's force (zero otherwise)
        for (int d = 0; d < 3; ++d) {
          f(i, d) += res.f[d];
          ws[d] += res.f[d];
        }
        continue;
      }
      for (int d = 0; d < 3; ++d) {
        f(i, d) += res.f[d];    // owned atom of this thread: no atomics
        torque(i, d) += res.t[d];
        ws[d] += res.f[d];
      }
      ws[3] += 1.0;
      acc.v[Book::N] += res.u_normal;
      for (int m = 0; m < 3; ++m) acc.v[Book::N + 1 + m] += res.u_tan[m];
    }
  }
};

}    // namespace DustKK

template <class DeviceType>
template <class Normal, class Damping, class Rolling>
void FixWallDustKokkos<DeviceType>::launch_channels()
{
  DustAgg::dispatch_channel_bits(pair->channel_bits(),
                                 [&](auto ch) { launch<Normal, Damping, Rolling, decltype(ch)::value>(); });
}

template <class DeviceType>
template <class Normal, class Damping, class Rolling, int CH>
void FixWallDustKokkos<DeviceType>::launch()
{
  using namespace DustKK;
  const bool history_update = (update->setupflag == 0);
  WallFunctor<DeviceType, Normal, Damping, Rolling, CH> fu;
  fu.x = atomKK->k_x.template view<DeviceType>();
  fu.v = atomKK->k_v.template view<DeviceType>();
  fu.omega = atomKK->k_omega.template view<DeviceType>();
  fu.f = atomKK->k_f.template view<DeviceType>();
  fu.torque = atomKK->k_torque.template view<DeviceType>();
  fu.type = atomKK->k_type.template view<DeviceType>();
  fu.mask = atomKK->k_mask.template view<DeviceType>();
  fu.image = atomKK->k_image.template view<DeviceType>();
  fu.periodic = (domain->xperiodic || domain->yperiodic || domain->zperiodic) ? 1 : 0;
  for (int d = 0; d < 6; ++d) fu.h[d] = domain->triclinic ? domain->h[d] : (d < 3 ? domain->prd[d] : 0.0);
  fu.radius = atomKK->k_radius.template view<DeviceType>();
  fu.rmass = atomKK->k_rmass.template view<DeviceType>();
  k_whist.template sync<DeviceType>();
  fu.whist = k_whist.template view<DeviceType>();
  if (CH) fu.quat = fix_orientKK->device_quat();
  fu.wall_type = d_wall_type;
  // walls at this step (as FixWallDust::eval)
  for (int k = 0; k < nwall; ++k) {
    const Wall &wl = walls[k];
    WallStep &s = fu.steps.w[k];
    for (int d = 0; d < 3; ++d) {
      s.nw[d] = wl.normal[d];
      s.P[d] = wl.point0[d] + wl.disp[d];
      s.vw[d] = (wl.moving == 1) ? wl.vel[d] : (history_update ? (wl.disp[d] - wl.disp_prev[d]) / dt : 0.0);
    }
    s.glue = wl.glue;
  }
  fu.layout = WallLayout{off_damp, off_ptr, off_anchor, off_twist, hw};
  fu.nwall = nwall;
  fu.ntp1 = atom->ntypes + 1;
  fu.groupbit = groupbit;
  fu.twist_conv = twist_stiffness;
  fu.twist_inelastic = (pair->channel_mode(PairDustJKR::CH_TWIST) == PairDustJKR::CHANNEL_INELASTIC);
  fu.history_update = history_update;
  fu.dt = dt;

  fu.book = d_book;
  fu.last = d_last;
  fu.prev = d_prev;

  // one launch: the reduction's final() books the step (the reduced sums stay on the device, d_acc)
  Kokkos::parallel_reduce(Kokkos::RangePolicy<DeviceType>(0, atom->nlocal), fu, d_acc);
  k_whist.template modify<DeviceType>();
}

}    // namespace LAMMPS_NS

#if defined(DUSTAGG_KK_NORMAL) && defined(DUSTAGG_KK_DAMPING) && defined(DUSTAGG_KK_ROLLING)
namespace LAMMPS_NS {
template void FixWallDustKokkos<LMPDeviceType>::launch_channels<DustAgg::DUSTAGG_KK_NORMAL, DustAgg::DUSTAGG_KK_DAMPING,
                                                                DustAgg::DUSTAGG_KK_ROLLING>();
// [events] events step: the law wrapped in EventsStep<> (dispatch_laws with the event scheme)
template void FixWallDustKokkos<LMPDeviceType>::launch_channels<DustAgg::EventsStep<DustAgg::DUSTAGG_KK_NORMAL>,
                                                                DustAgg::DUSTAGG_KK_DAMPING, DustAgg::DUSTAGG_KK_ROLLING>();
#if defined(LMP_KOKKOS_GPU) && !defined(DUSTAGG_KK_NO_HOST_VARIANTS)
template void FixWallDustKokkos<LMPHostType>::launch_channels<DustAgg::DUSTAGG_KK_NORMAL, DustAgg::DUSTAGG_KK_DAMPING,
                                                              DustAgg::DUSTAGG_KK_ROLLING>();
template void FixWallDustKokkos<LMPHostType>::launch_channels<DustAgg::EventsStep<DustAgg::DUSTAGG_KK_NORMAL>,
                                                              DustAgg::DUSTAGG_KK_DAMPING, DustAgg::DUSTAGG_KK_ROLLING>();
#endif
}    // namespace LAMMPS_NS
#endif

#endif
