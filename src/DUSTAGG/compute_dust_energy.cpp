// SPDX-License-Identifier: GPL-2.0-only
// Copyright (c) 2026 the DUSTAGG developers (LICENSE)
/* ----------------------------------------------------------------------
   DUSTAGG: compute dust/energy (see compute_dust_energy.h)
------------------------------------------------------------------------- */

#include "compute_dust_energy.h"

#include "atom.h"
#include "dust_lammps.h"
#include "error.h"
#include "fix_dust_book.h"
#include "fix_wall_dust.h"
#include "force.h"
#include "modify.h"
#include "pair_dust_jkr.h"
#include "update.h"

using namespace LAMMPS_NS;

static constexpr int NVEC = 14;
static constexpr int TOTAL = 5;    // index of the total (element 6); the scalar

ComputeDustEnergy::ComputeDustEnergy(LAMMPS *lmp, int narg, char **arg) : Compute(lmp, narg, arg), pair(nullptr), disc_groups(0)
{
  if (narg != 3) error->all(FLERR, "Illegal compute dust/energy command: takes no arguments");
  if (igroup != 0) error->all(FLERR, "Compute dust/energy must use group all (the closure is global)");
  scalar_flag = vector_flag = 1;
  size_vector = NVEC;
  extscalar = extvector = 1;
  peflag = 1;    // asks the integrator to tally pair energy on the steps it is invoked
  timeflag = 1;
  vector = new double[NVEC];
}

ComputeDustEnergy::~ComputeDustEnergy()
{
  delete[] vector;
}

void ComputeDustEnergy::init()
{
  pair = dynamic_cast<PairDustJKR *>(force->pair_match("^dust/jkr", 0));
  if (!pair) error->all(FLERR, "Compute dust/energy requires pair_style dust/jkr");
  walls.clear();
  for (auto *f : modify->get_fix_by_style("^wall/dust")) walls.push_back(dynamic_cast<FixWallDust *>(f));
  // moment of inertia I = c m r^2: c = 2/5 (solid sphere) unless the atom is integrated by fix nve/sphere disc
  // (c = 1/2, 2d), as that fix integrates it
  disc_groups = 0;
  for (auto *f : modify->get_fix_by_style("^nve/sphere"))
    if (DustAgg::nve_sphere_inertia(f) == 0.5) disc_groups |= f->groupbit;
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag)
    error->all(FLERR, "Compute dust/energy requires atom_style sphere");
}

double ComputeDustEnergy::compute_scalar()
{
  compute_vector();
  invoked_scalar = update->ntimestep;
  scalar = vector[TOTAL];    // element 6, the total (not the last element)
  return scalar;
}

void ComputeDustEnergy::compute_vector()
{
  invoked_vector = update->ntimestep;
  if (update->eflag_global != invoked_vector)
    error->all(FLERR, "Energy was not tallied on needed timestep for compute dust/energy");

  double **v = atom->v, **omega = atom->omega;
  double *rmass = atom->rmass, *radius = atom->radius;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  double **f = atom->f, **torque = atom->torque;
  double one[2] = {0.0, 0.0};
  double atoms = 0.0;    // sum (|F|^2/m + |T|^2/I), the atoms' part of H~ - E (element 14)
  for (int i = 0; i < nlocal; ++i) {
    one[0] += 0.5 * rmass[i] * (v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]);
    const double inertia = ((mask[i] & disc_groups) ? 0.5 : 0.4) * rmass[i] * radius[i] * radius[i];
    one[1] += 0.5 * inertia * (omega[i][0] * omega[i][0] + omega[i][1] * omega[i][1] + omega[i][2] * omega[i][2]);
    atoms += (f[i][0] * f[i][0] + f[i][1] * f[i][1] + f[i][2] * f[i][2]) / rmass[i] +
        (torque[i][0] * torque[i][0] + torque[i][1] * torque[i][1] + torque[i][2] * torque[i][2]) / inertia;
  }
  one[0] += one[1];
  const double *et = pair->tangential_energy();
  double sendbuf[5] = {one[0], pair->eng_vdwl - et[0] - et[1] - et[2], et[0], et[1], et[2]};
  for (auto *w : walls) {
    w->sync_output();
    for (int k = 0; k < 4; ++k) sendbuf[1 + k] += w->energy[k];
  }
  // H~ - E, the modified energy's live part (the book follows H~): the contacts' curvature terms from the pair,
  // minus (h^2/24) sum (|F|^2/m + |T|^2/I) of the atoms (full-step E; pair_dust_jkr_shadow.cpp)
  const double h = update->dt;
  double send[6], recv[6];
  for (int k = 0; k < 5; ++k) send[k] = sendbuf[k];
  // (without shadow bookings, the Kokkos styles and 'shadow no', the book is the step's works for the tangential
  // channels: element 14 stays 0)
  send[5] = 0.0;
  if (pair->shadow_bookings()) {
    // (the contacts created on the last step book their Phi on the next one: their estimate stands in for it)
    send[5] = pair->live_shadow() - pair->shadow_pending -
        h * h / 24.0 * force->ftm2v * force->ftm2v * force->mvv2e * atoms;
    for (auto *w : walls) send[5] += w->live_shadow() - w->shadow_pending;
  }
  MPI_Allreduce(send, recv, 6, MPI_DOUBLE, MPI_SUM, world);
  double book[PairDustJKR::NBOOK];
  pair->fix_book->totals(book);
  // the first six entries keep their meaning as channels are added
  vector[0] = recv[0] * force->mvv2e;
  vector[1] = recv[1];
  vector[2] = book[PairDustJKR::BOOK_BREAK];
  vector[3] = book[PairDustJKR::BOOK_CREATE];
  vector[4] = book[PairDustJKR::BOOK_DAMP];
  vector[6] = recv[2];
  vector[7] = recv[3];
  vector[8] = recv[4];
  vector[9] = book[PairDustJKR::BOOK_ROLL];
  vector[10] = book[PairDustJKR::BOOK_SLIDE];
  vector[11] = book[PairDustJKR::BOOK_TWIST];
  vector[12] = book[PairDustJKR::BOOK_WALL_WORK];
  vector[13] = recv[5];
  double total = 0.0;
  for (int k = 0; k < NVEC; ++k)
    if (k != TOTAL) total += vector[k];
  vector[TOTAL] = total;
}
