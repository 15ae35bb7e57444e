// SPDX-License-Identifier: GPL-2.0-only
// Copyright (c) 2026 the DUSTAGG developers (LICENSE)
/* ----------------------------------------------------------------------
   DUSTAGG: internal fix DUST/LAST_FORCE (see fix_dust_last_force.h)
------------------------------------------------------------------------- */

#include "fix_dust_last_force.h"

#include "atom.h"
#include "error.h"
#include "memory.h"

using namespace LAMMPS_NS;
using namespace FixConst;

FixDustLastForce::FixDustLastForce(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg), last(nullptr)
{
  if (narg != 3) error->all(FLERR, "Illegal fix DUST/LAST_FORCE command: it is internal to pair dust/jkr");
  if (!atom->torque_flag) error->all(FLERR, "Fix DUST/LAST_FORCE needs atom torques (atom_style sphere)");
  comm_forward = 6;
  FixDustLastForce::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  for (int i = 0; i < 6 * atom->nmax; ++i) last[i] = 0.0;
}

FixDustLastForce::~FixDustLastForce()
{
  atom->delete_callback(id, Atom::GROW);
  memory->destroy(last);
}

int FixDustLastForce::setmask()
{
  return END_OF_STEP;
}

// the setup of a run: the forces of its first state (all contributions: the fixes' setup adds theirs first when
// they come before this fix, which the pair creates at its first init)
void FixDustLastForce::setup(int)
{
  capture();
}

void FixDustLastForce::end_of_step()
{
  capture();
}

void FixDustLastForce::capture()
{
  double **f = atom->f, **torque = atom->torque;
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; ++i)
    for (int k = 0; k < 3; ++k) {
      last[6 * i + k] = f[i][k];
      last[6 * i + 3 + k] = torque[i][k];
    }
}

double FixDustLastForce::memory_usage()
{
  return (double) atom->nmax * 6 * sizeof(double);
}

void FixDustLastForce::grow_arrays(int nmax)
{
  memory->grow(last, 6 * nmax, "dust/last_force:last");
}

void FixDustLastForce::copy_arrays(int i, int j, int)
{
  for (int k = 0; k < 6; ++k) last[6 * j + k] = last[6 * i + k];
}

void FixDustLastForce::set_arrays(int i)
{
  for (int k = 0; k < 6; ++k) last[6 * i + k] = 0.0;
}

int FixDustLastForce::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < 6; ++k) buf[k] = last[6 * i + k];
  return 6;
}

int FixDustLastForce::unpack_exchange(int nlocal, double *buf)
{
  for (int k = 0; k < 6; ++k) last[6 * nlocal + k] = buf[k];
  return 6;
}

int FixDustLastForce::pack_forward_comm(int n, int *list, double *buf, int, int *)
{
  int m = 0;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 6; ++k) buf[m++] = last[6 * list[i] + k];
  return m;
}

void FixDustLastForce::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; ++i)
    for (int k = 0; k < 6; ++k) last[6 * i + k] = buf[m++];
}
