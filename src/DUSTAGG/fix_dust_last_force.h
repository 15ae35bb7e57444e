// SPDX-License-Identifier: GPL-2.0-only
// Copyright (c) 2026 the DUSTAGG developers (LICENSE)
/* -*- c++ -*- ----------------------------------------------------------
   DUSTAGG: internal fix DUST/LAST_FORCE -- the total force and torque on each atom at the end of the last step
   (every pair, fix and wall contribution), for the shadow bookings of the tangential channels
   (dust_core_shadow.h).  Created by pair dust/jkr when a tangential channel is on; the values migrate with the atoms,
   and the pair sends them to the ghost atoms before its contact loop.  A restart needs nothing: the setup of every
   run refills them from the forces it computes.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(DUST/LAST_FORCE,FixDustLastForce);
// clang-format on
#else

#ifndef LMP_FIX_DUST_LAST_FORCE_H
#define LMP_FIX_DUST_LAST_FORCE_H

#include "fix.h"

namespace LAMMPS_NS {

class FixDustLastForce : public Fix {
 public:
  FixDustLastForce(class LAMMPS *, int, char **);
  ~FixDustLastForce() override;
  int setmask() override;
  void setup(int) override;
  void end_of_step() override;

  double memory_usage() override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;

  double *last;    // per atom (owned and ghost): force then torque, 6 doubles, flat

 private:
  void capture();
};

}    // namespace LAMMPS_NS

#endif
#endif
