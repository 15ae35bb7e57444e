// SPDX-License-Identifier: GPL-2.0-only
// Copyright (c) 2026 the DUSTAGG developers (LICENSE)
/* -*- c++ -*- ----------------------------------------------------------
   DUSTAGG: fix dust/orient/kk -- the Kokkos variant of fix dust/orient (issue 5).  The quaternions live in a
   DualView and stay on the device: the rotation step (dust_contact_core.h quat_rotate_step) runs there, ghost
   quaternions travel through the device forward communication, and exchange and sorting act on the device copy.
   The host copy is brought up to date only for output, restart files, host-side styles and extract().
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(dust/orient/kk,FixDustOrientKokkos<LMPDeviceType>);
FixStyle(dust/orient/kk/device,FixDustOrientKokkos<LMPDeviceType>);
FixStyle(dust/orient/kk/host,FixDustOrientKokkos<LMPHostType>);
// clang-format on
#else

#ifndef LMP_FIX_DUST_ORIENT_KOKKOS_H
#define LMP_FIX_DUST_ORIENT_KOKKOS_H

#include "fix_dust_orient.h"
#include "kokkos_base.h"
#include "kokkos_type.h"

namespace LAMMPS_NS {

template <class DeviceType> class FixDustOrientKokkos : public FixDustOrient, public KokkosBase {
 public:
  typedef DeviceType device_type;
  typedef ArrayTypes<DeviceType> AT;

  FixDustOrientKokkos(class LAMMPS *, int, char **);
  ~FixDustOrientKokkos() override;
  void post_constructor() override;
  void post_integrate() override;
  void pre_force(int) override;
  void sync_host() override;
  void *extract(const char *, int &) override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;

  int pack_forward_comm_kokkos(int, DAT::tdual_int_1d, DAT::tdual_xfloat_1d &, int, int *) override;
  void unpack_forward_comm_kokkos(int, int, DAT::tdual_xfloat_1d &) override;
  int pack_exchange_kokkos(const int &, DAT::tdual_xfloat_2d &, DAT::tdual_int_1d, DAT::tdual_int_1d,
                           ExecutionSpace) override;
  void unpack_exchange_kokkos(DAT::tdual_xfloat_2d &, DAT::tdual_int_1d &, int, int, int, ExecutionSpace) override;
  void sort_kokkos(Kokkos::BinSort<KeyViewType, BinOp> &) override;

  // the quaternions of owned and ghost atoms; quat (host) aliases k_quat.h_view
  DAT::tdual_float_2d k_quat;
  // device view, current after pre_force (ghosts included)
  typename AT::t_float_2d device_quat();

  // one rank: the ghosts' quaternions copied from their owned atoms in one kernel (public: it holds an extended
  // __host__ __device__ lambda, which CUDA does not allow in a private or protected member function)
  bool ghosts_from_owners();
};

}    // namespace LAMMPS_NS

#endif
#endif
