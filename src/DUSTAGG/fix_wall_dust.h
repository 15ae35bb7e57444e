// SPDX-License-Identifier: GPL-2.0-only
// Copyright (c) 2026 the DUSTAGG developers (LICENSE)
/* -*- c++ -*- ----------------------------------------------------------
   DUSTAGG: fix wall/dust -- flat walls with the full dust contact model (the r2 -> infinity limit of pair
   dust/jkr; Seizinger et al. 2012, A&A 541, A59; docs/Howto_dust.rst, Walls): JKR/DMT normal with breaking at
   the wall delta_c, damping, rolling, sliding (anchor on the wall), twisting, inelastic corrections and the energy book (docs/fix_wall_dust.rst).
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(wall/dust,FixWallDust);
// clang-format on
#else

#ifndef LMP_FIX_WALL_DUST_H
#define LMP_FIX_WALL_DUST_H

#include "dust_contact_core.h"
#include "dust_material.h"
#include "fix.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixWallDust : public Fix {
 public:
  FixWallDust(class LAMMPS *, int, char **);
  ~FixWallDust() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_force(int) override;
  void reset_dt() override;
  double compute_array(int, int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

  double memory_usage() override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;

  // this rank's elastic energies of wall contacts at the last force evaluation: U_N, U_r, U_s, U_t
  double energy[4];
  // brings energy[] and the wall forces up to date (the Kokkos variant keeps them on the device)
  virtual void sync_output() {}
  // the live wall contacts' part of the modified energy's offset H~ - E, this rank's (compute dust/energy)
  double live_shadow();
  double shadow_pending = 0.0;    // this rank's estimate of the Phi of the wall contacts created on the last step

  struct Wall {
    double point0[3];      // a point of the plane at creation
    double normal[3];      // unit normal, from the wall into the particles' side
    double vel[3];         // constant velocity (vel keyword)
    std::string var[3];    // displacement variables (displace keyword), empty if unused
    int ivar[3];
    int moving;            // 0 fixed, 1 vel, 2 displace
    int glue;
    bool has_material;
    DustAgg::Material material;    // own wall material (else: the particle's)
    double rolling_mod, sliding_mod, twisting_mod, crit_sliding_mod;    // multiply the mixed values
    // state
    double disp[3];        // current displacement from point0
    double disp_ref[3];    // displacement at step_ref (vel walls)
    double disp_prev[3];   // at the last step (wall velocity for 'displace')
    double force[3];       // force on the wall from the particles (all ranks)
    double force_rank_prev[3];    // this rank's force on the particles at the last step (wall work)
    int ncontact;
  };

  struct WallType {    // per wall and atom type (read by the Kokkos kernel too)
    DustAgg::ContactMaterial cm;
    double xi_crit, rolling_mod, sliding_mod, twisting_mod, crit_sliding_mod;
    double r_cached;
    DustAgg::ContactScales sc;
    DustAgg::TangentialParams tp;
  };

 protected:
  std::vector<Wall> walls;
  int nwall;
  int hw;                  // history doubles per atom and wall
  int off_damp, off_ptr, off_anchor, off_twist;
  double **whist;          // per atom: nwall * hw
  int restart_bad_records = 0, restart_file_hw = 0;    // restart records of another size (checked in init)
  double dt;
  bigint step_ref;         // time origin of 'vel' walls
  int events_mode, events_given;    // event scheme in use; given by the keyword (-1: the pair's)
  int twist_stiffness, twist_stiffness_given;    // in use; given by the keyword (-1: the pair's convention)
  class PairDustJKR *pair;
  class FixDustOrient *fix_orient;
  class FixDustBook *fix_book;
  std::vector<double> forces_all;    // reduction buffer

  std::vector<WallType> wall_type;

  void layout();
  void update_walls();
  void check_periods();
  template <class Normal> void periods_for();
  void check_placement();
  template <class Normal, class Damping, class Rolling, int CH, bool SHADOW> void eval();
  template <class Normal> WallType &wall_type_for(int k, int type, double r);
  void wall_velocity(const Wall &wl, bool history_update, double *vw) const;
  void wall_input(DustAgg::WallContactInput &in, int i, const double *nw, const double *P, const double *vw,
                  bool any_periodic, const double *q, double *xu) const;
  template <class Normal, class Rolling, int CH> double live_shadow_of();
  template <class Normal, class Damping, class Rolling> void dispatch();
};

}    // namespace LAMMPS_NS

#endif
#endif
