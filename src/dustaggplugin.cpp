// SPDX-License-Identifier: GPL-2.0-only
// Copyright (c) 2026 the DUSTAGG developers (LICENSE)
/* ----------------------------------------------------------------------
   DUSTAGG plugin entry point: registers every DUSTAGG style (load with 'plugin load dustaggplugin.so' or put
   the file on LAMMPS_PLUGIN_PATH).  Kept outside src/DUSTAGG so that directory also works as a LAMMPS package.
------------------------------------------------------------------------- */

#include "lammpsplugin.h"
#include "library.h"
#include "lmptype.h"
#include "version.h"

#include "compute_dust_aggregate.h"
#include "compute_dust_energy.h"
#include "compute_dust_fragment_atom.h"
#include "compute_dust_scales.h"
#include "dust_aggregate.h"
#include "fix_dust_book.h"
#include "fix_dust_last_force.h"
#include "fix_dust_orient.h"
#include "fix_neigh_history_dust.h"
#include "fix_wall_dust.h"
#include "pair_dust_jkr.h"
#ifdef DUSTAGG_KOKKOS
#include "fix_dust_orient_kokkos.h"
#include "fix_neigh_history_dust_kokkos.h"
#include "fix_wall_dust_kokkos.h"
#include "pair_dust_jkr_kokkos.h"
#endif

#include <mpi.h>

#include <cstdio>
#include <cstring>
#include <string>

using namespace LAMMPS_NS;

/* ----------------------------------------------------------------------
   Load-time ABI check.  The styles derive from LAMMPS classes (Pair, Fix, Compute, Command) whose layouts can change
   between any two LAMMPS releases and with the integer sizes of LAMMPS_SMALLBIG / SMALLSMALL / BIGBIG, so the
   plugin loads only into a LAMMPS of the same version number (num_ver, the date of LAMMPS_VERSION; the stable
   "Update n" releases of one version share it), the same tagint/bigint/imageint sizes and the same MPI (an MPI
   library with the same sizeof(MPI_Comm), or the STUBS library) as the headers it was compiled against.  The
   running LAMMPS is queried through the C library interface only (library.h), whose functions do not depend on
   class layouts.  A mismatch: a warning and nothing registered.  The DUSTAGG_EXPECT_* definitions override the
   compiled-in values (for the test of this check).
------------------------------------------------------------------------- */

#ifndef DUSTAGG_EXPECT_TAGINT
#define DUSTAGG_EXPECT_TAGINT ((int) sizeof(tagint))
#endif
#ifndef DUSTAGG_EXPECT_BIGINT
#define DUSTAGG_EXPECT_BIGINT ((int) sizeof(bigint))
#endif
#ifndef DUSTAGG_EXPECT_IMAGEINT
#define DUSTAGG_EXPECT_IMAGEINT ((int) sizeof(imageint))
#endif
#ifndef DUSTAGG_EXPECT_VERSION
#define DUSTAGG_EXPECT_VERSION 0    // 0: the version of the headers, from LAMMPS_VERSION
#endif
// what lammps_config_has_mpi_support() returns: 0 for the STUBS, else sizeof(MPI_Comm) (8 Open MPI, 4 MPICH)
#ifdef MPI_STUBS
#define DUSTAGG_EXPECT_MPI 0
#else
#define DUSTAGG_EXPECT_MPI ((int) sizeof(MPI_Comm))
#endif

// "4 Feb 2025" -> 20250204, as LAMMPS computes num_ver; 0 if it cannot be read
static int version_number(const char *version)
{
  static const char *months[] = {"Jan", "Feb", "Mar", "Apr", "May", "Jun",
                                 "Jul", "Aug", "Sep", "Oct", "Nov", "Dec"};
  int day = 0, year = 0;
  char mon[4] = {0};
  if (sscanf(version, "%d %3s %d", &day, mon, &year) != 3) return 0;
  for (int m = 0; m < 12; ++m)
    if (strcmp(mon, months[m]) == 0) return year * 10000 + (m + 1) * 100 + day;
  return 0;
}

// empty if the running LAMMPS matches the compiled-in values, else the message saying what differs
static std::string abi_mismatch(void *lmp)
{
  const int want_ver = DUSTAGG_EXPECT_VERSION ? DUSTAGG_EXPECT_VERSION : version_number(LAMMPS_VERSION);
  const int want[3] = {DUSTAGG_EXPECT_TAGINT, DUSTAGG_EXPECT_BIGINT, DUSTAGG_EXPECT_IMAGEINT};
  const char *names[3] = {"tagint", "bigint", "imageint"};
  const int have_ver = lammps_version(lmp);
  std::string diff;
  char buf[256];
  if (have_ver != want_ver) {
    snprintf(buf, sizeof(buf), " LAMMPS version %d (this LAMMPS: %d);", want_ver, have_ver);
    diff += buf;
  }
  for (int k = 0; k < 3; ++k) {
    const int have = lammps_extract_setting(lmp, names[k]);
    if (have != want[k]) {
      snprintf(buf, sizeof(buf), " sizeof(%s) %d bytes (this LAMMPS: %d);", names[k], want[k], have);
      diff += buf;
    }
  }
  const int have_mpi = lammps_config_has_mpi_support();
  if (have_mpi != DUSTAGG_EXPECT_MPI) {
    auto mpi = [](int n) {
      return n ? "an MPI library with sizeof(MPI_Comm) " + std::to_string(n) : std::string("the serial MPI STUBS");
    };
    diff += " " + mpi(DUSTAGG_EXPECT_MPI) + " (this LAMMPS: " + mpi(have_mpi) + ");";
  }
  if (diff.empty()) return diff;
  diff.pop_back();
  return "DUSTAGG plugin NOT loaded, no style registered: it was compiled for" + diff +
      ". Rebuild dustaggplugin.so against the headers (LAMMPS_SOURCE_DIR) and the library of this LAMMPS";
}

static Pair *pair_dust_jkr_creator(LAMMPS *lmp)
{
  return new PairDustJKR(lmp);
}
#ifdef DUSTAGG_KOKKOS
static Pair *pair_dust_jkr_kk_creator(LAMMPS *lmp)
{
  return new PairDustJKRKokkos<LMPDeviceType>(lmp);
}
// the /kk/host variants (the kk styles on the host of a GPU build) can be left out to halve device compile times
#if !defined(LMP_KOKKOS_GPU) || !defined(DUSTAGG_KK_NO_HOST_VARIANTS)
#define DUSTAGG_KK_HOST 1
static Pair *pair_dust_jkr_kk_host_creator(LAMMPS *lmp)
{
  return new PairDustJKRKokkos<LMPHostType>(lmp);
}
#endif
template <class T> static Fix *fix_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new T(lmp, argc, argv);
}
#endif
static Fix *fix_dust_book_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixDustBook(lmp, argc, argv);
}
static Fix *fix_dust_last_force_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixDustLastForce(lmp, argc, argv);
}
static Fix *fix_neigh_history_dust_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixNeighHistoryDust(lmp, argc, argv);
}
static Fix *fix_dust_orient_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixDustOrient(lmp, argc, argv);
}
static Fix *fix_wall_dust_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixWallDust(lmp, argc, argv);
}
static Command *dust_aggregate_creator(LAMMPS *lmp)
{
  return new DustAggregate(lmp);
}
static Compute *compute_dust_energy_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new ComputeDustEnergy(lmp, argc, argv);
}
static Compute *compute_dust_scales_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new ComputeDustScales(lmp, argc, argv);
}
static Compute *compute_dust_aggregate_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new ComputeDustAggregate(lmp, argc, argv);
}
static Compute *compute_dust_fragment_atom_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new ComputeDustFragmentAtom(lmp, argc, argv);
}

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  lammpsplugin_t plugin;
  auto register_plugin = (lammpsplugin_regfunc) regfunc;

  const std::string mismatch = abi_mismatch(lmp);
  if (!mismatch.empty()) {
    if (lammps_extract_setting(lmp, "world_rank") == 0) lammps_error(lmp, LMP_ERROR_WARNING, mismatch.c_str());
    return;
  }

  plugin.version = LAMMPS_VERSION;
  plugin.author = "DUSTAGG developers";
  plugin.handle = handle;

  // every style: pairs and commands are made from the LAMMPS instance alone (creator.v1: plugin.cpp's pair and
  // command maps), fixes and computes from their arguments (creator.v2).  Kokkos styles: name/kk and
  // name/kk/device run in the device space, name/kk/host on the host
  using F1 = lammpsplugin_factory1 *;
  using F2 = lammpsplugin_factory2 *;
  struct Style {
    const char *style, *name, *info;
    F1 v1;
    F2 v2;
  };
  const Style styles[] = {
      {"pair", "dust/jkr", "DUSTAGG JKR/DMT dust contact pair style", (F1) &pair_dust_jkr_creator, nullptr},
#ifdef DUSTAGG_KOKKOS
      {"pair", "dust/jkr/kk", "DUSTAGG dust/jkr, Kokkos", (F1) &pair_dust_jkr_kk_creator, nullptr},
      {"pair", "dust/jkr/kk/device", "DUSTAGG dust/jkr, Kokkos", (F1) &pair_dust_jkr_kk_creator, nullptr},
#ifdef DUSTAGG_KK_HOST
      {"pair", "dust/jkr/kk/host", "DUSTAGG dust/jkr, Kokkos", (F1) &pair_dust_jkr_kk_host_creator, nullptr},
#endif
#endif
      {"fix", "DUST/BOOK", "DUSTAGG internal energy book", nullptr, (F2) &fix_dust_book_creator},
      {"fix", "DUST/LAST_FORCE", "DUSTAGG internal last-step forces (shadow bookings)", nullptr,
       (F2) &fix_dust_last_force_creator},
      {"fix", "NEIGH_HISTORY_DUST", "DUSTAGG internal contact history of pair dust/jkr", nullptr,
       (F2) &fix_neigh_history_dust_creator},
      {"fix", "dust/orient", "DUSTAGG per-atom orientation quaternions", nullptr, (F2) &fix_dust_orient_creator},
      {"fix", "wall/dust", "DUSTAGG walls with the dust contact model", nullptr, (F2) &fix_wall_dust_creator},
#ifdef DUSTAGG_KOKKOS
      {"fix", "dust/orient/kk", "DUSTAGG fix, Kokkos", nullptr, (F2) &fix_creator<FixDustOrientKokkos<LMPDeviceType>>},
      {"fix", "dust/orient/kk/device", "DUSTAGG fix, Kokkos", nullptr,
       (F2) &fix_creator<FixDustOrientKokkos<LMPDeviceType>>},
#ifdef DUSTAGG_KK_HOST
      {"fix", "dust/orient/kk/host", "DUSTAGG fix, Kokkos", nullptr, (F2) &fix_creator<FixDustOrientKokkos<LMPHostType>>},
#endif
      {"fix", "wall/dust/kk", "DUSTAGG fix, Kokkos", nullptr, (F2) &fix_creator<FixWallDustKokkos<LMPDeviceType>>},
      {"fix", "wall/dust/kk/device", "DUSTAGG fix, Kokkos", nullptr, (F2) &fix_creator<FixWallDustKokkos<LMPDeviceType>>},
#ifdef DUSTAGG_KK_HOST
      {"fix", "wall/dust/kk/host", "DUSTAGG fix, Kokkos", nullptr, (F2) &fix_creator<FixWallDustKokkos<LMPHostType>>},
#endif
      {"fix", "NEIGH_HISTORY_DUST/KK/DEVICE", "DUSTAGG fix, Kokkos", nullptr,
       (F2) &fix_creator<FixNeighHistoryDustKokkos<LMPDeviceType>>},
#ifdef DUSTAGG_KK_HOST
      {"fix", "NEIGH_HISTORY_DUST/KK/HOST", "DUSTAGG fix, Kokkos", nullptr,
       (F2) &fix_creator<FixNeighHistoryDustKokkos<LMPHostType>>},
#endif
#endif
      {"compute", "dust/energy", "DUSTAGG energy closure", nullptr, (F2) &compute_dust_energy_creator},
      {"compute", "dust/scales", "DUSTAGG contact scales per type pair (F_c, delta0, delta_c, E_hyst, v_stick, periods, dt)",
       nullptr, (F2) &compute_dust_scales_creator},
      {"compute", "dust/aggregate",
       "DUSTAGG aggregate structure: R_g, filling factor, coordination, fragments, fractal dimension", nullptr,
       (F2) &compute_dust_aggregate_creator},
      {"compute", "dust/fragment/atom", "DUSTAGG per-atom fragment ID and coordination number", nullptr,
       (F2) &compute_dust_fragment_atom_creator},
      {"command", "dust_aggregate", "DUSTAGG aggregate builder (BPCA, BCCA, BAM1/2, CPE, hex, RBD)",
       (F1) &dust_aggregate_creator, nullptr},
  };
  for (const Style &s : styles) {
    plugin.style = s.style;
    plugin.name = s.name;
    plugin.info = s.info;
    if (s.v1) plugin.creator.v1 = s.v1;
    else plugin.creator.v2 = s.v2;
    (*register_plugin)(&plugin, lmp);
  }
}
