// SPDX-License-Identifier: GPL-2.0-only
// Copyright (c) 2026 the DUSTAGG developers (LICENSE)
/* -*- c++ -*- ----------------------------------------------------------
   DUSTAGG: fix wall/dust/kk -- the Kokkos variant of fix wall/dust (issue 5).  One kernel over the owned atoms
   calls the core's wall evaluator DustAgg::wall_contact<Normal, Damping, CH> (the call fix wall/dust makes) for
   every wall; the per-atom wall history is a DualView that migrates and sorts on the device.  The sums of a step
   (book, wall forces and contact counts, elastic energies, the work of moving walls) stay on the device and come
   to the host when they are read (thermo, compute dust/energy, restart files): per step only the wall positions
   and velocities, a few scalars computed on the host, go to the device as kernel arguments.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(wall/dust/kk,FixWallDustKokkos<LMPDeviceType>);
FixStyle(wall/dust/kk/device,FixWallDustKokkos<LMPDeviceType>);
FixStyle(wall/dust/kk/host,FixWallDustKokkos<LMPHostType>);
// clang-format on
#else

#ifndef LMP_FIX_WALL_DUST_KOKKOS_H
#define LMP_FIX_WALL_DUST_KOKKOS_H

#include "fix_dust_book.h"
#include "fix_wall_dust.h"
#include "kokkos_base.h"
#include "kokkos_type.h"
#include "pair_dust_jkr_kokkos.h"

namespace LAMMPS_NS {

namespace DustKK {
constexpr int MAXWALL = 6;
// one wall at this step, passed by value to the kernel
struct WallStep {
  double P[3], nw[3], vw[3];
  int glue;
};
struct WallSteps {
  WallStep w[MAXWALL];
};
// sums of one launch: book, U_N U_r U_s U_t, per wall the force on the particles (3) and the contact count
constexpr int WALL_ACC = DustAgg::Book::N + 4 + 4 * MAXWALL;
// what the host reads: per wall the force on the wall (3) and the count, then the energies
constexpr int WALL_LAST = 4 * MAXWALL + 4;
}    // namespace DustKK

template <class DeviceType> class FixDustOrientKokkos;

template <class DeviceType>
class FixWallDustKokkos : public FixWallDust, public KokkosBase, public DustBookSource {
 public:
  typedef DeviceType device_type;
  typedef ArrayTypes<DeviceType> AT;

  FixWallDustKokkos(class LAMMPS *, int, char **);
  ~FixWallDustKokkos() override;
  void post_constructor() override;
  void init() override;
  void post_force(int) override;
  void sync_output() override;
  void flush_book(double *book) override;
  void restart(char *) override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int pack_exchange_kokkos(const int &, DAT::tdual_xfloat_2d &, DAT::tdual_int_1d, DAT::tdual_int_1d,
                           ExecutionSpace) override;
  void unpack_exchange_kokkos(DAT::tdual_xfloat_2d &, DAT::tdual_int_1d &, int, int, int, ExecutionSpace) override;
  void sort_kokkos(Kokkos::BinSort<KeyViewType, BinOp> &) override;

  // per (normal, damping, rolling) law: the kernels over the channel bits (fix_wall_dust_kokkos_impl.h); public, as
  // nvcc requires of functions that hold device lambdas
  template <class Normal, class Damping, class Rolling> void launch_channels();
  template <class Normal, class Damping, class Rolling, int CH> void launch();

  DAT::tdual_float_2d k_whist;    // per atom: nwall x hw history doubles; whist (host) aliases its h_view
  Kokkos::View<WallType *, DeviceType> d_wall_type;
  Kokkos::View<DustKK::Acc<DustKK::WALL_ACC>, DeviceType> d_acc;
  Kokkos::View<double[DustAgg::Book::N], DeviceType> d_book;      // unflushed share of the book
  Kokkos::View<double[DustKK::WALL_LAST], DeviceType> d_last;     // the last step's sums
  Kokkos::View<double[3 * DustKK::MAXWALL], DeviceType> d_prev;   // last force on the particles, per wall (wall work)
  // host copies of d_book, d_last, d_prev (kept: a temporary mirror costs an allocation and a global fence when freed)
  typename Kokkos::View<double[DustAgg::Book::N], DeviceType>::HostMirror h_book;
  typename Kokkos::View<double[DustKK::WALL_LAST], DeviceType>::HostMirror h_last;
  typename Kokkos::View<double[3 * DustKK::MAXWALL], DeviceType>::HostMirror h_prev;

 private:
  FixDustOrientKokkos<DeviceType> *fix_orientKK;
  bigint nlaunch, nlaunch_synced;
  bool prev_pending;
};

}    // namespace LAMMPS_NS

#endif
#endif
