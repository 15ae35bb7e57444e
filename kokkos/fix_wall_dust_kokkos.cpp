// SPDX-License-Identifier: GPL-2.0-only
// Copyright (c) 2026 the DUSTAGG developers (LICENSE)
/* ----------------------------------------------------------------------
   DUSTAGG: fix wall/dust/kk (see fix_wall_dust_kokkos.h)
------------------------------------------------------------------------- */

#include "fix_wall_dust_kokkos.h"

#include "atom_kokkos.h"
#include "atom_masks.h"
#include "dust_kokkos_rows.h"
#include "comm.h"
#include "error.h"
#include "dust_lammps.h"
#include "fix_dust_orient_kokkos.h"
#include "memory_kokkos.h"
#include "update.h"
#include "utils.h"

#include <cmath>

using namespace LAMMPS_NS;
using namespace DustAgg;

template <class DeviceType>
FixWallDustKokkos<DeviceType>::FixWallDustKokkos(LAMMPS *lmp, int narg, char **arg) :
    FixWallDust(lmp, narg, arg), fix_orientKK(nullptr), nlaunch(0), nlaunch_synced(-1), prev_pending(false)
{
  if (nwall > DustKK::MAXWALL)
    error->all(FLERR, "Fix wall/dust/kk supports at most {} walls per fix (this one has {}): use several fixes",
               DustKK::MAXWALL, nwall);
  kokkosable = 1;
  atomKK = (AtomKokkos *) atom;
  execution_space = ExecutionSpaceFromDevice<DeviceType>::space;
  exchange_comm_device = sort_device = 1;
  datamask_read = X_MASK | V_MASK | OMEGA_MASK | F_MASK | TORQUE_MASK | RADIUS_MASK | RMASS_MASK | TYPE_MASK | MASK_MASK |
                  IMAGE_MASK;
  datamask_modify = F_MASK | TORQUE_MASK;

  // the base class made a plain history array (all zero): replace it by the DualView
  memory->destroy(whist);
  whist = nullptr;
  memoryKK->create_kokkos(k_whist, whist, atom->nmax, nwall * hw, "wall/dust/kk:history");
  for (int i = 0; i < atom->nmax; ++i)
    for (int m = 0; m < nwall * hw; ++m) whist[i][m] = 0.0;
  k_whist.modify_host();

  d_acc = Kokkos::View<DustKK::Acc<DustKK::WALL_ACC>, DeviceType>("wall/dust/kk:acc");
  d_book = Kokkos::View<double[DustAgg::Book::N], DeviceType>("wall/dust/kk:book");
  d_last = Kokkos::View<double[DustKK::WALL_LAST], DeviceType>("wall/dust/kk:last");
  d_prev = Kokkos::View<double[3 * DustKK::MAXWALL], DeviceType>("wall/dust/kk:prev");
  h_book = Kokkos::create_mirror_view(d_book);
  h_last = Kokkos::create_mirror_view(d_last);
  h_prev = Kokkos::create_mirror_view(d_prev);
}

// restart files carry the CPU style name, so that kk and CPU styles read each other's: per-atom restart data
// is matched by fix ID and style, and Modify sets the suffixed name after the constructor, before this call
template <class DeviceType> void FixWallDustKokkos<DeviceType>::post_constructor()
{
  delete[] style;
  style = utils::strdup("wall/dust");
}

template <class DeviceType> FixWallDustKokkos<DeviceType>::~FixWallDustKokkos()
{
  if (copymode) return;
  memoryKK->destroy_kokkos(k_whist, whist);
  whist = nullptr;
}

template <class DeviceType> void FixWallDustKokkos<DeviceType>::init()
{
  FixWallDust::init();
  fix_orientKK = dynamic_cast<FixDustOrientKokkos<DeviceType> *>(fix_orient);
  if (pair->channel_bits() && !fix_orientKK)
    error->all(FLERR, "Fix wall/dust/kk with rolling, sliding or twisting needs fix dust/orient/kk (use -sf kk)");
  // per wall and type, the scales at the type's radius where all its atoms share one (else computed per contact)
  atomKK->sync(Host, RADIUS_MASK | TYPE_MASK);
  const std::vector<double> rt = uniform_radius_per_type(lmp);
  const int ntp1 = atom->ntypes + 1;
  for (int k = 0; k < nwall; ++k)
    for (int t = 1; t < ntp1; ++t) {
      WallType &wt = wall_type[k * ntp1 + t];
      wt.r_cached = rt[t];
      if (rt[t] < 0.0) continue;
      wt.sc = Registry::with_normal_law(pair->normal(), [&](auto n) { return decltype(n)::scales(rt[t], wt.cm); });
      if (pair->channel_bits()) {
        wt.tp = tangential_params(wt.sc, wt.cm, wt.xi_crit, wt.rolling_mod, wt.sliding_mod, wt.twisting_mod,
                                  wt.crit_sliding_mod, twist_stiffness,
                                  pair->channel_mode(PairDustJKR::CH_TWIST) == PairDustJKR::CHANNEL_INELASTIC);
      }
    }
  d_wall_type = Kokkos::View<WallType *, DeviceType>("wall/dust/kk:wall_type", wall_type.size());
  auto h = Kokkos::create_mirror_view(d_wall_type);
  for (size_t k = 0; k < wall_type.size(); ++k) h(k) = wall_type[k];
  Kokkos::deep_copy(d_wall_type, h);
}

// a restart gave the last force on the particles (wall work): it goes to the device before the next step
template <class DeviceType> void FixWallDustKokkos<DeviceType>::restart(char *buf)
{
  FixWallDust::restart(buf);
  prev_pending = true;
}

template <class DeviceType> void FixWallDustKokkos<DeviceType>::post_force(int)
{
  Kokkos::Profiling::pushRegion("wall/dust/kk::post_force");    // (for Kokkos Tools: launch_counts.py)
  if (!update->setupflag) update_walls();
  atomKK->sync(execution_space, datamask_read);
  if (prev_pending) {
    for (int k = 0; k < nwall; ++k)
      for (int d = 0; d < 3; ++d) h_prev(3 * k + d) = walls[k].force_rank_prev[d];
    Kokkos::deep_copy(d_prev, h_prev);
    prev_pending = false;
  }
  dispatch_laws(pair->normal(), pair->damping(), pair->rolling(), events_mode, [&](auto n, auto d, auto r) {
    this->template launch_channels<decltype(n), decltype(d), decltype(r)>();
  });
  atomKK->modified(execution_space, datamask_modify);
  ++nlaunch;
  Kokkos::Profiling::popRegion();
}

// the last step's wall forces (summed over ranks), contact counts and this rank's energies, once per step;
// called on all ranks (thermo, compute dust/energy, write_restart)
template <class DeviceType> void FixWallDustKokkos<DeviceType>::sync_output()
{
  if (nlaunch_synced == nlaunch) return;
  nlaunch_synced = nlaunch;
  Kokkos::Profiling::pushRegion("wall/dust/kk::sync_output");
  Kokkos::deep_copy(h_last, d_last);
  Kokkos::deep_copy(h_prev, d_prev);
  const auto &h = h_last;
  const auto &hp = h_prev;
  std::vector<double> sum(4 * nwall);
  for (int k = 0; k < 4 * nwall; ++k) sum[k] = h(k);
  MPI_Allreduce(MPI_IN_PLACE, sum.data(), 4 * nwall, MPI_DOUBLE, MPI_SUM, world);
  for (int k = 0; k < nwall; ++k) {
    for (int d = 0; d < 3; ++d) {
      walls[k].force[d] = sum[4 * k + d];
      walls[k].force_rank_prev[d] = hp(3 * k + d);
    }
    walls[k].ncontact = (int) lround(sum[4 * k + 3]);
  }
  for (int m = 0; m < 4; ++m) energy[m] = h(4 * DustKK::MAXWALL + m);
  Kokkos::Profiling::popRegion();
}

// (the clearing is queued on the device, without the fences of the synchronous scalar deep_copy)
template <class DeviceType> void FixWallDustKokkos<DeviceType>::flush_book(double *book)
{
  Kokkos::Profiling::pushRegion("wall/dust/kk::flush_book");
  Kokkos::deep_copy(h_book, d_book);
  for (int k = 0; k < DustAgg::Book::N; ++k) book[k] += h_book(k);
  Kokkos::deep_copy(DeviceType(), d_book, 0.0);
  Kokkos::Profiling::popRegion();
}

/* ---------------------------------------------------------------------- */

template <class DeviceType> void FixWallDustKokkos<DeviceType>::grow_arrays(int nmax)
{
  // as fix dust/orient/kk: resize keeps the side modified last, the flags mark the other stale
  memoryKK->grow_kokkos(k_whist, whist, nmax, nwall * hw, "wall/dust/kk:history");
}

template <class DeviceType> void FixWallDustKokkos<DeviceType>::copy_arrays(int i, int j, int delflag)
{
  k_whist.sync_host();
  FixWallDust::copy_arrays(i, j, delflag);
  k_whist.modify_host();
}

template <class DeviceType> void FixWallDustKokkos<DeviceType>::set_arrays(int i)
{
  k_whist.sync_host();
  FixWallDust::set_arrays(i);
  k_whist.modify_host();
}

template <class DeviceType> int FixWallDustKokkos<DeviceType>::pack_exchange(int i, double *buf)
{
  k_whist.sync_host();
  return FixWallDust::pack_exchange(i, buf);
}

template <class DeviceType> int FixWallDustKokkos<DeviceType>::unpack_exchange(int nlocal, double *buf)
{
  k_whist.sync_host();
  const int n = FixWallDust::unpack_exchange(nlocal, buf);
  k_whist.modify_host();
  return n;
}

template <class DeviceType> int FixWallDustKokkos<DeviceType>::pack_restart(int i, double *buf)
{
  k_whist.sync_host();
  return FixWallDust::pack_restart(i, buf);
}

template <class DeviceType> void FixWallDustKokkos<DeviceType>::unpack_restart(int nlocal, int nth)
{
  k_whist.sync_host();
  FixWallDust::unpack_restart(nlocal, nth);
  k_whist.modify_host();
}

template <class DeviceType>
int FixWallDustKokkos<DeviceType>::pack_exchange_kokkos(const int &nsend, DAT::tdual_xfloat_2d &k_buf,
    DAT::tdual_int_1d k_sendlist, DAT::tdual_int_1d k_copylist, ExecutionSpace)
{
  return DustKK::pack_exchange_rows<DeviceType>(k_whist, nwall * hw, nsend, k_buf, k_sendlist, k_copylist);
}

template <class DeviceType>
void FixWallDustKokkos<DeviceType>::unpack_exchange_kokkos(DAT::tdual_xfloat_2d &k_buf, DAT::tdual_int_1d &k_indices,
    int nrecv, int nrecv1, int nextrarecv1, ExecutionSpace)
{
  DustKK::unpack_exchange_rows<DeviceType>(k_whist, nwall * hw, k_buf, k_indices, nrecv, nrecv1, nextrarecv1);
}

template <class DeviceType>
void FixWallDustKokkos<DeviceType>::sort_kokkos(Kokkos::BinSort<KeyViewType, BinOp> &sorter)
{
  DustKK::sort_rows(k_whist, sorter);
}

namespace LAMMPS_NS {
template class FixWallDustKokkos<LMPDeviceType>;
#if defined(LMP_KOKKOS_GPU) && !defined(DUSTAGG_KK_NO_HOST_VARIANTS)
template class FixWallDustKokkos<LMPHostType>;
#endif
}    // namespace LAMMPS_NS
