// SPDX-License-Identifier: GPL-2.0-only
// Copyright (c) 2026 the DUSTAGG developers (LICENSE)
/* -*- c++ -*- ----------------------------------------------------------
   DUSTAGG: internal fix NEIGH_HISTORY_DUST -- the contact history of pair dust/jkr: LAMMPS's fix NEIGH_HISTORY
   with exact restart files and a check of the history layout of restart files (docs/design.md, "Restart files").

   1. Exact restart files whatever command writes them.  Stock FixNeighHistory::write_restart() always calls
      pre_exchange(), which rebuilds the per-atom partner lists from the neighbor list of the last run.  The
      write_restart command (without noinit) first calls lmp->init(), comm->exchange() and comm->borders(): atoms
      that crossed a sub-domain boundary since the last re-neighboring migrate, local slots are refilled and the
      ghosts are rebuilt, so the old list's indices name other atoms.  pre_exchange() then files contacts under
      wrong partners and zeroes the arrivals' lists, overwriting the per-atom lists that post_run() had made and
      the exchange had carried correctly.  Here the per-atom lists are rebuilt only when the neighbor pages hold
      the newer data, i.e. inside a run (periodic 'restart N' files, written between steps with a consistent list);
      between runs (after post_run(), or after a restart was read) they are already current and are written as
      they are.
   2. unpack_restart() checks every atom's record against the current size (doubles per contact) and skips
      (counts) the ones that do not fit, so that pair dust/jkr can stop with a clear error (or, with 'pair_modify
      restart_mismatch discard', warn) instead of misreading the values.  The pair writes the layout and the
      keywords it follows into its own restart section, for the message.

   The fix reports the style NEIGH_HISTORY, so its restart files are those of fix NEIGH_HISTORY (and of the
   Kokkos variant, kokkos/fix_neigh_history_dust_kokkos.h, which shares this class's restart logic).
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(NEIGH_HISTORY_DUST,FixNeighHistoryDust);
// clang-format on
#else

#ifndef LMP_FIX_NEIGH_HISTORY_DUST_H
#define LMP_FIX_NEIGH_HISTORY_DUST_H

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "neighbor.h"
#include "update.h"
#include "dust_contact_core.h"
#include "fix_neigh_history.h"
#include "utils.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

namespace LAMMPS_NS {

// the history layout of pair dust/jkr and the keywords it follows (a record in the pair's restart section)
struct DustHistoryLayout {
  static constexpr int MAGIC = 0x4c484444;    // "DDHL"
  static constexpr int NINT = 10;              // magic, size, 3 offsets, damping, normal, 3 channel modes
  int size = 0, off_damp = 0, off_ptr = 0, off_twist = 0;
  int damping = 0, normal = 0, rolling = 0, sliding = 0, twisting = 0;
  void to_record(int *rec) const
  {
    const int r[NINT] = {MAGIC, size, off_damp, off_ptr, off_twist, damping, normal, rolling, sliding, twisting};
    std::copy(r, r + NINT, rec);
  }
  void from_record(const int *rec)
  {
    size = rec[1];
    off_damp = rec[2];
    off_ptr = rec[3];
    off_twist = rec[4];
    damping = rec[5];
    normal = rec[6];
    rolling = rec[7];
    sliding = rec[8];
    twisting = rec[9];
  }
  bool same_blocks(const DustHistoryLayout &o) const
  {
    return size == o.size && off_damp == o.off_damp && off_ptr == o.off_ptr && off_twist == o.off_twist;
  }
  // e.g. "5 doubles per contact: flag, damping (damping constant)"
  std::string describe() const
  {
    static const char *mode[] = {"no", "elastic", "inelastic"};
    auto pick = [](const char *const *names, int n, int k) { return (k >= 0 && k < n) ? names[k] : "?"; };
    std::string s = std::to_string(size) + " doubles per contact: flag";
    if (off_damp > 1) s += ", event force";
    if (off_ptr > off_damp) s += ", damping";
    if (off_twist > off_ptr) s += ", pointers";
    if (size > off_twist) s += ", twist";
    if (damping < 0) return s;    // size only (a file without the layout record)
    const char *damp = (damping < DustAgg::Registry::NDAMPING) ? DustAgg::Registry::damping_laws[damping].name : "?";
    return s + " (damping " + damp + " rolling " + pick(mode, 3, rolling) + " sliding " +
        pick(mode, 3, sliding) + " twisting " + pick(mode, 3, twisting) + ")";
  }
};

// what pair dust/jkr reads from its history fix, CPU or Kokkos (a non-template base for dynamic_cast)
class DustHistoryRestartState {
 public:
  virtual ~DustHistoryRestartState() noexcept(false) = default;    // (as LAMMPS's Pointers)
  int file_size = -1;               // doubles per contact found in the per-atom records (-1: no contact seen)
  int nbad_records = 0;             // this rank's per-atom records that did not fit and were skipped
  int nbad_contacts = 0;            // the contacts they held
};

template <class Base> class DustHistoryRestart : public Base, public DustHistoryRestartState {
 public:
  DustHistoryRestart(class LAMMPS *lmp, int narg, char **arg) : Base(lmp, narg, arg) {}

  // after Modify has set the style name it created the fix with, before it matches restart data
  void post_constructor() override
  {
    Base::post_constructor();
    delete[] this->style;
    this->style = utils::strdup("NEIGH_HISTORY");
  }

  // every run or minimization starts from the per-atom lists and then updates the neighbor pages
  void setup(int vflag) override
  {
    Base::setup(vflag);
    atom_lists_current = false;
  }
  void min_setup(int vflag) override
  {
    Base::min_setup(vflag);
    atom_lists_current = false;
  }
  void post_neighbor() override
  {
    Base::post_neighbor();
    atom_lists_current = false;
  }
  // the end of a run or minimization gathers the pages into the per-atom lists (pre_exchange())
  void post_run() override
  {
    Base::post_run();
    atom_lists_current = true;
  }

  void write_restart(FILE *fp) override
  {
    // inside a run the pages hold the current history and the list matches the atoms: gather it; between runs
    // the per-atom lists are current and the old list may name other atoms (write_restart exchanges them)
    if (!atom_lists_current) this->pre_exchange();
    if (this->comm->me == 0) {
      const int size = 0;    // no global data, as fix NEIGH_HISTORY (the layout record is pair dust/jkr's)
      fwrite(&size, sizeof(int), 1, fp);
    }
  }

 protected:
  // the per-atom lists hold the current history (from post_run() to the next setup; a new fix holds empty or
  // just-read lists); inside a run the neighbor pages do, and a restart written there gathers them
  bool atom_lists_current = true;

  // the Nth per-atom restart record of atom nlocal, [m, n, (partner, dnum values) x n], fits this fix's dnum?
  // (sizes 1 + {0,4} + {0,6} + {0,1} are all distinct, so the size identifies the layout)
  bool record_fits(int nlocal, int nth)
  {
    double **extra = this->atom->extra;
    int m = 0;
    for (int k = 0; k < nth; k++) m += static_cast<int>(extra[nlocal][m]);
    const int len = static_cast<int>(extra[nlocal][m]);
    const int n = static_cast<int>(extra[nlocal][m + 1]);
    if (n <= 0) return true;
    if ((len - 2) % n == 0) file_size = (len - 2) / n - 1;
    if (len == (this->dnum + 1) * n + 2) return true;
    ++nbad_records;
    nbad_contacts += n;
    return false;
  }
};

// the CPU history fix of pair dust/jkr
class FixNeighHistoryDust : public DustHistoryRestart<FixNeighHistory> {
  bool in_setup = false;

 public:
  FixNeighHistoryDust(class LAMMPS *lmp, int narg, char **arg) : DustHistoryRestart(lmp, narg, arg) {}

  // 3. A live contact whose two atoms left the neighbor cutoff (the pair's cutoff plus the skin) since the pair
  //    last saw it, i.e. one step moved them apart by more than the skin, is not in the new list: fix
  //    NEIGH_HISTORY would drop its row silently, and its break (U_N(-delta_c), the tangential springs) would be
  //    missing from the energy book.  The run stops instead (before the rows are moved to the new list).
  //    Only inside a run (not a minimization): at its setup the rows may name atoms moved or deleted on purpose
  //    between runs; and only for partners still present (an atom deleted during the run is not an unseen break).
  void post_neighbor() override
  {
    if (!in_setup && update->whichflag == 1) check_dropped_contacts();    // not in minimization (no book)
    DustHistoryRestart::post_neighbor();
  }
  void setup_post_neighbor() override
  {
    in_setup = true;
    DustHistoryRestart::setup_post_neighbor();
    in_setup = false;
  }
  void unpack_restart(int nlocal, int nth) override
  {
    if (record_fits(nlocal, nth)) {
      FixNeighHistory::unpack_restart(nlocal, nth);
    } else {
      npartner[nlocal] = 0;    // the record's values are not this layout's: never read them
      partner[nlocal] = nullptr;
      valuepartner[nlocal] = nullptr;
    }
  }

 private:
  void check_dropped_contacts()
  {
    if (!npartner || atom->map_style == Atom::MAP_NONE) return;
    double **x = atom->x;
    const int *type = atom->type;
    for (int i = 0; i < atom->nlocal; ++i)
      for (int k = 0; k < npartner[i]; ++k) {
        if (!DustAgg::flag_is_contact(valuepartner[i][dnum * k])) continue;
        int j = atom->map(partner[i][k]);
        if (j < 0) continue;
        j = domain->closest_image(i, j);
        const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
        const double rsq = dx * dx + dy * dy + dz * dz;
        if (rsq < neighbor->cutneighsq[type[i]][type[j]]) continue;
        const double r = sqrt(rsq);
        error->one(FLERR,
                   "Pair dust/jkr: the contact of atoms {} and {} left the neighbor cutoff (separation {:.6g}) by "
                   "step {} before the pair saw it break: one step moved the two atoms apart by more than the "
                   "neighbor skin ({:.6g}), and its break would be missing from the energy book; use a smaller time "
                   "step or a larger skin (neighbor)",
                   atom->tag[i], partner[i][k], r, update->ntimestep, neighbor->skin);
      }
  }
};

}    // namespace LAMMPS_NS

#endif
#endif
