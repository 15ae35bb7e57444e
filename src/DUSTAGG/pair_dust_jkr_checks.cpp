// SPDX-License-Identifier: GPL-2.0-only
// Copyright (c) 2026 the DUSTAGG developers (LICENSE)
/* ----------------------------------------------------------------------
   DUSTAGG: pair_style dust/jkr -- run checks (docs/pair_dust_jkr.rst, "Checks"), all outside the contact loop:
     time step      at init and on every timestep change: dt against the shortest contact period of the
                    materials and radii present (and of the walls, from fix wall/dust); rule T/50, limit T/5
     placement      at the setup of a run: overlaps of the neighbor pairs
     cutoff         after each re-neighboring: no owned atom larger than the radius its type's cutoff assumed
     finite state   on energy steps (every step with 'nancheck every'): x, v, omega, quaternion, f, torque
------------------------------------------------------------------------- */

#include "pair_dust_jkr.h"

#include "atom.h"
#include "comm.h"
#include "dust_lammps.h"
#include "error.h"
#include "fix_dust_orient.h"
#include "force.h"
#include "modify.h"
#include "neigh_list.h"
#include "update.h"
#include "utils.h"

#include <cmath>
#include <string>
#include <vector>

using namespace LAMMPS_NS;
using namespace DustAgg;

namespace {
const char *const MODE_NAME[4] = {"normal", "rolling", "sliding", "twisting"};

// the shortest period of the enabled channels (the normal one always); mode = index into MODE_NAME
double shortest(const ContactPeriods &T, int channels, int &mode)
{
  double t = T.normal;
  mode = 0;
  if ((channels & CH_ROLL) && T.rolling < t) t = T.rolling, mode = 1;
  if ((channels & CH_SLIDE) && T.sliding < t) t = T.sliding, mode = 2;
  if ((channels & CH_TWIST) && T.twisting < t) t = T.twisting, mode = 3;
  return t;
}

// the largest 'val' over the ranks; tags and extra values are those of the rank that holds it
void worst_over_ranks(MPI_Comm world, int me, double &val, tagint *tags, int ntags, double *extra, int nextra)
{
  struct {
    double v;
    int rank;
  } in{val, me}, out;
  MPI_Allreduce(&in, &out, 1, MPI_DOUBLE_INT, MPI_MAXLOC, world);
  MPI_Bcast(tags, ntags, MPI_LMP_TAGINT, out.rank, world);
  if (nextra) MPI_Bcast(extra, nextra, MPI_DOUBLE, out.rank, world);
  val = out.v;
}
}    // namespace

/* ----------------------------------------------------------------------
   contact periods of a pair of atoms of types itype, jtype with radii r, masses m and inertia factors c
------------------------------------------------------------------------- */

template <class Normal>
ContactPeriods PairDustJKR::periods(int itype, int jtype, double ri, double mi, double ci, double rj, double mj,
                                    double cj)
{
  const double R = reduced_radius(ri, rj);
  const ContactScales sc = Normal::scales(R, cmat(itype, jtype));
  const TangentialParams tp = tangential(itype, jtype, sc);
  const double inv_m = 1.0 / mi + 1.0 / mj;
  const double inv_I = 1.0 / (ci * mi * ri * ri) + 1.0 / (cj * mj * rj * rj);
  const double inv_rI = 1.0 / (ci * mi) + 1.0 / (cj * mj);
  return contact_periods(Normal::stiffness_eq(sc), tp, R, inv_m, inv_I, inv_rI);
}

/* ----------------------------------------------------------------------
   time step at init: per type, the atom with the shortest period of a contact with an equal atom; then every pair
   of types present, with the mixed materials and the reduced radius and masses (docs: "Time step")
------------------------------------------------------------------------- */

void PairDustJKR::scan_periods()
{
  const int nt = atom->ntypes;
  period_min = INFINITY;
  period_what.clear();
  double *radius = atom->radius, *rmass = atom->rmass;
  int *type = atom->type, *mask = atom->mask;
  const int nlocal = atom->nlocal;
  // moment of inertia factor: 1/2 for the atoms of a fix nve/sphere disc (2d), else 2/5
  int disc_groups = 0;
  for (auto *f : modify->get_fix_by_style("^nve/sphere"))
    if (nve_sphere_inertia(f) == 0.5) disc_groups |= f->groupbit;

  // per type: {T, r, m, c} of the atom with the shortest self period on this rank
  std::vector<double> mine(4 * (nt + 1), 0.0);
  for (int t = 0; t <= nt; ++t) mine[4 * t] = INFINITY;
  double last_r = -1.0, last_m = -1.0, last_c = -1.0, last_T = 0.0;
  int last_t = -1, mode;
  for (int i = 0; i < nlocal; ++i) {
    const int t = type[i];
    const double c = (mask[i] & disc_groups) ? 0.5 : 0.4;
    double T = last_T;
    if (t != last_t || radius[i] != last_r || rmass[i] != last_m || c != last_c) {
      const ContactPeriods P = Registry::with_normal_law(normal_law, [&](auto n) {
        return periods<decltype(n)>(t, t, radius[i], rmass[i], c, radius[i], rmass[i], c);
      });
      T = shortest(P, channels, mode);
      last_t = t, last_r = radius[i], last_m = rmass[i], last_c = c, last_T = T;
    }
    if (T < mine[4 * t]) {
      mine[4 * t] = T;
      mine[4 * t + 1] = radius[i];
      mine[4 * t + 2] = rmass[i];
      mine[4 * t + 3] = c;
    }
  }
  std::vector<double> all(mine.size() * comm->nprocs);
  MPI_Allgather(mine.data(), (int) mine.size(), MPI_DOUBLE, all.data(), (int) mine.size(), MPI_DOUBLE, world);
  for (int t = 1; t <= nt; ++t) {
    double best = INFINITY;
    rep_radius[t] = rep_mass[t] = 0.0;
    rep_inertia[t] = 0.4;
    for (int p = 0; p < comm->nprocs; ++p) {
      const double *e = &all[mine.size() * p + 4 * t];
      if (e[0] < best) {
        best = e[0];
        rep_radius[t] = e[1];
        rep_mass[t] = e[2];
        rep_inertia[t] = e[3];
      }
    }
  }

  // every pair of types present
  for (int i = 1; i <= nt; ++i)
    for (int j = i; j <= nt; ++j) {
      if (!(rep_mass[i] > 0.0) || !(rep_mass[j] > 0.0)) continue;
      const ContactPeriods P = Registry::with_normal_law(normal_law, [&](auto n) {
        return periods<decltype(n)>(i, j, rep_radius[i], rep_mass[i], rep_inertia[i], rep_radius[j], rep_mass[j],
                                    rep_inertia[j]);
      });
      const double T = shortest(P, channels, mode);
      if (T < period_min) {
        period_min = T;
        period_what = fmt::format("{} mode of a contact of types {} and {}, radii {:.4g} and {:.4g}", MODE_NAME[mode],
                                  i, j, rep_radius[i], rep_radius[j]);
      }
    }
  if (std::isfinite(period_min)) check_timestep(period_min, period_what);
  report_scales();
}

/* ----------------------------------------------------------------------
   dt against a contact period T: report the advice once per (dt, shortest T), warn above T/50, stop above T/5
------------------------------------------------------------------------- */

void PairDustJKR::check_timestep(double T, const std::string &what)
{
  if (!(T <= period_min)) return;    // a longer period than one already checked adds nothing
  period_min = T;
  period_what = what;
  const double dtnow = update->dt;
  const double rule = T / DT_RULE, hard = T / DT_HARD;
  // relative margin: a dt computed as T/50 in an input deck may differ from ours in the last digits
  constexpr double margin = 1.0 + 1.0e-6;
  const int category = (dtnow > hard * margin) ? 2 : (dtnow > rule * margin ? 1 : 0);
  // report once per (dt, T); a timestep change during a run (fix dt/reset) only when the category changes
  const bool repeat = (T == period_reported) &&
      (dtnow == dt_reported || (update->whichflag != 0 && category == category_reported));
  if (!repeat && comm->me == 0)
    utils::logmesg(lmp,
                   "DUSTAGG: shortest contact period T = {:.6g} ({}); recommended timestep <= T/{:g} = {:.4g}, "
                   "limit T/{:g} = {:.4g}; timestep now {:.4g} = T/{:.4g}\n",
                   T, what, DT_RULE, rule, DT_HARD, hard, dtnow, T / dtnow);
  dt_reported = dtnow;
  period_reported = T;
  category_reported = category;
  if (dtcheck == DTCHECK_OFF) return;
  // 'run 0' and minimize take no time step: report, and let the next run's init stop it
  const bool steps = (update->whichflag == 1 && update->nsteps > 0) || update->whichflag == 0;
  if (category == 2) {
    if (dtcheck == DTCHECK_ERROR && steps)
      error->all(FLERR,
                 "Pair dust/jkr: timestep {:.6g} is above the limit T/{:g} = {:.6g} of the shortest contact period "
                 "T = {:.6g} ({}): contacts are not resolved and the energy closure fails. Use timestep <= "
                 "{:.4g} (T/{:g}), or 'pair_style dust/jkr ... dtcheck warn' to run anyway",
                 dtnow, DT_HARD, hard, T, what, rule, DT_RULE);
    if (!repeat && comm->me == 0)
      error->warning(FLERR,
                     "Pair dust/jkr: timestep {:.6g} is above the limit T/{:g} = {:.6g} of the shortest contact "
                     "period T = {:.6g} ({}); {}",
                     dtnow, DT_HARD, hard, T, what,
                     steps ? "running anyway (dtcheck warn)" : "a run of 0 steps or a minimization uses no time step");
  } else if (category == 1 && !repeat && comm->me == 0) {
    error->warning(FLERR,
                   "Pair dust/jkr: timestep {:.6g} is above the recommended T/{:g} = {:.4g} of the shortest contact "
                   "period T = {:.6g} ({}); the energy closure degrades as dt^2",
                   dtnow, DT_RULE, rule, T, what);
  }
}

/* ----------------------------------------------------------------------
   overlaps of the neighbor pairs, at the setup of a run and (setup = false) on the steps of the non-finite check:
   delta >= the smaller radius (or coincident centres) stops the run; at setup, delta > OVERLAP_WARN delta0 warns
------------------------------------------------------------------------- */

void PairDustJKR::check_overlaps(bool setup)
{
  double **x = atom->x;
  double *radius = atom->radius;
  int *type = atom->type;
  tagint *tag = atom->tag;
  double worst = -INFINITY, worst_d = 0.0, worst_w = 0.0;    // delta/r_small, its distance; delta/delta0
  tagint tw[2] = {0, 0}, tw2[2] = {0, 0};
  double nwarn = 0.0;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
      const double rsq = dx * dx + dy * dy + dz * dz, radsum = radius[i] + radius[j];
      if (rsq >= radsum * radsum) continue;
      const double d = sqrt(rsq), delta = radsum - d;
      const double ratio = overlap_over_smaller(d, radius[i], radius[j]);    // (the kk style's measure)
      if (ratio > worst) {
        worst = ratio;
        worst_d = d;
        tw[0] = tag[i];
        tw[1] = tag[j];
      }
      if (!setup) continue;
      const ContactMaterial &cm = cmat(type[i], type[j]);
      const double R = reduced_radius(radius[i], radius[j]);
      const double d0 = Registry::with_normal_law(normal_law, [&](auto n) { return decltype(n)::scales(R, cm).delta0; });
      if (delta > OVERLAP_WARN * d0) {
        nwarn += 1.0;
        if (delta / d0 > worst_w) {
          worst_w = delta / d0;
          tw2[0] = tag[i];
          tw2[1] = tag[j];
        }
      }
    }
  }
  overlap_error(setup, worst, worst_d, tw);
  if (!setup) return;
  double nall = 0.0;
  MPI_Allreduce(&nwarn, &nall, 1, MPI_DOUBLE, MPI_SUM, world);
  if (nall > 0.0) {
    worst_over_ranks(world, comm->me, worst_w, tw2, 2, nullptr, 0);
    if (comm->me == 0)
      error->warning(FLERR,
                     "Pair dust/jkr: {} pair(s) overlap by more than {:g} delta0 at the setup of the run (largest: "
                     "atoms {} and {}, {:.4g} delta0), beyond the range of the contact model; check the initial "
                     "placement",
                     (bigint) nall, OVERLAP_WARN, tw2[0], tw2[1], worst_w);
  }
}

/* ----------------------------------------------------------------------
   the error of the overlap check (collective): this rank's largest delta/r_small of a neighbor pair 'worst', the
   centres' distance of that pair and its tags (pair dust/jkr's loop, or the device reduction of pair dust/jkr/kk)
------------------------------------------------------------------------- */

void PairDustJKR::overlap_error(bool setup, double worst, double worst_d, tagint *tw)
{
  worst_over_ranks(world, comm->me, worst, tw, 2, &worst_d, 1);
  if (worst_d == 0.0 && worst > 0.0)
    error->all(FLERR, "Pair dust/jkr: atoms {} and {} are at the same position (created twice?)", tw[0], tw[1]);
  if (worst >= 1.0)
    error->all(FLERR,
               "Pair dust/jkr: atoms {} and {} overlap by {:.4g} times the smaller radius {} (centres {:.4g} "
               "apart): the contact model needs overlaps far below the radius; {}",
               tw[0], tw[1], worst, setup ? std::string("at the setup of the run") : fmt::format("at step {}", update->ntimestep),
               worst_d,
               setup ? "check the initial placement (atoms created on top of each other?)"
                     : "the impact is too fast for the model, or the time step too large");
}

/* ----------------------------------------------------------------------
   after re-neighboring: an owned atom larger than the radius its type's cutoff assumed could pass through others
   (atoms inserted or grown during a run).  error->one: no communication on these steps
------------------------------------------------------------------------- */

void PairDustJKR::check_radii_vs_cutoff()
{
  double *radius = atom->radius;
  int *type = atom->type;
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; ++i) {
    const int t = type[i];
    if (radius_beyond_cutoff(radius[i], maxrad_cut[t]))
      error->one(FLERR,
                 "Pair dust/jkr: atom {} of type {} has radius {:.6g}, larger than the {:.6g} that the neighbor "
                 "cutoff of type {} was computed for at the start of the run{} (atoms inserted or grown during a "
                 "run?): its contacts would be missed. Give 'pair_style dust/jkr ... maxradius {} R' with R >= "
                 "{:.6g}",
                 atom->tag[i], t, radius[i], maxrad_cut[t], t, maxrad_cut[t] > 0.0 ? "" : " (no atoms of the type)",
                 t, radius[i]);
  }
}

/* ----------------------------------------------------------------------
   non-finite state: NaN or inf in x, v, omega, quaternion (owned atoms), f, torque (owned and ghost entries of
   this step's pair forces).  Names up to 4 atoms per rank and the step
------------------------------------------------------------------------- */

void PairDustJKR::check_finite()
{
  constexpr int KEEP = 4;
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  const int nforce = force->newton_pair ? nall : nlocal;
  double **x = atom->x, **v = atom->v, **f = atom->f;
  double **omega = atom->omega_flag ? atom->omega : nullptr;
  double **torque = atom->torque_flag ? atom->torque : nullptr;
  double **quat = nullptr;
  if (fix_orient) {
    fix_orient->sync_host();
    quat = fix_orient->quat;
  }
  auto bad3 = [](const double *a) { return !(std::isfinite(a[0]) && std::isfinite(a[1]) && std::isfinite(a[2])); };
  tagint found[2 * KEEP];    // tag, bit mask of the bad quantities
  int nfound = 0;
  double count = 0.0;
  for (int i = 0; i < nforce; ++i) {
    int bits = 0;
    if (i < nlocal) {
      if (bad3(x[i])) bits |= 1;
      if (bad3(v[i])) bits |= 2;
      if (omega && bad3(omega[i])) bits |= 4;
      if (quat && (bad3(quat[i]) || !std::isfinite(quat[i][3]))) bits |= 8;
    }
    if (bad3(f[i])) bits |= 16;
    if (torque && bad3(torque[i])) bits |= 32;
    if (!bits) continue;
    count += 1.0;
    if (nfound < KEEP) {
      found[2 * nfound] = atom->tag[i];
      found[2 * nfound + 1] = bits;
      ++nfound;
    }
  }
  double total = 0.0;
  MPI_Allreduce(&count, &total, 1, MPI_DOUBLE, MPI_SUM, world);
  if (total == 0.0) return;
  for (int k = nfound; k < KEEP; ++k) found[2 * k] = found[2 * k + 1] = 0;
  std::vector<tagint> all(2 * KEEP * comm->nprocs);
  MPI_Allgather(found, 2 * KEEP, MPI_LMP_TAGINT, all.data(), 2 * KEEP, MPI_LMP_TAGINT, world);
  static const char *const names[6] = {"position", "velocity", "angular velocity", "quaternion", "force", "torque"};
  std::string atoms;
  int listed = 0;
  for (size_t k = 0; k < all.size() && listed < 8; k += 2) {
    if (all[k + 1] == 0) continue;
    std::string q;
    for (int b = 0; b < 6; ++b)
      if (all[k + 1] & (1 << b)) q += (q.empty() ? "" : ", ") + std::string(names[b]);
    atoms += fmt::format("{}atom {} ({})", listed ? "; " : "", all[k], q);
    ++listed;
  }
  error->all(FLERR,
             "Pair dust/jkr: non-finite state at step {}: {}{} (a force entry can be a ghost copy). Check the "
             "time step, the initial state and the inputs; 'pair_style dust/jkr ... nancheck every' finds the "
             "first step",
             update->ntimestep, atoms,
             total > listed ? fmt::format(", {} atom entries in all", (bigint) total) : std::string());
}

/* ----------------------------------------------------------------------
   a contact that broke with a negative booked energy (the break's whole entry, break_total_entry in the core: U_N
   at the last state minus the last half-kick work and both half-kicks of the located break force): the step jumped
   across the adhesive range (delta_c, delta0) of the contact, so the book of that event holds the step's
   integration error, not the hysteresis loss.  Stops the run with the state reached (docs: "Checks")
------------------------------------------------------------------------- */

void PairDustJKR::unresolved_break(const PairContactInput &in, const ContactScales &sc, double booked, tagint ta,
                                   tagint tb)
{
  const double d = sqrt(dot3(in.dx, in.dx));
  const double p[3] = {in.dx[0] - in.dt * in.vij[0], in.dx[1] - in.dt * in.vij[1], in.dx[2] - in.dt * in.vij[2]};
  const double dlast = sqrt(dot3(p, p));
  const double u = fabs(dot3(in.vij, in.dx)) / d;    // separation speed along the normal
  const double radsum = in.ra + in.rb;
  const double dc = sc.delta_c;    // JKR only
  error->one(FLERR,
             "Pair dust/jkr: the contact of atoms {} and {} broke at step {} with a negative booked energy ({:.4g} "
             "= {:.3g} F_c delta_c): its last step took the compression from {:.3g} to {:.3g} delta_c (dt u = "
             "{:.3g} delta_c at separation speed {:.4g}), so the time step does not resolve the adhesive range at "
             "this speed, and the book holds the integration error of the collision instead of the adhesion "
             "loss. Use timestep <= {:.3g} (delta_c/(2u)); at such speeds the overlap may also leave the range "
             "of the model (delta << r)",
             ta, tb, update->ntimestep, booked, booked / (sc.Fc * dc), (radsum - dlast) / dc, (radsum - d) / dc,
             in.dt * u / dc, u, 0.5 * dc / u);
}
