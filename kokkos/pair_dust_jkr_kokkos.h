// SPDX-License-Identifier: GPL-2.0-only
// Copyright (c) 2026 the DUSTAGG developers (LICENSE)
/* -*- c++ -*- ----------------------------------------------------------
   DUSTAGG: pair_style dust/jkr/kk -- the Kokkos variant of pair dust/jkr (issue 5, first version).
   Host-side setup (settings, coeff, materials, restart) is PairDustJKR's; the kernel gathers each neighbor pair,
   calls the core's evaluator DustAgg::pair_contact<Normal, Damping, CH> (the same call the CPU style makes) and
   scatters the results, with the contact history in fix NEIGH_HISTORY/KK.
   Per step nothing crosses between host and device: the orientations come from fix dust/orient/kk's device
   view, the energy book is reduced into a device view (DustBookSource: fix DUST/BOOK flushes it when it is
   read), and energies and virial come to the host only on the steps that tally them.
   Limits: newton off and half neighbor lists (as fix NEIGH_HISTORY/KK requires); no per-atom energy or virial.
   The kernels are instantiated per normal x damping x rolling law in separate files (CMake generates them), so that
   compilers work on them in parallel.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(dust/jkr/kk,PairDustJKRKokkos<LMPDeviceType>);
PairStyle(dust/jkr/kk/device,PairDustJKRKokkos<LMPDeviceType>);
PairStyle(dust/jkr/kk/host,PairDustJKRKokkos<LMPHostType>);
// clang-format on
#else

#ifndef LMP_PAIR_DUST_JKR_KOKKOS_H
#define LMP_PAIR_DUST_JKR_KOKKOS_H

#include "fix_dust_book.h"
#include "kokkos_type.h"
#include "pair_dust_jkr.h"

namespace LAMMPS_NS {

namespace DustKK {
// the sums of one kernel launch (pair_dust_jkr_kokkos_impl.h)
template <int N> struct Acc {
  double v[N];
};
// contact scales of a type pair at the radii all atoms of the two types share (as PairDustJKR's ScaleCache):
// the kernel uses them where the radii match, else it computes them
struct ScaleEntry {
  double ri, rj;
  DustAgg::ContactScales sc;
  DustAgg::TangentialParams tp;
};
}    // namespace DustKK

template <class DeviceType> class FixNeighHistoryKokkos;
template <class DeviceType> class FixDustOrientKokkos;

template <class DeviceType> class PairDustJKRKokkos : public PairDustJKR, public DustBookSource {
 public:
  typedef DeviceType device_type;
  typedef ArrayTypes<DeviceType> AT;

  PairDustJKRKokkos(class LAMMPS *);
  ~PairDustJKRKokkos() override;
  void compute(int, int) override;
  void init_style() override;
  void flush_book(double *book) override;
  // live contacts from host copies of the device list and history (compute dust/aggregate, dust/fragment/atom)
  bool live_contacts(std::vector<int> &pairs) override;

  // device copies of the per-type-pair tables and the orientations
  Kokkos::View<DustAgg::ContactMaterial *, DeviceType> d_material;
  Kokkos::View<TangentialMix *, DeviceType> d_tangential;
  Kokkos::View<DustKK::ScaleEntry *, DeviceType> d_scales;
  Kokkos::View<double *, DeviceType> d_maxrad_cut;    // per type, the radius the neighbor cutoff assumes
  typename ArrayTypes<DeviceType>::t_float_2d d_quat;
  DAT::tdual_float_2d k_quat_copy;    // only when fix dust/orient is a host style
  Kokkos::View<double[DustAgg::Book::N], DeviceType> d_book;    // this rank's unflushed share of the book
  typename Kokkos::View<double[DustAgg::Book::N], DeviceType>::HostMirror h_book;    // its host copy (flush_book)

  // per (normal, damping, rolling) law: the kernels over the channel bits (pair_dust_jkr_kokkos_impl.h); public, as
  // nvcc requires of functions that hold device lambdas
  template <class Normal, class Damping, class Rolling> void launch_channels();
  template <class Normal, class Damping, class Rolling, int CH> void launch();
  // the checks of the CPU style as device reductions (the host's named error only where one fails): owned atoms
  // larger than the radius their type's cutoff assumed, and a non-finite x, v, omega, quaternion, f or torque
  int device_radii_over_cutoff();
  int device_nonfinite_count();
  // and the overlaps of the neighbor pairs (delta >= the smaller radius, or coincident centres: the CPU style's
  // error through overlap_error), at the setup of a run and on the steps of the non-finite check
  void device_check_overlaps(bool setup);

 protected:
  bool contact_flag(int i, int j, double **hist_out) override;

 private:
  FixNeighHistoryKokkos<DeviceType> *fix_historyKK;
  FixDustOrientKokkos<DeviceType> *fix_orientKK;
  int neighflag;
  bool pvector_read;    // a compute pair exists: pvector (this rank's book) is brought up to date on energy steps
  // single() runs on the host (compute pair/local): host copies of the device list, made at the first call after
  // each compute() (every step and every setup), with the history and the orientations synchronized at the same
  // time.  (Neighbor::ncalls counts decisions, not builds: a key of step and ncalls kept a stale copy over a
  // setup's re-neighboring at the same step.)
  typename AT::t_neighbors_2d::HostMirror h_neighbors;
  typename AT::t_int_1d::HostMirror h_numneigh;
  typename AT::t_int_1d::HostMirror h_ilist;
  bool host_copy();    // makes the host copies current; false without a list or history
  bool host_copy_current = false;
};

}    // namespace LAMMPS_NS

#endif
#endif
