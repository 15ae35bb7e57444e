// SPDX-License-Identifier: GPL-2.0-only
// Copyright (c) 2026 the DUSTAGG developers (LICENSE)
/* ----------------------------------------------------------------------
   DUSTAGG: pair_style dust/jkr/kk (see pair_dust_jkr_kokkos.h)
------------------------------------------------------------------------- */

#include "pair_dust_jkr_kokkos.h"

#include "atom_kokkos.h"
#include "atom_masks.h"
#include "comm.h"
#include "compute.h"
#include "dust_lammps.h"
#include "error.h"
#include "fix_dust_book.h"
#include "fix_dust_orient_kokkos.h"
#include "fix_neigh_history_kokkos.h"
#include "force.h"
#include "kokkos.h"
#include "memory_kokkos.h"
#include "modify.h"
#include "neigh_request.h"
#include "neigh_list_kokkos.h"
#include "neighbor.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace DustAgg;

template <class DeviceType>
PairDustJKRKokkos<DeviceType>::PairDustJKRKokkos(LAMMPS *lmp)  :
    PairDustJKR(lmp), fix_historyKK(nullptr), fix_orientKK(nullptr), neighflag(0), pvector_read(true)
{
  kokkosable = 1;
  atomKK = (AtomKokkos *) atom;
  execution_space = ExecutionSpaceFromDevice<DeviceType>::space;
  datamask_read = X_MASK | V_MASK | OMEGA_MASK | F_MASK | TORQUE_MASK | TYPE_MASK | TAG_MASK | RMASS_MASK | RADIUS_MASK;
  datamask_modify = F_MASK | TORQUE_MASK;
  d_book = Kokkos::View<double[DustAgg::Book::N], DeviceType>("dust/jkr/kk:book");
  h_book = Kokkos::create_mirror_view(d_book);
}

template <class DeviceType> PairDustJKRKokkos<DeviceType>::~PairDustJKRKokkos() {}

template <class DeviceType> void PairDustJKRKokkos<DeviceType>::init_style()
{
  // the Kokkos history fix replaces the placeholder before the base class would create a CPU one
  if (!fix_history) {
    layout_history();
    // (NEIGH_HISTORY_DUST/KK: restart files exchangeable with pair dust/jkr, fix_neigh_history_dust_kokkos.h)
    const std::string cmd = fmt::format("NEIGH_HISTORY_DUST all NEIGH_HISTORY_DUST/KK/{} {}",
                                        execution_space == Device ? "DEVICE" : "HOST", size_history);
    fix_history = dynamic_cast<FixNeighHistory *>(modify->replace_fix("NEIGH_HISTORY_DUST_DUMMY", cmd, 1));
    if (!fix_history) error->all(FLERR, "Pair style dust/jkr/kk could not create its Kokkos history fix");
    size_history_created = size_history;
  }
  fix_historyKK = (FixNeighHistoryKokkos<DeviceType> *) fix_history;
  PairDustJKR::init_style();
  if (force->newton_pair) error->all(FLERR, "Pair style dust/jkr/kk requires newton off (-pk kokkos newton off)");

  neighflag = lmp->kokkos->neighflag;
  auto request = neighbor->find_request(this);
  request->set_kokkos_host(std::is_same_v<DeviceType, LMPHostType> && !std::is_same_v<DeviceType, LMPDeviceType>);
  request->set_kokkos_device(std::is_same_v<DeviceType, LMPDeviceType>);
  if (neighflag == FULL) error->all(FLERR, "Pair style dust/jkr/kk needs a half neighbor list (-pk kokkos neigh half)");

  // per-type-pair tables to the device
  const int n = (atom->ntypes + 1) * (atom->ntypes + 1);
  d_material = Kokkos::View<ContactMaterial *, DeviceType>("dust/jkr/kk:material", n);
  d_tangential = Kokkos::View<TangentialMix *, DeviceType>("dust/jkr/kk:tangential", n);
  auto h_material = Kokkos::create_mirror_view(d_material);
  auto h_tangential = Kokkos::create_mirror_view(d_tangential);
  for (int k = 0; k < n; ++k) {
    h_material(k) = pair_material[k];
    h_tangential(k) = pair_tangential[k];
  }
  Kokkos::deep_copy(d_material, h_material);
  Kokkos::deep_copy(d_tangential, h_tangential);
  // the radius each type's cutoff assumes (PairDustJKR::init_style), for the radius check on the device
  d_maxrad_cut = Kokkos::View<double *, DeviceType>("dust/jkr/kk:maxrad_cut", atom->ntypes + 1);
  auto h_maxrad_cut = Kokkos::create_mirror_view(d_maxrad_cut);
  for (int t = 0; t <= atom->ntypes; ++t) h_maxrad_cut(t) = maxrad_cut[t];
  Kokkos::deep_copy(d_maxrad_cut, h_maxrad_cut);

  // contact scales per type pair at the types' radii (where all atoms of a type share one), computed here with
  // the functions the kernel would call
  atomKK->sync(Host, RADIUS_MASK | TYPE_MASK);
  const std::vector<double> rt = uniform_radius_per_type(lmp);
  d_scales = Kokkos::View<DustKK::ScaleEntry *, DeviceType>("dust/jkr/kk:scales", n);
  auto h_scales = Kokkos::create_mirror_view(d_scales);
  const int ntp1 = atom->ntypes + 1;
  for (int it = 0; it < ntp1; ++it)
    for (int jt = 0; jt < ntp1; ++jt) {
      DustKK::ScaleEntry &e = h_scales(it * ntp1 + jt);
      e.ri = e.rj = -1.0;    // no atom has this radius: always computed
      if (it == 0 || jt == 0 || rt[it] < 0.0 || rt[jt] < 0.0) continue;
      e.ri = rt[it];
      e.rj = rt[jt];
      const double R = reduced_radius(e.ri, e.rj);
      const ContactMaterial &cm = pair_material[it * ntp1 + jt];
      e.sc = Registry::with_normal_law(normal_law, [&](auto nl) { return decltype(nl)::scales(R, cm); });
      if (channels) e.tp = tangential(it, jt, e.sc);
    }
  Kokkos::deep_copy(d_scales, h_scales);

  // compute pair is the only reader of pvector; fix DUST/BOOK flushes the device book itself whenever the book is
  // read (compute dust/energy, restart files, extract), so without a compute pair energy steps leave it on the device
  pvector_read = false;
  for (const auto *c : modify->get_compute_list())
    if (strcmp(c->style, "pair") == 0) pvector_read = true;

  // orientations from the device view of fix dust/orient/kk; a host fix dust/orient is copied every step
  fix_orientKK = dynamic_cast<FixDustOrientKokkos<DeviceType> *>(fix_orient);
  if (channels && !fix_orientKK && comm->me == 0)
    error->warning(FLERR, "Pair style dust/jkr/kk with a host fix dust/orient: quaternions are copied to the device "
                          "every step (use fix dust/orient/kk, e.g. with -sf kk)");
}

// the device share of the book into the host book (called by fix DUST/BOOK before it is read)
// (a host mirror kept from the constructor: a temporary one costs an allocation and, when it is freed, a global
// fence; the clearing is queued on the device without the fences of the synchronous scalar deep_copy)
template <class DeviceType> void PairDustJKRKokkos<DeviceType>::flush_book(double *book)
{
  Kokkos::Profiling::pushRegion("dust/jkr/kk::flush_book");
  Kokkos::deep_copy(h_book, d_book);
  for (int k = 0; k < DustAgg::Book::N; ++k) book[k] += h_book(k);
  Kokkos::deep_copy(DeviceType(), d_book, 0.0);
  Kokkos::Profiling::popRegion();
}

// single() (PairDustJKR::single) finds the pair's history here: the base class reads the host list and history
// arrays, which a Kokkos device list and history do not fill (stretched contacts would read as broken)
template <class DeviceType> bool PairDustJKRKokkos<DeviceType>::host_copy()
{
  if (!list || !fix_historyKK) return false;
  if (!host_copy_current) {
    auto *k_list = static_cast<NeighListKokkos<DeviceType> *>(list);
    h_neighbors = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), k_list->d_neighbors);
    h_numneigh = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), k_list->d_numneigh);
    h_ilist = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), k_list->d_ilist);
    fix_historyKK->k_firstvalue.sync_host();
    if (fix_orientKK) fix_orientKK->sync_host();
    host_copy_current = true;
  }
  return true;
}

template <class DeviceType> bool PairDustJKRKokkos<DeviceType>::contact_flag(int i, int j, double **hist_out)
{
  *hist_out = nullptr;
  if (!host_copy()) return false;
  static_assert(std::is_same_v<typename DAT::tdual_float_2d::array_layout, Kokkos::LayoutRight>,
                "a contact's history doubles are contiguous");
  auto &hv = fix_historyKK->k_firstvalue.h_view;
  const int nrows = h_numneigh.extent(0);
  auto numneigh = [&](int a) { return a < nrows ? h_numneigh(a) : 0; };
  auto neigh = [&](int a, int jj) { return h_neighbors(a, jj); };
  auto hist = [&](int a, int jj) { return &hv(a, size_history * jj); };
  return find_history(i, j, atom->nlocal, numneigh, neigh, hist, hist_out);
}

// the rows of the device list's atoms ilist(ii), ii < inum, as the kernel walks them; the computes that call this
// read x, image, mask, tag, type, radius and rmass on the host
template <class DeviceType> bool PairDustJKRKokkos<DeviceType>::live_contacts(std::vector<int> &pairs)
{
  pairs.clear();
  if (!host_copy()) return false;
  atomKK->sync(Host, X_MASK | IMAGE_MASK | MASK_MASK | TAG_MASK | TYPE_MASK | RADIUS_MASK | RMASS_MASK);
  auto &hv = fix_historyKK->k_firstvalue.h_view;
  const int inum = std::min<int>(list->inum, h_ilist.extent(0));
  for (int ii = 0; ii < inum; ++ii) {
    const int i = h_ilist(ii);
    for (int jj = 0; jj < h_numneigh(i); ++jj)
      if (DustAgg::flag_is_contact(hv(i, size_history * jj))) {    // [events] not a row broken on the last step
        pairs.push_back(i);
        pairs.push_back(h_neighbors(i, jj) & NEIGHMASK);
      }
  }
  return true;
}

template <class DeviceType> void PairDustJKRKokkos<DeviceType>::compute(int eflag_in, int vflag_in)
{
  Kokkos::Profiling::pushRegion("dust/jkr/kk::compute");    // (for Kokkos Tools: bench/kokkos/launch_counts.py)
  ev_init(eflag_in, vflag_in, 0);
  if (eflag_atom || vflag_atom) error->all(FLERR, "Pair style dust/jkr/kk has no per-atom energy or virial yet");
  host_copy_current = false;    // single()'s host copies
  if (eflag_either) eng_tangential[0] = eng_tangential[1] = eng_tangential[2] = 0.0;
  atomKK->sync(execution_space, datamask_read);
  atomKK->modified(execution_space, datamask_modify);

  // orientations of owned and ghost atoms (fix dust/orient/kk has sent the ghosts in pre_force)
  if (channels && fix_orientKK) {
    d_quat = fix_orientKK->device_quat();
  } else if (channels) {
    const int nall = atom->nlocal + atom->nghost;
    if ((int) k_quat_copy.extent(0) < nall) k_quat_copy = DAT::tdual_float_2d("dust/jkr/kk:quat", atom->nmax, 4);
    double **q = fix_orient->quat;
    for (int i = 0; i < nall; ++i)
      for (int k = 0; k < 4; ++k) k_quat_copy.h_view(i, k) = q[i][k];
    k_quat_copy.modify_host();
    k_quat_copy.template sync<DeviceType>();
    d_quat = k_quat_copy.template view<DeviceType>();
  }

  // radii after each re-neighboring (check_radii_vs_cutoff names the atom: error->one, this rank only)
  if (neighbor->ago == 0 && device_radii_over_cutoff() > 0) {
    atomKK->sync(Host, RADIUS_MASK | TYPE_MASK | TAG_MASK);
    check_radii_vs_cutoff();
  }
  if (update->setupflag) device_check_overlaps(true);    // the placement, before the first forces
  dispatch_laws(normal_law, damping_law, rolling_law, events_mode, [&](auto n, auto d, auto r) {
    this->template launch_channels<decltype(n), decltype(d), decltype(r)>();
  });
  // the finite state on the nancheck steps: a device count on all ranks, the host's report (check_finite, which
  // names the atoms) only where it is not zero; then the overlaps (as the CPU style; its setup warning of overlaps
  // beyond 10 delta0 is the CPU style's only)
  if (nancheck == NANCHECK_EVERY || (nancheck == NANCHECK_ENERGY && eflag_either)) {
    int mine = device_nonfinite_count();
    int all = 0;
    MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_SUM, world);
    if (all > 0) {
      atomKK->sync(Host, X_MASK | V_MASK | OMEGA_MASK | F_MASK | TORQUE_MASK | TAG_MASK);
      check_finite();
    }
    if (!update->setupflag) device_check_overlaps(false);
  }
  // compute pair reads pvector on the steps that tally energies
  if (evflag && pvector_read) {
    flush_book(fix_book->book);
    for (int k = 0; k < NBOOK; ++k) pvector[k] = fix_book->book[k];
  }
  Kokkos::Profiling::popRegion();
}

template <class DeviceType> int PairDustJKRKokkos<DeviceType>::device_radii_over_cutoff()
{
  auto d_maxrad = d_maxrad_cut;
  atomKK->sync(execution_space, RADIUS_MASK | TYPE_MASK);
  auto d_radius = atomKK->k_radius.template view<DeviceType>();
  auto d_type = atomKK->k_type.template view<DeviceType>();
  int n = 0;
  Kokkos::parallel_reduce(
      "dust/jkr/kk:radii", Kokkos::RangePolicy<typename DeviceType::execution_space>(0, atom->nlocal),
      KOKKOS_LAMBDA(const int i, int &c) {
        if (radius_beyond_cutoff(d_radius(i), d_maxrad(d_type(i)))) ++c;
      },
      n);
  return n;
}

template <class DeviceType> void PairDustJKRKokkos<DeviceType>::device_check_overlaps(bool setup)
{
  atomKK->sync(execution_space, X_MASK | RADIUS_MASK);
  auto x = atomKK->k_x.template view<DeviceType>();
  auto rad = atomKK->k_radius.template view<DeviceType>();
  auto *k_list = static_cast<NeighListKokkos<DeviceType> *>(list);
  auto d_neighbors = k_list->d_neighbors;
  auto d_ilist = k_list->d_ilist;
  auto d_numneigh = k_list->d_numneigh;
  const long long nall = atom->nlocal + atom->nghost;
  // the largest delta/r_small of this rank's neighbor pairs and the pair (i nall + j) that has it
  using Reducer = Kokkos::MaxLoc<double, long long, typename DeviceType::memory_space>;
  typename Reducer::value_type worst;
  Kokkos::parallel_reduce(
      "dust/jkr/kk:overlaps", Kokkos::RangePolicy<typename DeviceType::execution_space>(0, list->inum),
      KOKKOS_LAMBDA(const int ii, typename Reducer::value_type &w) {
        const int i = d_ilist(ii);
        for (int jj = 0; jj < d_numneigh(i); ++jj) {
          const int j = d_neighbors(i, jj) & NEIGHMASK;
          const double dx = x(i, 0) - x(j, 0), dy = x(i, 1) - x(j, 1), dz = x(i, 2) - x(j, 2);
          const double rsq = dx * dx + dy * dy + dz * dz, radsum = rad(i) + rad(j);
          if (rsq >= radsum * radsum) continue;
          const double ratio = DustAgg::overlap_over_smaller(sqrt(rsq), rad(i), rad(j));
          if (ratio > w.val) {
            w.val = ratio;
            w.loc = i * nall + j;
          }
        }
      },
      Reducer(worst));
  // the pair's tags and distance from the host only where it fails (its distance is read only then)
  tagint tw[2] = {0, 0};
  double worst_d = 1.0;
  if (worst.val >= 1.0) {
    atomKK->sync(Host, X_MASK | TAG_MASK);
    const int i = (int) (worst.loc / nall), j = (int) (worst.loc % nall);
    double **xh = atom->x;
    const double dx = xh[i][0] - xh[j][0], dy = xh[i][1] - xh[j][1], dz = xh[i][2] - xh[j][2];
    worst_d = sqrt(dx * dx + dy * dy + dz * dz);
    tw[0] = atom->tag[i];
    tw[1] = atom->tag[j];
  }
  overlap_error(setup, worst.val, worst_d, tw);
}

template <class DeviceType> int PairDustJKRKokkos<DeviceType>::device_nonfinite_count()
{
  atomKK->sync(execution_space, X_MASK | V_MASK | OMEGA_MASK | F_MASK | TORQUE_MASK);
  auto x = atomKK->k_x.template view<DeviceType>();
  auto v = atomKK->k_v.template view<DeviceType>();
  auto w = atomKK->k_omega.template view<DeviceType>();
  auto f = atomKK->k_f.template view<DeviceType>();
  auto tq = atomKK->k_torque.template view<DeviceType>();
  auto q = d_quat;
  const bool with_quat = channels && q.extent(0) > 0;
  int n = 0;
  Kokkos::parallel_reduce(
      "dust/jkr/kk:nancheck", Kokkos::RangePolicy<typename DeviceType::execution_space>(0, atom->nlocal),
      KOKKOS_LAMBDA(const int i, int &c) {
        bool ok = true;
        for (int k = 0; k < 3; ++k)
          ok = ok && Kokkos::isfinite(x(i, k)) && Kokkos::isfinite(v(i, k)) && Kokkos::isfinite(w(i, k)) &&
              Kokkos::isfinite(f(i, k)) && Kokkos::isfinite(tq(i, k));
        if (with_quat)
          for (int k = 0; k < 4; ++k) ok = ok && Kokkos::isfinite(q(i, k));
        if (!ok) ++c;
      },
      n);
  return n;
}

namespace LAMMPS_NS {
template class PairDustJKRKokkos<LMPDeviceType>;
#if defined(LMP_KOKKOS_GPU) && !defined(DUSTAGG_KK_NO_HOST_VARIANTS)
template class PairDustJKRKokkos<LMPHostType>;
#endif
}    // namespace LAMMPS_NS
