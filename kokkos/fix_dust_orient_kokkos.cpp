// SPDX-License-Identifier: GPL-2.0-only
// Copyright (c) 2026 the DUSTAGG developers (LICENSE)
/* ----------------------------------------------------------------------
   DUSTAGG: fix dust/orient/kk (see fix_dust_orient_kokkos.h)

   Per step nothing crosses between host and device: post_integrate rotates the owned quaternions on the device,
   pre_force (base class) calls comm->forward_comm(this), which CommKokkos runs on the device because
   forward_comm_device is set, exchange and sort use the *_kokkos entry points.  The host copy is synchronized
   after the rotation on output steps only, and on demand (sync_host) for restart files and host styles.  The fix
   has no end_of_step, so that VerletKokkos keeps fusing fix nve/sphere/kk's final and next initial integration
   into one kernel (it does not with any end_of_step fix).
------------------------------------------------------------------------- */

#include "fix_dust_orient_kokkos.h"

#include "atom_kokkos.h"
#include "atom_masks.h"
#include "comm.h"
#include "kokkos.h"
#include "dust_kokkos_rows.h"
#include "dust_contact_core.h"
#include "memory_kokkos.h"
#include "output.h"
#include "update.h"
#include "utils.h"

#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

template <class DeviceType>
FixDustOrientKokkos<DeviceType>::FixDustOrientKokkos(LAMMPS *lmp, int narg, char **arg) :
    FixDustOrient(lmp, narg, arg)
{
  kokkosable = 1;
  atomKK = (AtomKokkos *) atom;
  execution_space = ExecutionSpaceFromDevice<DeviceType>::space;
  forward_comm_device = exchange_comm_device = sort_device = 1;
  comm_forward = 7;    // the host (classic) path carries omega too (pack_forward_comm); the device path 4 values
  datamask_read = OMEGA_MASK | MASK_MASK;
  datamask_modify = EMPTY_MASK;

  // the base class filled a plain array (init identity | random | variables): move it into the DualView
  const int nmax = atom->nmax, nlocal = atom->nlocal;
  double **plain = quat;
  quat = nullptr;
  memoryKK->create_kokkos(k_quat, quat, nmax, 4, "dust/orient/kk:quat");
  for (int i = 0; i < nmax; ++i)
    for (int k = 0; k < 4; ++k) quat[i][k] = (i < nlocal) ? plain[i][k] : (k == 0 ? 1.0 : 0.0);
  memory->destroy(plain);
  array_atom = quat;
  k_quat.modify_host();
}

// restart files carry the CPU style name, so that kk and CPU styles read each other's: per-atom restart data
// is matched by fix ID and style, and Modify sets the suffixed name after the constructor, before this call
template <class DeviceType> void FixDustOrientKokkos<DeviceType>::post_constructor()
{
  delete[] style;
  style = utils::strdup("dust/orient");
}

template <class DeviceType> FixDustOrientKokkos<DeviceType>::~FixDustOrientKokkos()
{
  if (copymode) return;
  memoryKK->destroy_kokkos(k_quat, quat);
  quat = nullptr;    // the base destructor frees nothing then
}

template <class DeviceType> typename ArrayTypes<DeviceType>::t_float_2d FixDustOrientKokkos<DeviceType>::device_quat()
{
  k_quat.template sync<DeviceType>();
  return k_quat.template view<DeviceType>();
}

// q(t+dt) from omega(t+dt/2), on the device (the same core function as the CPU fix)
template <class DeviceType> void FixDustOrientKokkos<DeviceType>::post_integrate()
{
  Kokkos::Profiling::pushRegion("dust/orient/kk::post_integrate");    // (for Kokkos Tools: launch_counts.py)
  atomKK->sync(execution_space, datamask_read);
  k_quat.template sync<DeviceType>();
  auto q = k_quat.template view<DeviceType>();
  auto omega = atomKK->k_omega.template view<DeviceType>();
  auto mask = atomKK->k_mask.template view<DeviceType>();
  const int bit = groupbit;
  const double step = dt;
  Kokkos::parallel_for(
      Kokkos::RangePolicy<DeviceType>(0, atom->nlocal), KOKKOS_LAMBDA(const int i) {
        if (!(mask[i] & bit)) return;
        double qi[4] = {q(i, 0), q(i, 1), q(i, 2), q(i, 3)};
        const double wi[3] = {omega(i, 0), omega(i, 1), omega(i, 2)};
        DustAgg::quat_rotate_step(qi, wi, step);
        for (int k = 0; k < 4; ++k) q(i, k) = qi[k];
      });
  k_quat.template modify<DeviceType>();
  // host copy for dumps and thermo output of f_ID: the quaternions change only here within a step
  if (update->ntimestep == output->next) sync_host();
  Kokkos::Profiling::popRegion();
}

// the ghosts' quaternions: on one rank from their owned atoms (ghosts_from_owners), else by the forward
// communication (FixDustOrient::pre_force)
template <class DeviceType> void FixDustOrientKokkos<DeviceType>::pre_force(int vflag)
{
  Kokkos::Profiling::pushRegion("dust/orient/kk::pre_force");
  if (!ghosts_from_owners()) FixDustOrient::pre_force(vflag);
  Kokkos::Profiling::popRegion();
}

// On one rank every ghost is a periodic image of an owned atom, the one the atom map gives for its tag (the lowest
// local index of a tag: Atom::map_set, AtomKokkos::map_set_device), and a quaternion is the same in every image.
// One kernel copies the owners' quaternions to the ghosts: the values the forward communication sends, without its
// two kernels and two fences per swap (CommKokkos::forward_comm_device).  Where that communication would run on the
// host (a host execution space, or 'comm no'), it also carries omega (pack_forward_comm), and so does this copy.
// Needs an atom map array; otherwise, and on several ranks, the forward communication runs.
template <class DeviceType> bool FixDustOrientKokkos<DeviceType>::ghosts_from_owners()
{
  if (comm->nprocs > 1 || atom->map_style != Atom::MAP_ARRAY) return false;
  const int nlocal = atom->nlocal, nall = atom->nlocal + atom->nghost;
  if (nall == nlocal) return true;    // no ghosts
  const bool with_omega = (execution_space == Host) || lmp->kokkos->forward_fix_comm_classic;
  atomKK->sync(execution_space, TAG_MASK | (with_omega ? OMEGA_MASK : EMPTY_MASK));
  atomKK->k_map_array.template sync<DeviceType>();
  k_quat.template sync<DeviceType>();
  auto q = k_quat.template view<DeviceType>();
  auto omega = atomKK->k_omega.template view<DeviceType>();
  auto tag = atomKK->k_tag.template view<DeviceType>();
  auto map = atomKK->k_map_array.template view<DeviceType>();
  Kokkos::parallel_for(
      Kokkos::RangePolicy<DeviceType>(nlocal, nall), KOKKOS_LAMBDA(const int j) {
        const int i = map(tag(j));
        if (i < 0) return;    // (every ghost's tag is mapped on one rank)
        for (int k = 0; k < 4; ++k) q(j, k) = q(i, k);
        if (with_omega)
          for (int k = 0; k < 3; ++k) omega(j, k) = omega(i, k);
      });
  k_quat.template modify<DeviceType>();
  if (with_omega) atomKK->modified(execution_space, OMEGA_MASK);
  return true;
}

template <class DeviceType> void FixDustOrientKokkos<DeviceType>::sync_host()
{
  Kokkos::Profiling::pushRegion("dust/orient/kk::sync_host");
  k_quat.sync_host();
  Kokkos::Profiling::popRegion();
}

template <class DeviceType> void *FixDustOrientKokkos<DeviceType>::extract(const char *str, int &dim)
{
  if (strcmp(str, "quat") == 0) sync_host();
  return FixDustOrient::extract(str, dim);
}

/* ---------------------------------------------------------------------- */

template <class DeviceType> void FixDustOrientKokkos<DeviceType>::grow_arrays(int nmax)
{
  // DualView::resize keeps the side modified last (the device where both are current) and gives the other a fresh
  // zeroed copy that its flags mark stale: no modify afterwards, which would send zeros over the data
  memoryKK->grow_kokkos(k_quat, quat, nmax, 4, "dust/orient/kk:quat");
  array_atom = quat;
}

template <class DeviceType> void FixDustOrientKokkos<DeviceType>::copy_arrays(int i, int j, int delflag)
{
  k_quat.sync_host();
  FixDustOrient::copy_arrays(i, j, delflag);
  k_quat.modify_host();
}

template <class DeviceType> void FixDustOrientKokkos<DeviceType>::set_arrays(int i)
{
  k_quat.sync_host();
  FixDustOrient::set_arrays(i);
  k_quat.modify_host();
}

template <class DeviceType> int FixDustOrientKokkos<DeviceType>::pack_exchange(int i, double *buf)
{
  k_quat.sync_host();
  return FixDustOrient::pack_exchange(i, buf);
}

template <class DeviceType> int FixDustOrientKokkos<DeviceType>::unpack_exchange(int nlocal, double *buf)
{
  k_quat.sync_host();
  const int n = FixDustOrient::unpack_exchange(nlocal, buf);
  k_quat.modify_host();
  return n;
}

template <class DeviceType> int FixDustOrientKokkos<DeviceType>::pack_restart(int i, double *buf)
{
  k_quat.sync_host();
  return FixDustOrient::pack_restart(i, buf);
}

template <class DeviceType> void FixDustOrientKokkos<DeviceType>::unpack_restart(int nlocal, int nth)
{
  k_quat.sync_host();
  FixDustOrient::unpack_restart(nlocal, nth);
  k_quat.modify_host();
}

// host (classic) forward communication, which LAMMPS uses with several ranks on GPUs without GPU-aware MPI
// ('gpu/aware off', or an MPI without CUDA support) and with 'comm no'.  There CommKokkos::forward_comm (LAMMPS
// 4Feb2025) synchronizes only x and v to the host before the atom style packs x, v and omega, and marks only x
// and v modified after the unpack: the ghosts' omega on the device stays that of the last re-neighboring (and
// the host packs a stale omega).  The pair needs the ghosts' omega (twisting, correction booking), so on this path
// the quaternion message carries each atom's current omega as well
template <class DeviceType>
int FixDustOrientKokkos<DeviceType>::pack_forward_comm(int n, int *list, double *buf, int pbc_flag, int *pbc)
{
  // the base class's message (4 per atom), then the atoms' omega (3 per atom)
  k_quat.sync_host();
  atomKK->sync(Host, OMEGA_MASK);
  int m = FixDustOrient::pack_forward_comm(n, list, buf, pbc_flag, pbc);
  double **omega = atom->omega;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) buf[m++] = omega[list[i]][k];
  return m;
}

template <class DeviceType> void FixDustOrientKokkos<DeviceType>::unpack_forward_comm(int n, int first, double *buf)
{
  k_quat.sync_host();
  atomKK->sync(Host, OMEGA_MASK);
  FixDustOrient::unpack_forward_comm(n, first, buf);
  double **omega = atom->omega;
  int m = 4 * n;
  for (int i = first; i < first + n; ++i)
    for (int k = 0; k < 3; ++k) omega[i][k] = buf[m++];
  k_quat.modify_host();
  atomKK->modified(Host, OMEGA_MASK);
}

/* ----------------------------------------------------------------------
   device communication: ghosts (forward), migration (exchange), sorting
------------------------------------------------------------------------- */

template <class DeviceType>
int FixDustOrientKokkos<DeviceType>::pack_forward_comm_kokkos(int n, DAT::tdual_int_1d k_sendlist,
                                                             DAT::tdual_xfloat_1d &k_buf, int, int *)
{
  if (n == 0) return 0;    // (no launch for the empty swaps of a non-periodic single-rank run)
  k_quat.template sync<DeviceType>();
  auto q = k_quat.template view<DeviceType>();
  auto list = k_sendlist.template view<DeviceType>();
  auto buf = k_buf.template view<DeviceType>();
  Kokkos::parallel_for(
      Kokkos::RangePolicy<DeviceType>(0, n), KOKKOS_LAMBDA(const int m) {
        const int j = list(m);
        for (int k = 0; k < 4; ++k) buf(4 * m + k) = q(j, k);
      });
  return 4 * n;
}

template <class DeviceType>
void FixDustOrientKokkos<DeviceType>::unpack_forward_comm_kokkos(int n, int first, DAT::tdual_xfloat_1d &k_buf)
{
  if (n == 0) return;
  k_quat.template sync<DeviceType>();
  auto q = k_quat.template view<DeviceType>();
  auto buf = k_buf.template view<DeviceType>();
  Kokkos::parallel_for(
      Kokkos::RangePolicy<DeviceType>(0, n), KOKKOS_LAMBDA(const int m) {
        for (int k = 0; k < 4; ++k) q(first + m, k) = buf(4 * m + k);
      });
  k_quat.template modify<DeviceType>();
}

template <class DeviceType>
int FixDustOrientKokkos<DeviceType>::pack_exchange_kokkos(const int &nsend, DAT::tdual_xfloat_2d &k_buf,
    DAT::tdual_int_1d k_sendlist, DAT::tdual_int_1d k_copylist, ExecutionSpace)
{
  return DustKK::pack_exchange_rows<DeviceType>(k_quat, 4, nsend, k_buf, k_sendlist, k_copylist);
}

template <class DeviceType>
void FixDustOrientKokkos<DeviceType>::unpack_exchange_kokkos(DAT::tdual_xfloat_2d &k_buf, DAT::tdual_int_1d &k_indices,
    int nrecv, int nrecv1, int nextrarecv1, ExecutionSpace)
{
  DustKK::unpack_exchange_rows<DeviceType>(k_quat, 4, k_buf, k_indices, nrecv, nrecv1, nextrarecv1);
}

template <class DeviceType>
void FixDustOrientKokkos<DeviceType>::sort_kokkos(Kokkos::BinSort<KeyViewType, BinOp> &sorter)
{
  DustKK::sort_rows(k_quat, sorter);
}

namespace LAMMPS_NS {
template class FixDustOrientKokkos<LMPDeviceType>;
#if defined(LMP_KOKKOS_GPU) && !defined(DUSTAGG_KK_NO_HOST_VARIANTS)
template class FixDustOrientKokkos<LMPHostType>;
#endif
}    // namespace LAMMPS_NS
