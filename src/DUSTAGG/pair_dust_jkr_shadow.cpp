// SPDX-License-Identifier: GPL-2.0-only
// Copyright (c) 2026 the DUSTAGG developers (LICENSE)
/* ----------------------------------------------------------------------
   DUSTAGG: pair dust/jkr -- the live contacts' share of the modified energy in their tangential springs
   (dust_core_shadow.h), the counterpart of the shadow bookings in the energy total of compute dust/energy
------------------------------------------------------------------------- */

#include "pair_dust_jkr.h"

#include "atom.h"
#include "comm.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "neigh_list.h"

#include "dust_contact_core.h"
#include "dust_lammps.h"

using namespace LAMMPS_NS;
using namespace DustAgg;

/* The book follows the modified energy H~ (the shadow bookings of the tangential channels, the located normal
   events), so the energy that closes is H~, not E: H~ - E = (h^2/12) sum_c U_c''(v, v) - (h^2/24) sum_atoms
   (|F|^2/m + |T|^2/I) to O(h^4) (E with full-step velocities; Hairer, Lubich & Wanner 2006, ch. IX), O(dt^2) and
   live while the contacts are.  This is the contacts' part at the state the step ended in (full-step velocities,
   centre distances, lab pointers), the normal springs and, with a tangential channel, the pointer and twist
   springs (the normal ones as a break would book them, live_normal_shadow: the smooth term with the stiffness of
   the events' 1-D model, in tension the path back past the fold; the pointer springs by a three-point difference
   along the velocities); compute dust/energy adds the atoms' part. */
double PairDustJKR::live_shadow()
{
  if (!list || !fix_history) return 0.0;    // (the same on all ranks)
  // the ghost atoms still hold the half-step velocities of the step's communication: send the full-step ones (the
  // positions sent again are the same); collective, so before any test of this rank's data
  comm->forward_comm();
  if (!fix_history->firstvalue) return 0.0;
  double sum = 0.0;
  Registry::with_normal_law(normal_law, [&](auto n) {
    Registry::with_rolling_law(rolling_law, [&](auto r) {
      dispatch_channel_bits(channels, [&](auto ch) {
        sum = this->live_shadow_of<decltype(n), decltype(r), decltype(ch)::value>();
      });
    });
  });
  return sum;
}

template <class Normal, class Rolling, int CH> double PairDustJKR::live_shadow_of()
{
  constexpr bool POINTERS = (CH & (CH_ROLL | CH_SLIDE)) != 0;
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  double *radius = atom->radius, *rmass = atom->rmass;
  int *type = atom->type;
  tagint *tag = atom->tag;
  const int nlocal = atom->nlocal, ntp1 = atom->ntypes + 1;
  const bool newton = force->newton_pair != 0;
  if (POINTERS) update_rotations();
  PairContactInput in;
  in.dt = dt;
  double sum = 0.0;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    const double *allhistory = fix_history->firstvalue[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const double *h = &allhistory[size_history * jj];
      if (!flag_is_contact(h[0])) continue;
      const int j = jlist[jj] & NEIGHMASK;
      const int ij = type[i] * ntp1 + type[j];
      const ContactScales sc = Normal::scales(reduced_radius(radius[i], radius[j]), pair_material[ij]);
      in.s = (tag[i] < tag[j]) ? 1.0 : -1.0;
      const int a = (in.s > 0.0) ? i : j, b = (in.s > 0.0) ? j : i;
      for (int k = 0; k < 3; ++k) {
        in.dx[k] = x[i][k] - x[j][k];
        in.vij[k] = v[i][k] - v[j][k];
      }
      in.ra = radius[a];
      in.rb = radius[b];
      const double r = sqrt(dot3(in.dx, in.dx));
      const NormalState ns = Normal::evaluate(in.ra + in.rb - r, sc);
      const double vn = dot3(in.vij, in.dx) / r;
      // the normal spring along the line (as a break would book it) and the curvature of the line itself (k = 0)
      double term = live_normal_shadow<Normal>(in.ra + in.rb - r, vn, ns, sc, 1.0 / rmass[i] + 1.0 / rmass[j], dt) +
          shadow_normal_curvature(dt, 0.0, ns.force, r, vn, dot3(in.vij, in.vij));
      if (CH) {
        const TangentialParams tp = tangential(type[i], type[j], sc);
        const double s = in.s;
        double n1[3] = {0.0, 0.0, 0.0}, n2[3] = {0.0, 0.0, 0.0}, U0 = 0.0;
        if (POINTERS) {
          load_pointers(&h[off_ptr], s, &rotation[9 * a], &rotation[9 * b], n1, n2);
          const double nab[3] = {s * in.dx[0] / r, s * in.dx[1] / r, s * in.dx[2] / r};
          TangentialOut o;
          tangential_zero(o);
          pointer_forces<CH, Rolling>(n1, n2, nab, in.ra, in.rb, sc.R, 1.0 / r, tp, o);
          U0 = o.U_r + o.U_s;
        }
        term += shadow_spring_curvature<CH, Rolling>(in, sc.R, tp, in.dx, in.vij, n1, n2, omega[a], omega[b], U0);
      }
      sum += ((newton || j < nlocal) ? 1.0 : 0.5) * term;
    }
  }
  return sum;
}
