// SPDX-License-Identifier: GPL-2.0-only
// Copyright (c) 2026 the DUSTAGG developers (LICENSE)
/* -*- c++ -*- ----------------------------------------------------------
   DUSTAGG: pair_style dust/jkr/kk -- the kernels.  Included by the instantiation files that CMake generates,
   one per normal x damping x rolling law of the registry (each defines DUSTAGG_KK_NORMAL, DUSTAGG_KK_DAMPING and
   DUSTAGG_KK_ROLLING and instantiates
   launch_channels for both execution spaces).
------------------------------------------------------------------------- */

#ifndef LMP_PAIR_DUST_JKR_KOKKOS_IMPL_H
#define LMP_PAIR_DUST_JKR_KOKKOS_IMPL_H

#include "pair_dust_jkr_kokkos.h"

#include "atom_kokkos.h"
#include "dust_lammps.h"
#include "fix_neigh_history_kokkos.h"
#include "neigh_list_kokkos.h"
#include "update.h"

namespace LAMMPS_NS {
namespace DustKK {

using namespace DustAgg;

// the sums of one launch: the book (always), then on energy/virial steps U_r U_s U_t, the pair energy, virial
constexpr int NACC_EV = Book::N + 3 + 1 + 6;

// one neighbor pair per contact as the CPU kernel (PairDustJKR::eval), on the device
template <class DeviceType, class Normal, class Damping, class Rolling, int CH, int NEIGHFLAG, int EVFLAG>
struct PairFunctor {
  typedef DeviceType device_type;
  typedef ArrayTypes<DeviceType> AT;
  static constexpr int NACC = EVFLAG ? NACC_EV : Book::N;
  typedef Acc<NACC> value_type;

  typename AT::t_x_array_randomread x;
  typename AT::t_v_array_randomread v, omega;
  typename AT::t_f_array f, torque;
  typename AT::t_int_1d_randomread type;
  typename AT::t_tagint_1d_randomread tag;
  typename AT::t_float_1d_randomread radius, rmass;
  typename AT::t_neighbors_2d d_neighbors;
  typename AT::t_int_1d_randomread d_ilist, d_numneigh;
  typename AT::t_int_2d d_firstflag;
  typename AT::t_float_2d d_firstvalue;
  Kokkos::View<ContactMaterial *, DeviceType> mat;
  Kokkos::View<PairDustJKR::TangentialMix *, DeviceType> tan;
  Kokkos::View<ScaleEntry *, DeviceType> scales;
  typename AT::t_float_2d quat;
  int ntp1, nlocal;
  double dt;
  bool history_update;
  int twist_conv;
  bool twist_inelastic;

  KOKKOS_INLINE_FUNCTION void init(value_type &a) const
  {
    for (int k = 0; k < NACC; ++k) a.v[k] = 0.0;
  }
  KOKKOS_INLINE_FUNCTION void join(value_type &a, const value_type &b) const
  {
    for (int k = 0; k < NACC; ++k) a.v[k] += b.v[k];
  }

  KOKKOS_INLINE_FUNCTION void operator()(const int ii, value_type &acc) const
  {
    Kokkos::View<F_FLOAT *[3], typename DAT::t_f_array::array_layout, typename KKDevice<DeviceType>::value,
                 Kokkos::MemoryTraits<AtomicF<NEIGHFLAG>::value>>
        a_f = f, a_torque = torque;
    const int i = d_ilist[ii];
    const int itype = type[i];
    const double ri = radius[i];
    const int jnum = d_numneigh[i];
    // the history layout as a constant of the law and channels: the row lives in registers, not local memory
    constexpr ContactLayout layout = contact_layout(Registry::LawHistory<Damping>::value, CH);
    constexpr int nh = layout.size;
    PairContactInput in;
    in.dt = dt;
    in.history_update = history_update;
    in.need_energy = EVFLAG;    // U_N only where energy or virial is tallied (as the CPU pair)
    double Ra[9], Rb[9], wa[3], wb[3], h[nh];
    PairContactResult res;
    double fi[3] = {0, 0, 0}, ti[3] = {0, 0, 0};

    for (int jj = 0; jj < jnum; ++jj) {
      const int j = d_neighbors(i, jj) & NEIGHMASK;
      for (int k = 0; k < 3; ++k) in.dx[k] = x(i, k) - x(j, k);
      const double radsum = ri + radius[j];
      if (d_firstvalue(i, nh * jj) == 0.0 && dot3(in.dx, in.dx) >= radsum * radsum) {
        d_firstflag(i, jj) = 0;
        continue;
      }
      const int jtype = type[j];
      const int ij = itype * ntp1 + jtype;
      const ContactMaterial cm = mat(ij);
      const double rj = radius[j];
      ContactScales sc;
      TangentialParams tp;
      const ScaleEntry &tb = scales(ij);
      if (tb.ri == ri && tb.rj == rj) {    // the radii of the types (monodisperse per type): from the table
        sc = tb.sc;
        if (CH) tp = tb.tp;
      } else {
        sc = Normal::scales(reduced_radius(ri, rj), cm);
        if (CH) {
          const auto &m = tan(ij);
          tp = tangential_params(sc, cm, m.xi_crit, m.rolling_mod, m.sliding_mod, m.twisting_mod, m.crit_sliding_mod,
                                 twist_conv, twist_inelastic);
        }
      }
      in.s = (tag[i] < tag[j]) ? 1.0 : -1.0;
      const int a = (in.s > 0.0) ? i : j, b = (in.s > 0.0) ? j : i;
      for (int k = 0; k < 3; ++k) in.vij[k] = v(i, k) - v(j, k);
      in.ra = radius[a];
      in.rb = radius[b];
      in.inv_mu = 1.0 / rmass[i] + 1.0 / rmass[j];
      in.weight = (j < nlocal) ? 1.0 : 0.5;    // newton off
      if (CH) {
        if (CH & (CH_ROLL | CH_SLIDE)) {    // the rotation matrices of the pointers (quat_to_rotation)
          double q[4];
          for (int k = 0; k < 4; ++k) q[k] = quat(a, k);
          quat_to_rotation(q, Ra);
          for (int k = 0; k < 4; ++k) q[k] = quat(b, k);
          quat_to_rotation(q, Rb);
        }
        for (int k = 0; k < 3; ++k) {
          wa[k] = omega(a, k);
          wb[k] = omega(b, k);
        }
        in.Ra = Ra;
        in.Rb = Rb;
        in.wa = wa;
        in.wb = wb;
      }
      for (int k = 0; k < nh; ++k) h[k] = d_firstvalue(i, nh * jj + k);

      pair_contact<Normal, Damping, CH, Rolling>(in, sc, cm, tp, layout, h, res);

      for (int k = 0; k < nh; ++k) d_firstvalue(i, nh * jj + k) = h[k];
      for (int k = 0; k < Book::N; ++k) acc.v[k] += res.book[k];
      d_firstflag(i, jj) = res.touch ? 1 : 0;
      if (!res.touch) continue;
      for (int k = 0; k < 3; ++k) fi[k] += res.f_i[k];
      if (j < nlocal)
        for (int k = 0; k < 3; ++k) a_f(j, k) -= res.f_i[k];
      if (CH) {
        for (int k = 0; k < 3; ++k) ti[k] += res.t_i[k];
        if (j < nlocal)
          for (int k = 0; k < 3; ++k) a_torque(j, k) += res.t_j[k];
      }
      if (EVFLAG) {
        const double w = in.weight;
        for (int k = 0; k < 3; ++k) acc.v[Book::N + k] += w * res.u_tan[k];
        acc.v[Book::N + 3] += w * (res.u_normal + res.u_tan[0] + res.u_tan[1] + res.u_tan[2]);
        double *vir = &acc.v[Book::N + 4];
        vir[0] += w * in.dx[0] * res.f_i[0];
        vir[1] += w * in.dx[1] * res.f_i[1];
        vir[2] += w * in.dx[2] * res.f_i[2];
        vir[3] += w * in.dx[0] * res.f_i[1];
        vir[4] += w * in.dx[0] * res.f_i[2];
        vir[5] += w * in.dx[1] * res.f_i[2];
      }
    }
    for (int k = 0; k < 3; ++k) {
      a_f(i, k) += fi[k];
      if (CH) a_torque(i, k) += ti[k];
    }
  }
};

// steps without energy or virial: one parallel_for, one thread per atom, each adding its book to the device book
// atomically where nonzero (creations, breaks, corrections, damping).  Kokkos' CUDA range reduce caps its grid at
// block-size blocks (256 x 256 threads, ~5 atoms per thread at 3e5 monomers) and needed a second launch to add
// the sum to the book; this is 11-15 % faster per step on an H100 (kokkos/README.md)
template <class F> struct PairBookAtomic {
  typedef typename F::device_type device_type;
  F fu;
  Kokkos::View<double[Book::N], device_type> book;
  KOKKOS_INLINE_FUNCTION void operator()(const int ii) const
  {
    typename F::value_type acc;
    fu.init(acc);
    fu(ii, acc);
    for (int k = 0; k < Book::N; ++k)
      if (acc.v[k] != 0.0) Kokkos::atomic_add(&book(k), acc.v[k]);
  }
};

}    // namespace DustKK

template <class DeviceType>
template <class Normal, class Damping, class Rolling>
void PairDustJKRKokkos<DeviceType>::launch_channels()
{
  DustAgg::dispatch_channel_bits(channels, [&](auto ch) { launch<Normal, Damping, Rolling, decltype(ch)::value>(); });
}

template <class DeviceType>
template <class Normal, class Damping, class Rolling, int CH>
void PairDustJKRKokkos<DeviceType>::launch()
{
  using namespace DustKK;
  auto *k_list = static_cast<NeighListKokkos<DeviceType> *>(list);
  fix_historyKK->k_firstflag.template sync<DeviceType>();
  fix_historyKK->k_firstvalue.template sync<DeviceType>();

  auto fill = [&](auto &fu) {
    fu.x = atomKK->k_x.view<DeviceType>();
    fu.v = atomKK->k_v.view<DeviceType>();
    fu.omega = atomKK->k_omega.view<DeviceType>();
    fu.f = atomKK->k_f.view<DeviceType>();
    fu.torque = atomKK->k_torque.view<DeviceType>();
    fu.type = atomKK->k_type.view<DeviceType>();
    fu.tag = atomKK->k_tag.view<DeviceType>();
    fu.radius = atomKK->k_radius.view<DeviceType>();
    fu.rmass = atomKK->k_rmass.view<DeviceType>();
    fu.d_neighbors = k_list->d_neighbors;
    fu.d_ilist = k_list->d_ilist;
    fu.d_numneigh = k_list->d_numneigh;
    fu.d_firstflag = fix_historyKK->k_firstflag.template view<DeviceType>();
    fu.d_firstvalue = fix_historyKK->k_firstvalue.template view<DeviceType>();
    fu.mat = d_material;
    fu.tan = d_tangential;
    fu.scales = d_scales;
    fu.quat = d_quat;
    fu.ntp1 = atom->ntypes + 1;
    fu.nlocal = atom->nlocal;
    fu.dt = dt;
    fu.history_update = (update->setupflag == 0);
    fu.twist_conv = twist_stiffness;
    fu.twist_inelastic = (twisting_mode == CHANNEL_INELASTIC);
  };
  check_kernel_layout(contact_layout(Registry::LawHistory<Damping>::value, CH));
  const Kokkos::RangePolicy<DeviceType> policy(0, list->inum);
  // the functor of this run's half-list flavour (GPUs have HALFTHREAD lists only), filled and handed to go
  auto with_functor = [&](auto ev, auto go) {
    constexpr int EV = decltype(ev)::value;
    auto run = [&](auto fu) {
      fill(fu);
      go(fu);
    };
#ifdef LMP_KOKKOS_GPU
    run(PairFunctor<DeviceType, Normal, Damping, Rolling, CH, HALFTHREAD, EV>());
#else
    if (neighflag == HALF) run(PairFunctor<DeviceType, Normal, Damping, Rolling, CH, HALF, EV>());
    else run(PairFunctor<DeviceType, Normal, Damping, Rolling, CH, HALFTHREAD, EV>());
#endif
  };
  if (evflag) {
    // energy/virial step: the sums come to the host (book included)
    Acc<NACC_EV> acc;
    with_functor(std::integral_constant<int, 1>(), [&](auto fu) { Kokkos::parallel_reduce(policy, fu, acc); });
    double *book = fix_book->book;
    for (int k = 0; k < DustAgg::Book::N; ++k) book[k] += acc.v[k];
    for (int k = 0; k < 3; ++k) eng_tangential[k] += acc.v[DustAgg::Book::N + k];
    if (eflag_global) eng_vdwl += acc.v[DustAgg::Book::N + 3];
    if (vflag_global)
      for (int k = 0; k < 6; ++k) virial[k] += acc.v[DustAgg::Book::N + 4 + k];
  } else {
    // the book stays on the device (d_book)
    with_functor(std::integral_constant<int, 0>(), [&](auto fu) {
      Kokkos::parallel_for(policy, PairBookAtomic<decltype(fu)>{fu, d_book});
    });
  }
  fix_historyKK->k_firstflag.template modify<DeviceType>();
  fix_historyKK->k_firstvalue.template modify<DeviceType>();
}

}    // namespace LAMMPS_NS

// one instantiation file per law triple of the registry: DUSTAGG_KK_NORMAL, DUSTAGG_KK_DAMPING, DUSTAGG_KK_ROLLING
#if defined(DUSTAGG_KK_NORMAL) && defined(DUSTAGG_KK_DAMPING) && defined(DUSTAGG_KK_ROLLING)
namespace LAMMPS_NS {
template void PairDustJKRKokkos<LMPDeviceType>::launch_channels<DustAgg::DUSTAGG_KK_NORMAL, DustAgg::DUSTAGG_KK_DAMPING,
                                                                DustAgg::DUSTAGG_KK_ROLLING>();
// [events] events step: the law wrapped in EventsStep<> (dispatch_laws with the event scheme)
template void PairDustJKRKokkos<LMPDeviceType>::launch_channels<DustAgg::EventsStep<DustAgg::DUSTAGG_KK_NORMAL>,
                                                                DustAgg::DUSTAGG_KK_DAMPING, DustAgg::DUSTAGG_KK_ROLLING>();
#if defined(LMP_KOKKOS_GPU) && !defined(DUSTAGG_KK_NO_HOST_VARIANTS)
template void PairDustJKRKokkos<LMPHostType>::launch_channels<DustAgg::DUSTAGG_KK_NORMAL, DustAgg::DUSTAGG_KK_DAMPING,
                                                              DustAgg::DUSTAGG_KK_ROLLING>();
template void PairDustJKRKokkos<LMPHostType>::launch_channels<DustAgg::EventsStep<DustAgg::DUSTAGG_KK_NORMAL>,
                                                              DustAgg::DUSTAGG_KK_DAMPING, DustAgg::DUSTAGG_KK_ROLLING>();
#endif
}    // namespace LAMMPS_NS
#endif

#endif
