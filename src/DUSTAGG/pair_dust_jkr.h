// SPDX-License-Identifier: GPL-2.0-only
// Copyright (c) 2026 the DUSTAGG developers (LICENSE)
/* -*- c++ -*- ----------------------------------------------------------
   DUSTAGG: pair_style dust/jkr -- JKR (or DMT) adhesive contacts of micron-sized dust grains after Dominik &
   Tielens, Wada et al. (2007) and Seizinger & Kley.  Contacts form at delta = 0 and break at delta = -delta_c.
   The formulas live in dust_contact_core.h; this class gathers inputs, calls the core and scatters results.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(dust/jkr,PairDustJKR);
// clang-format on
#else

#ifndef LMP_PAIR_DUST_JKR_H
#define LMP_PAIR_DUST_JKR_H

#include "dust_contact_core.h"
#include "dust_material.h"
#include "pair.h"

#include <string>
#include <utility>
#include <vector>

namespace LAMMPS_NS {

struct DustHistoryLayout;    // fix_neigh_history_dust.h

class PairDustJKR : public Pair {
 public:
  // the laws are indices into the registry (dust_core_registry.h); the defaults are its first entries
  enum NormalLaw { NORMAL_JKR = 0, NORMAL_DMT = 1 };
  enum DampingLaw { DAMPING_NONE = 0, DAMPING_CONSTANT = 1, DAMPING_VISCOELASTIC = 2 };
  // contact creation and break: located inside the step (default) or at the step (docs/pair_dust_jkr.rst, Events)
  enum EventsMode { EVENTS_LOCATED = 0, EVENTS_STEP = 1 };
  // Energy book (cumulative, per rank): see FixDustBook and compute dust/energy.
  enum Book {
    BOOK_BREAK = DustAgg::Book::BREAK,
    BOOK_CREATE = DustAgg::Book::CREATE,
    BOOK_DAMP = DustAgg::Book::DAMP,
    BOOK_ROLL = DustAgg::Book::ROLL,
    BOOK_SLIDE = DustAgg::Book::SLIDE,
    BOOK_TWIST = DustAgg::Book::TWIST,
    BOOK_WALL_WORK = DustAgg::Book::WALL_WORK,
    NBOOK = DustAgg::Book::N
  };
  // tangential channels: off, elastic only, elastic + inelastic pointer corrections (Wada et al. 2007,
  // appendix; docs/Howto_dust.rst)
  enum ChannelMode { CHANNEL_OFF = 0, CHANNEL_ELASTIC = 1, CHANNEL_INELASTIC = 2 };
  enum ChannelBit { CH_ROLL = DustAgg::CH_ROLL, CH_SLIDE = DustAgg::CH_SLIDE, CH_TWIST = DustAgg::CH_TWIST };

  PairDustJKR(class LAMMPS *);
  ~PairDustJKR() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  void reset_dt() override;
  void modify_params(int, char **) override;
  double single(int, int, int, int, double, double, double, double &) override;
  void *extract(const char *, int &) override;
  const double *tangential_energy() const { return eng_tangential; }
  // the live contacts' part of the modified energy's offset H~ - E at the end of a step, this rank's (collective:
  // it sends the full-step velocities to the ghost atoms; pair_dust_jkr_shadow.cpp)
  double live_shadow();
  double shadow_pending = 0.0;    // this rank's estimate of the Phi of the contacts created on the last step
  bool shadow_bookings() const { return fix_last_force != nullptr; }    // (CPU, a tangential channel, shadow yes)
  // for the wall fix, which uses the same laws, channels and materials
  int normal() const { return normal_law; }
  int damping() const { return damping_law; }
  int rolling() const { return rolling_law; }
  int events() const { return events_mode; }
  int channel_bits() const { return channels; }
  int channel_mode(int bit) const
  {
    return bit == CH_ROLL ? rolling_mode : (bit == CH_SLIDE ? sliding_mode : twisting_mode);
  }
  int twisting_convention() const { return twist_stiffness; }
  const DustAgg::Material &material(int type) const { return type_material[type]; }
  // pair_coeff has set the material of this type
  bool has_material(int type) const { return allocated && type >= 1 && type < ntypes_plus1 && setflag[type][type]; }
  // equilibrium compression delta0 of a contact of radii ri, rj between types i, j (the normal law's scales)
  double equilibrium_overlap(int itype, int jtype, double ri, double rj) const;
  class FixDustOrient *orientation() const { return fix_orient; }
  // the live contacts of the last force evaluation (compute dust/aggregate, dust/fragment/atom): appends the index
  // pairs (i, j) of the half list whose history flag is set (stretched contacts included), i owned, j owned or
  // ghost.  An owned-ghost contact is listed on one rank with newton on, on both ranks with newton off.  Returns
  // false when there is no list or history yet (no force evaluation since the pair was defined)
  virtual bool live_contacts(std::vector<int> &pairs);
  // pair_modify restart_mismatch: what a restart state that cannot be restored does (docs: Restart info)
  enum RestartMismatch { RESTART_MISMATCH_ERROR = 0, RESTART_MISMATCH_DISCARD = 1 };
  int restart_mismatch_policy() const { return restart_mismatch; }
  DustHistoryLayout history_layout() const;
  double memory_usage() override;

  // run checks (docs/pair_dust_jkr.rst, "Checks"): time step against the shortest contact period, overlaps at
  // setup, non-finite state, radii beyond the neighbor cutoff
  enum DtCheck { DTCHECK_OFF = 0, DTCHECK_WARN = 1, DTCHECK_ERROR = 2 };
  enum NanCheck { NANCHECK_OFF = 0, NANCHECK_ENERGY = 1, NANCHECK_EVERY = 2 };
  // the time step rule dt <= T/50 and the hard limit dt <= T/5 for the shortest contact period T
  static constexpr double DT_RULE = 50.0, DT_HARD = 5.0;
  // overlaps at setup: warning beyond OVERLAP_WARN delta0
  static constexpr double OVERLAP_WARN = 10.0;
  // representative atom of each type present (the one with the shortest contact period with itself), all ranks:
  // radius, mass (0 where the type has no atoms), and the moment-of-inertia factor c of I = c m r^2
  const std::vector<double> &type_radius() const { return rep_radius; }
  const std::vector<double> &type_mass() const { return rep_mass; }
  const std::vector<double> &type_inertia() const { return rep_inertia; }
  // compare dt with a contact period T (seconds in run units) of the named contact mode: warn above T/DT_RULE,
  // stop above T/DT_HARD (dtcheck); keeps the shortest period seen since init for timestep changes
  void check_timestep(double T, const std::string &what);

  // contact scales of the type pair (i, j) for the representative atoms above (compute dust/scales, extract):
  // fills NSCALES values in the order of SCALE_NAMES; false (and zeros) where a type has no atoms
  static constexpr int NSCALES = 22;
  static const char *const SCALE_NAMES[NSCALES];
  bool type_pair_scales(int i, int j, double *row);

  // mixed tangential limits and modifiers of a type pair (plain data: also copied to the device by the kk style)
  struct TangentialMix {
    double xi_crit = 0, rolling_mod = 1, sliding_mod = 1, twisting_mod = 1, crit_sliding_mod = 1;
  };

  // history layout (doubles per contact), stored tag-canonical and sign-tagged (docs/design.md)
  int size_history;
  int size_history_created;    // dnum of the history fix this pair created
  class FixNeighHistory *fix_history;
  class FixDustBook *fix_book;
  class FixDustLastForce *fix_last_force;    // the last step's forces (shadow bookings; CPU, tangential channels)

 protected:
  int normal_law, damping_law, rolling_law;
  int events_mode;
  int rolling_mode, sliding_mode, twisting_mode, twist_stiffness;
  int shadow_mode = 1;          // pair_style keyword shadow yes|no
  int channels;                 // CH_* bits of the enabled channels
  int off_damp, off_ptr, off_twist;    // history offsets of the channel blocks (docs/design.md)
  double dt;
  class FixDustOrient *fix_orient;
  // rotation matrices A(q) of owned and ghost atoms, 9 doubles each (quat_to_rotation), built once per force
  // evaluation from fix dust/orient's quaternions: the contacts read their two pointers' matrices from here
  double *rotation = nullptr;
  int nmax_rotation = 0;
  void update_rotations();
  int restart_mismatch = RESTART_MISMATCH_ERROR;
  std::vector<int> restart_layout_rec;    // the history layout record of the restart file read (empty: none)
  double eng_tangential[3];     // this rank's U_r, U_s, U_t of the last energy step
  std::vector<DustAgg::Material> type_material;       // per atom type, run units
  std::vector<DustAgg::ContactMaterial> pair_material;  // per type pair (ntypes+1)^2, mixed
  std::vector<TangentialMix> pair_tangential;             // per type pair, mixed
  // per type pair: scales and tangential parameters of the last radii seen (monodisperse runs always hit)
  struct ScaleCache {
    double ri = -1.0, rj = -1.0;
    DustAgg::ContactScales sc;
    DustAgg::TangentialParams tp;
  };
  std::vector<ScaleCache> scale_cache;
  std::vector<double> maxrad;                          // per type, largest radius present at init
  std::vector<double> maxrad_all;
  std::vector<double> maxrad_cut;                      // per type, the radius the cutoff assumes (maxradius)
  std::vector<std::pair<std::string, double>> maxradius_args;    // 'maxradius TYPES R' as given
  int dtcheck, nancheck;
  std::vector<double> rep_radius, rep_mass, rep_inertia;
  double period_min;            // shortest contact period since init (pair and walls)
  std::string period_what;
  double dt_reported, period_reported;    // last time step and period reported, so runs do not repeat it
  int category_reported = -1;             // 0 below the rule, 1 above it, 2 above the limit

  void scan_periods();
  template <class Normal> bool type_pair_scales_law(int i, int j, double *row);
  void report_scales();                   // the table of type_pair_scales in the log, when it changed
  std::vector<double> scales_reported;    // the last table reported
  std::vector<double **> scale_tables;    // per SCALE_NAMES entry, a (ntypes+1)^2 table for extract()
  void fill_scale_tables();
  template <class Normal>
  DustAgg::ContactPeriods periods(int itype, int jtype, double ri, double mi, double ci, double rj, double mj,
                                  double cj);
  void check_finite();
  void check_overlaps(bool setup);
  void overlap_error(bool setup, double worst, double worst_d, tagint *tw);    // (collective)
  void check_radii_vs_cutoff();
  void check_kernel_layout(const DustAgg::ContactLayout &L);    // error unless L is the history fix's layout
  void unresolved_break(const DustAgg::PairContactInput &in, const DustAgg::ContactScales &sc, double booked,
                        tagint ta, tagint tb);

  void allocate();
  void mix_all();
  int ntypes_plus1 = 0;
  DustAgg::ContactMaterial &cmat(int i, int j) { return pair_material[i * ntypes_plus1 + j]; }
  template <class Normal, class Damping, class Rolling, int CH, int EVFLAG, int NEWTON_PAIR> void eval();
  template <class Normal, class Damping, class Rolling, int CH> void dispatch_ev();
  template <class Normal, class Rolling, int CH> double live_shadow_of();
  template <class Normal, class Damping, class Rolling> void dispatch_channels();
  void layout_history();
  void check_history_restart();
  void check_unmatched_restart_fixes();
  DustAgg::TangentialParams tangential(int itype, int jtype, const DustAgg::ContactScales &sc);
  template <class Normal> double cut_for(int i, int j);
  // the stored history of pair (i,j) for single(), from the half list and fix NEIGH_HISTORY's host arrays
  // (the kk pair looks it up in host copies of its device list and history)
  virtual bool contact_flag(int i, int j, double **hist_out);
  // the half list holds the pair once, in the row of i (as compute pair/local asks) or of an owned j:
  // numneigh(a), neigh(a, jj) and hist(a, jj) (the history doubles of that entry) read some copy of list and history
  template <class NumNeigh, class Neigh, class Hist>
  static bool find_history(int i, int j, int nlocal, NumNeigh numneigh, Neigh neigh, Hist hist, double **hist_out)
  {
    const int rows[2][2] = {{i, j}, {j, i}};
    for (const auto &row : rows) {
      const int a = row[0], b = row[1];
      if (a >= nlocal) continue;
      for (int jj = 0; jj < numneigh(a); jj++)
        if ((neigh(a, jj) & NEIGHMASK) == b) {
          *hist_out = hist(a, jj);
          return DustAgg::flag_is_contact((*hist_out)[0]);    // [events] a row broken on the last step is none
        }
    }
    return false;
  }
};

}    // namespace LAMMPS_NS

#endif
#endif
