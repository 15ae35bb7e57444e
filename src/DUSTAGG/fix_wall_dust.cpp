// SPDX-License-Identifier: GPL-2.0-only
// Copyright (c) 2026 the DUSTAGG developers (LICENSE)
/* ----------------------------------------------------------------------
   DUSTAGG: fix wall/dust (see fix_wall_dust.h and docs/fix_wall_dust.rst)

   Runs in post_force, after pair dust/jkr, with the same normal law, damping law, channels and materials; every
   formula comes from dust_contact_core.h (its wall forms; docs/Howto_dust.rst, Walls).  Per atom and wall the history holds, in this
   order: flag | event force | damping block (delta_last, ddelta_last, Fd_last, F_last) | body-frame pointer n1 (rolling or
   sliding) | anchor relative to the wall point (sliding) | twist angle.
------------------------------------------------------------------------- */

#include "fix_wall_dust.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "dust_lammps.h"
#include "fix_dust_book.h"
#include "fix_dust_last_force.h"
#include "fix_dust_orient.h"
#include "force.h"
#include "input.h"
#include "memory.h"
#include "pair_dust_jkr.h"
#include "update.h"
#include "utils.h"
#include "variable.h"

#include <cmath>
#include <cstring>
#include <map>

using namespace LAMMPS_NS;
using namespace FixConst;
using namespace DustAgg;

static constexpr int NCOL = 7;    // output columns per wall: force on the wall (3), contacts, wall point (3)

FixWallDust::FixWallDust(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), nwall(0), hw(1), whist(nullptr), pair(nullptr), fix_orient(nullptr), fix_book(nullptr)
{
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "Fix wall/dust requires atom_style sphere (radius, mass, omega, torque)");
  twist_stiffness = twist_stiffness_given = -1;    // default: the pair style's convention
  events_mode = events_given = -1;                 // default: the pair style's event scheme
  for (double &e : energy) e = 0.0;

  auto num = [&](int k) { return utils::numeric(FLERR, arg[k], false, lmp); };
  int iarg = 3;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key == "wall") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix wall/dust wall", error);
      Wall w{};
      w.moving = 0;
      w.glue = 0;
      w.has_material = false;
      w.rolling_mod = w.sliding_mod = w.twisting_mod = w.crit_sliding_mod = 1.0;
      for (int k = 0; k < 3; ++k) w.ivar[k] = -1;
      const std::string kind = arg[iarg + 1];
      static const std::map<std::string, int> axis = {{"xlo", 0}, {"xhi", 0}, {"ylo", 1},
                                                      {"yhi", 1}, {"zlo", 2}, {"zhi", 2}};
      if (axis.count(kind)) {
        if (iarg + 3 > narg) utils::missing_cmd_args(FLERR, "fix wall/dust wall " + kind, error);
        const int d = axis.at(kind);
        const double pos = num(iarg + 2);
        if (domain->periodicity[d])
          error->all(FLERR, "Fix wall/dust wall {} needs a non-periodic boundary in that direction", kind);
        if (pos < domain->boxlo[d] || pos > domain->boxhi[d])
          error->all(FLERR, "Fix wall/dust wall {} at {} is outside the simulation box [{}, {}]", kind, pos,
                     domain->boxlo[d], domain->boxhi[d]);
        for (int k = 0; k < 3; ++k) {
          w.point0[k] = 0.5 * (domain->boxlo[k] + domain->boxhi[k]);
          w.normal[k] = 0.0;
        }
        w.point0[d] = pos;
        w.normal[d] = (kind.substr(1) == "lo") ? 1.0 : -1.0;
        iarg += 3;
      } else if (kind == "plane") {
        if (iarg + 8 > narg) utils::missing_cmd_args(FLERR, "fix wall/dust wall plane", error);
        for (int k = 0; k < 3; ++k) {
          w.point0[k] = num(iarg + 2 + k);
          w.normal[k] = num(iarg + 5 + k);
        }
        const double n = sqrt(dot3(w.normal, w.normal));
        if (!(n > 0.0)) error->all(FLERR, "Fix wall/dust wall plane: the normal must not be zero");
        for (int k = 0; k < 3; ++k) w.normal[k] /= n;
        for (int k = 0; k < 3; ++k)
          if (w.point0[k] < domain->boxlo[k] || w.point0[k] > domain->boxhi[k])
            error->all(FLERR, "Fix wall/dust wall plane: its point ({}, {}, {}) is outside the simulation box",
                       w.point0[0], w.point0[1], w.point0[2]);
        iarg += 8;
      } else {
        error->all(FLERR, "Fix wall/dust wall '{}' unknown: use xlo, xhi, ylo, yhi, zlo, zhi or plane", kind);
      }
      // per-wall options
      while (iarg < narg) {
        const std::string opt = arg[iarg];
        if (opt == "vel") {
          if (iarg + 4 > narg) utils::missing_cmd_args(FLERR, "fix wall/dust vel", error);
          if (w.moving) error->all(FLERR, "Fix wall/dust: a wall may have only one of 'vel' and 'displace'");
          for (int k = 0; k < 3; ++k) w.vel[k] = num(iarg + 1 + k);
          w.moving = 1;
          iarg += 4;
        } else if (opt == "displace") {
          if (iarg + 4 > narg) utils::missing_cmd_args(FLERR, "fix wall/dust displace", error);
          if (w.moving) error->all(FLERR, "Fix wall/dust: a wall may have only one of 'vel' and 'displace'");
          for (int k = 0; k < 3; ++k) {
            std::string v = arg[iarg + 1 + k];
            if (v != "NULL" && !utils::strmatch(v, "^v_"))
              error->all(FLERR, "Fix wall/dust displace: '{}' must be v_name (equal-style variable) or NULL", v);
            w.var[k] = (v == "NULL") ? "" : v.substr(2);
          }
          w.moving = 2;
          iarg += 4;
        } else if (opt == "glue") {
          if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix wall/dust glue", error);
          w.glue = utils::logical(FLERR, arg[iarg + 1], false, lmp);
          iarg += 2;
        } else if (opt == "material") {
          if (iarg + 3 > narg) utils::missing_cmd_args(FLERR, "fix wall/dust material", error);
          std::map<std::string, Material> mats = read_material_file(lmp, arg[iarg + 1], "Fix wall/dust");
          if (!mats.count(arg[iarg + 2]))
            error->all(FLERR, "Fix wall/dust: material {} not found in {}", arg[iarg + 2], arg[iarg + 1]);
          w.material = mats[arg[iarg + 2]];
          if (!convert_material_from_si(update->unit_style, w.material))
            error->all(FLERR, "Fix wall/dust does not support units {}: use si, cgs, micro or nano",
                       update->unit_style);
          w.has_material = true;
          iarg += 3;
        } else if (opt == "rolling_modifier" || opt == "sliding_modifier" || opt == "twisting_modifier" ||
                   opt == "crit_sliding_modifier") {
          if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix wall/dust " + opt, error);
          const double v = num(iarg + 1);
          if (!(v > 0.0)) error->all(FLERR, "Fix wall/dust {} must be > 0", opt);
          if (opt == "rolling_modifier") w.rolling_mod = v;
          else if (opt == "sliding_modifier") w.sliding_mod = v;
          else if (opt == "twisting_modifier") w.twisting_mod = v;
          else w.crit_sliding_mod = v;
          iarg += 2;
        } else {
          break;
        }
      }
      for (int k = 0; k < 3; ++k) w.disp[k] = w.disp_ref[k] = w.disp_prev[k] = w.force[k] = w.force_rank_prev[k] = 0.0;
      if (w.moving != 1)
        for (double &v : w.vel) v = 0.0;
      w.ncontact = 0;
      walls.push_back(w);
    } else if (key == "twisting_stiffness") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix wall/dust twisting_stiffness", error);
      const std::string v = arg[iarg + 1];
      if (v == "series") twist_stiffness_given = TWIST_SERIES;
      else if (v == "mindlin") twist_stiffness_given = TWIST_MINDLIN;
      else error->all(FLERR, "Fix wall/dust twisting_stiffness '{}' unknown: use series or mindlin", v);
      iarg += 2;
    } else if (key == "events") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix wall/dust events", error);
      const std::string v = arg[iarg + 1];
      if (v == "located") events_given = PairDustJKR::EVENTS_LOCATED;
      else if (v == "step") events_given = PairDustJKR::EVENTS_STEP;
      else error->all(FLERR, "Fix wall/dust events '{}' unknown: use located or step", v);
      iarg += 2;
    } else {
      error->all(FLERR, "Fix wall/dust: unknown keyword '{}' (known: wall, twisting_stiffness, events)", key);
    }
  }
  nwall = (int) walls.size();
  if (nwall == 0) error->all(FLERR, "Fix wall/dust needs at least one 'wall'");

  array_flag = 1;
  size_array_rows = nwall;
  size_array_cols = NCOL;
  global_freq = 1;
  extarray = 0;    // mixed columns (forces, counts, positions): never normalized by the atom count
  restart_global = 1;
  restart_peratom = 1;
  create_attribute = 1;
  dynamic_group_allow = 0;
  step_ref = update->ntimestep;
  dt = update->dt;

  // the history layout follows the pair style's laws and channels; it is fixed at creation
  pair = dynamic_cast<PairDustJKR *>(force->pair_match("^dust/jkr", 0));
  if (!pair) error->all(FLERR, "Fix wall/dust requires pair_style dust/jkr to be defined first");
  layout();
  FixWallDust::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nlocal; ++i) set_arrays(i);
  forces_all.assign(4 * nwall, 0.0);
  maxexchange = nwall * hw;
}

FixWallDust::~FixWallDust()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(whist);
}

void FixWallDust::layout()
{
  const int ch = pair->channel_bits();
  int n = 1;
  n += Registry::normal_laws[pair->normal()].history;    // the event force (EVENT_SLOT; the registry checks it)
  off_damp = n;
  n += Registry::damping_laws[pair->damping()].history;
  off_ptr = n;
  if (ch & (PairDustJKR::CH_ROLL | PairDustJKR::CH_SLIDE)) n += 3;
  off_anchor = n;
  if (ch & PairDustJKR::CH_SLIDE) n += 3;
  off_twist = n;
  if (ch & PairDustJKR::CH_TWIST) n += 1;
  hw = n;
}

int FixWallDust::setmask()
{
  return POST_FORCE;
}

void FixWallDust::init()
{
  pair = dynamic_cast<PairDustJKR *>(force->pair_match("^dust/jkr", 0));
  if (!pair) error->all(FLERR, "Fix wall/dust requires pair_style dust/jkr");
  const int old_hw = hw;
  layout();
  if (hw != old_hw)
    error->all(FLERR, "Fix wall/dust: the pair style's damping or channels changed since the fix was defined; "
                      "define the fix again");
  // per-atom restart records of another layout (skipped in unpack_restart)
  int bad = 0, file_hw = 0;
  MPI_Allreduce(&restart_bad_records, &bad, 1, MPI_INT, MPI_SUM, world);
  MPI_Allreduce(&restart_file_hw, &file_hw, 1, MPI_INT, MPI_MAX, world);
  restart_bad_records = 0;
  if (bad && pair->restart_mismatch_policy() == PairDustJKR::RESTART_MISMATCH_DISCARD)
    error->warning(FLERR, "Fix wall/dust {}: dropped the restart file's wall history of {} atoms ({} doubles per "
                   "wall, the pair style now needs {})", id, bad, file_hw, hw);
  else if (bad)
    error->all(FLERR, "Fix wall/dust {}: the restart file's wall history has {} doubles per wall, the pair style's "
               "damping and channel keywords now need {}; give the pair_style keywords of the run that wrote it, "
               "or drop the wall contacts with 'pair_modify restart_mismatch discard'", id, file_hw, hw);
  fix_book = pair->fix_book;
  fix_orient = pair->orientation();
  // (the keyword is kept apart: a second init, e.g. 'run N; run N' or write_restart, must not read the pair's
  // convention as given)
  twist_stiffness = twist_stiffness_given;
  if (twist_stiffness < 0) twist_stiffness = pair->twisting_convention();
  else if (pair->channel_mode(PairDustJKR::CH_TWIST) == PairDustJKR::CHANNEL_OFF)
    error->all(FLERR, "Fix wall/dust: twisting_stiffness given while the pair style has 'twisting no'");
  events_mode = (events_given < 0) ? pair->events() : events_given;    // [events] default: the pair's scheme
  if (pair->channel_bits() && !fix_orient) error->all(FLERR, "Fix wall/dust with rolling, sliding or twisting needs fix dust/orient");
  dt = update->dt;
  for (auto &w : walls)
    if (w.moving == 2)
      for (int k = 0; k < 3; ++k) {
        if (w.var[k].empty()) {
          w.ivar[k] = -1;
          continue;
        }
        w.ivar[k] = input->variable->find(w.var[k].c_str());
        if (w.ivar[k] < 0) error->all(FLERR, "Fix wall/dust displace: variable {} does not exist", w.var[k]);
        if (!input->variable->equalstyle(w.ivar[k]))
          error->all(FLERR, "Fix wall/dust displace: variable {} is not equal-style", w.var[k]);
      }
  // per wall and type: mixed materials (the wall's own or the particle's), tangential mixing x wall modifiers
  const int nt = atom->ntypes;
  wall_type.assign((size_t) nwall * (nt + 1), WallType());
  for (int k = 0; k < nwall; ++k)
    for (int t = 1; t <= nt; ++t) {
      const Material &p = pair->material(t);
      const Material &m = walls[k].has_material ? walls[k].material : p;
      WallType &wt = wall_type[k * (nt + 1) + t];
      wt.cm = mix_materials(p.E, p.nu, p.gamma, p.t_vis, p.k_d, m.E, m.nu, m.gamma, m.t_vis, m.k_d);
      const bool inel_r = pair->channel_mode(PairDustJKR::CH_ROLL) == PairDustJKR::CHANNEL_INELASTIC;
      const bool inel_s = pair->channel_mode(PairDustJKR::CH_SLIDE) == PairDustJKR::CHANNEL_INELASTIC;
      wt.xi_crit = inel_r ? 0.5 * (p.xi_crit + m.xi_crit) : INFINITY;
      wt.rolling_mod = 0.5 * (p.rolling_modifier + m.rolling_modifier) * walls[k].rolling_mod;
      wt.sliding_mod = 0.5 * (p.sliding_modifier + m.sliding_modifier) * walls[k].sliding_mod;
      wt.twisting_mod = 0.5 * (p.twisting_modifier + m.twisting_modifier) * walls[k].twisting_mod;
      wt.crit_sliding_mod =
          inel_s ? 0.5 * (p.crit_sliding_modifier + m.crit_sliding_modifier) * walls[k].crit_sliding_mod : INFINITY;
      wt.r_cached = -1.0;
    }
  check_periods();
}

/* time step: the contact periods of each wall with the representative atom of each type present (pair dust/jkr's
   scan), with the wall as body 2 of infinite mass and R_w = r; the pair compares them with dt (its dtcheck) */
template <class Normal> void FixWallDust::periods_for()
{
  const auto &rr = pair->type_radius(), &rm = pair->type_mass(), &rc = pair->type_inertia();
  for (int k = 0; k < nwall; ++k)
    for (int t = 1; t <= atom->ntypes; ++t) {
      if (!(rm[t] > 0.0)) continue;
      const WallType &wt = wall_type[k * (atom->ntypes + 1) + t];
      const double r = rr[t], m = rm[t], I = rc[t] * m * r * r;
      const ContactScales sc = Normal::scales(r, wt.cm);
      const TangentialParams tp =
          tangential_params(sc, wt.cm, wt.xi_crit, wt.rolling_mod, wt.sliding_mod, wt.twisting_mod,
                            wt.crit_sliding_mod, twist_stiffness,
                            pair->channel_mode(PairDustJKR::CH_TWIST) == PairDustJKR::CHANNEL_INELASTIC);
      const ContactPeriods P = contact_periods(Normal::stiffness_eq(sc), tp, r, 1.0 / m, 1.0 / I, r * r / I);
      const int ch = pair->channel_bits();
      const double cand[4] = {P.normal, (ch & PairDustJKR::CH_ROLL) ? P.rolling : INFINITY,
                              (ch & PairDustJKR::CH_SLIDE) ? P.sliding : INFINITY,
                              (ch & PairDustJKR::CH_TWIST) ? P.twisting : INFINITY};
      static const char *const names[4] = {"normal", "rolling", "sliding", "twisting"};
      int best = 0;
      for (int q = 1; q < 4; ++q)
        if (cand[q] < cand[best]) best = q;
      pair->check_timestep(cand[best], fmt::format("{} mode of fix {} wall {} with type {}, radius {:.4g}",
                                                   names[best], id, k + 1, t, r));
    }
}

void FixWallDust::check_periods()
{
  Registry::with_normal_law(pair->normal(), [&](auto n) { periods_for<decltype(n)>(); });
}

/* setup of a run: an atom of the group whose centre is on or behind a wall's plane stops the run (it would be a
   contact deeper than its radius); wall overlaps beyond OVERLAP_WARN delta0,w warn */
void FixWallDust::check_placement()
{
  if (lmp->kokkos) return;    // the Kokkos variant keeps positions on the device (CPU check only)
  double **x = atom->x;
  double *radius = atom->radius;
  int *mask = atom->mask, *type = atom->type;
  const int nlocal = atom->nlocal, ntp1 = atom->ntypes + 1;
  for (int k = 0; k < nwall; ++k) {
    const Wall &wl = walls[k];
    const double P[3] = {wl.point0[0] + wl.disp[0], wl.point0[1] + wl.disp[1], wl.point0[2] + wl.disp[2]};
    double worst = -INFINITY, worst_w = 0.0, nwarn = 0.0;    // -h/r; delta/delta0
    tagint tw = 0, tw2 = 0;
    for (int i = 0; i < nlocal; ++i) {
      if (!(mask[i] & groupbit)) continue;
      const double h = (x[i][0] - P[0]) * wl.normal[0] + (x[i][1] - P[1]) * wl.normal[1] + (x[i][2] - P[2]) * wl.normal[2];
      if (h >= radius[i]) continue;
      if (-h / radius[i] > worst) {
        worst = -h / radius[i];
        tw = atom->tag[i];
      }
      const double delta = radius[i] - h;
      const ContactMaterial &cm = wall_type[k * ntp1 + type[i]].cm;
      const double d0 =
          Registry::with_normal_law(pair->normal(), [&](auto n) { return decltype(n)::scales(radius[i], cm).delta0; });
      if (delta > PairDustJKR::OVERLAP_WARN * d0) {
        nwarn += 1.0;
        if (delta / d0 > worst_w) {
          worst_w = delta / d0;
          tw2 = atom->tag[i];
        }
      }
    }
    struct {
      double v;
      int rank;
    } in{worst, comm->me}, out;
    MPI_Allreduce(&in, &out, 1, MPI_DOUBLE_INT, MPI_MAXLOC, world);
    MPI_Bcast(&tw, 1, MPI_LMP_TAGINT, out.rank, world);
    if (out.v >= 0.0)
      error->all(FLERR,
                 "Fix wall/dust {}: atom {} is behind wall {} (its centre is {:.4g} radii behind the plane, or on "
                 "it): all atoms of the group must start on the particle side of every wall, the side its normal "
                 "points to",
                 id, tw, k + 1, out.v);
    double nall = 0.0;
    MPI_Allreduce(&nwarn, &nall, 1, MPI_DOUBLE, MPI_SUM, world);
    if (nall > 0.0) {
      in = {worst_w, comm->me};
      MPI_Allreduce(&in, &out, 1, MPI_DOUBLE_INT, MPI_MAXLOC, world);
      MPI_Bcast(&tw2, 1, MPI_LMP_TAGINT, out.rank, world);
      if (comm->me == 0)
        error->warning(FLERR,
                       "Fix wall/dust {}: {} atom(s) overlap wall {} by more than {:g} delta0 at the setup of the run "
                       "(largest: atom {}, {:.4g} delta0), beyond the range of the contact model",
                       id, (bigint) nall, k + 1, PairDustJKR::OVERLAP_WARN, tw2, out.v);
    }
  }
}

// a new time step size (timestep command): vel walls continue from where they are
void FixWallDust::reset_dt()
{
  for (auto &w : walls)
    for (int k = 0; k < 3; ++k) w.disp_ref[k] = w.disp[k];
  step_ref = update->ntimestep;
  dt = update->dt;
}

// wall positions at the current step
void FixWallDust::update_walls()
{
  for (auto &w : walls) {
    for (int k = 0; k < 3; ++k) w.disp_prev[k] = w.disp[k];
    if (w.moving == 1) {
      const double t = (double) (update->ntimestep - step_ref) * dt;
      for (int k = 0; k < 3; ++k) w.disp[k] = w.disp_ref[k] + w.vel[k] * t;
    } else if (w.moving == 2) {
      for (int k = 0; k < 3; ++k) w.disp[k] = (w.ivar[k] >= 0) ? input->variable->compute_equal(w.ivar[k]) : 0.0;
    }
  }
}

void FixWallDust::setup(int vflag)
{
  // walls are placed for this step without a velocity estimate across the setup
  update_walls();
  for (auto &w : walls)
    for (int k = 0; k < 3; ++k) w.disp_prev[k] = w.disp[k];
  check_placement();
  post_force(vflag);
}

void FixWallDust::post_force(int)
{
  if (!update->setupflag) update_walls();
  dispatch_laws(pair->normal(), pair->damping(), pair->rolling(), events_mode,
                [&](auto n, auto d, auto r) { this->dispatch<decltype(n), decltype(d), decltype(r)>(); });
  // global force on each wall and contact counts
  MPI_Allreduce(MPI_IN_PLACE, forces_all.data(), 4 * nwall, MPI_DOUBLE, MPI_SUM, world);
  for (int k = 0; k < nwall; ++k) {
    for (int d = 0; d < 3; ++d) walls[k].force[d] = forces_all[4 * k + d];
    walls[k].ncontact = (int) lround(forces_all[4 * k + 3]);
  }
}

// the shadow bookings with a tangential channel where the pair keeps the last forces (the CPU pair)
template <class Normal, class Damping, class Rolling> void FixWallDust::dispatch()
{
  dispatch_channel_bits(pair->channel_bits(), [&](auto ch) {
    constexpr int CH = decltype(ch)::value;
    if (CH != 0 && pair->fix_last_force) eval<Normal, Damping, Rolling, CH, CH != 0>();
    else eval<Normal, Damping, Rolling, CH, false>();
  });
}

// the wall's velocity over the step (vel walls: the given one; displace walls: the last step's displacement / dt)
void FixWallDust::wall_velocity(const Wall &wl, bool history_update, double *vw) const
{
  for (int d = 0; d < 3; ++d)
    vw[d] = (wl.moving == 1) ? wl.vel[d] : (history_update ? (wl.disp[d] - wl.disp_prev[d]) / dt : 0.0);
}

// the kernel input of atom i against a wall (normal nw, point P, velocity vw): position (unwrapped along the plane
// into xu where the box is periodic), velocity relative to the wall, orientation, spin, radius, mass
void FixWallDust::wall_input(WallContactInput &in, int i, const double *nw, const double *P, const double *vw,
                             bool any_periodic, const double *q, double *xu) const
{
  double **x = atom->x, **v = atom->v;
  if (any_periodic) {
    domain->unmap(x[i], atom->image[i], xu);
    const double sh[3] = {xu[0] - x[i][0], xu[1] - x[i][1], xu[2] - x[i][2]};
    wall_plane_unwrap(x[i], sh, nw, xu);
    in.x = xu;
  } else {
    in.x = x[i];
  }
  for (int d = 0; d < 3; ++d) in.vr[d] = v[i][d] - vw[d];
  in.q = q;
  in.w = atom->omega[i];
  in.r = atom->radius[i];
  in.inv_m = 1.0 / atom->rmass[i];
  in.nw = nw;
  in.P = P;
}

// the contact scales and tangential parameters of wall k for an atom of this type and radius (cached per type)
template <class Normal> FixWallDust::WallType &FixWallDust::wall_type_for(int k, int type, double r)
{
  WallType &wt = wall_type[k * (atom->ntypes + 1) + type];
  if (wt.r_cached != r) {
    // the wall limit: reduced radius R_w = r (docs/Howto_dust.rst, Walls)
    wt.r_cached = r;
    wt.sc = Normal::scales(r, wt.cm);
    if (pair->channel_bits()) {
      wt.tp = tangential_params(wt.sc, wt.cm, wt.xi_crit, wt.rolling_mod, wt.sliding_mod, wt.twisting_mod,
                                wt.crit_sliding_mod, twist_stiffness,
                                pair->channel_mode(PairDustJKR::CH_TWIST) == PairDustJKR::CHANNEL_INELASTIC);
    }
  }
  return wt;
}

template <class Normal, class Damping, class Rolling, int CH, bool SHADOW> void FixWallDust::eval()
{
  double **x = atom->x, **f = atom->f, **torque = atom->torque;
  double *radius = atom->radius, *rmass = atom->rmass;
  int *type = atom->type, *mask = atom->mask;
  const int nlocal = atom->nlocal;
  // the contact sees the atom's position unwrapped along the wall plane (wall_plane_unwrap)
  const bool any_periodic = domain->xperiodic || domain->yperiodic || domain->zperiodic;
  double xu[3];
  const bool history_update = (update->setupflag == 0);
  if (CH) fix_orient->sync_host();
  double **quat = CH ? fix_orient->quat : nullptr;
  const WallLayout layout{off_damp, off_ptr, off_anchor, off_twist, hw};
  const double *flast = SHADOW ? pair->fix_last_force->last : nullptr;    // (local atoms)
  double book_acc[Book::N] = {0, 0, 0, 0, 0, 0, 0};
  double book_work = 0;
  double pending = 0.0;    // [shadow] this step's new wall contacts, booked on the next step
  WallContactResult res;
  double eng[4] = {0, 0, 0, 0};
  std::fill(forces_all.begin(), forces_all.end(), 0.0);

  for (int k = 0; k < nwall; ++k) {
    Wall &wl = walls[k];
    const double *nw = wl.normal;
    const double P[3] = {wl.point0[0] + wl.disp[0], wl.point0[1] + wl.disp[1], wl.point0[2] + wl.disp[2]};
    double vw[3];
    wall_velocity(wl, history_update, vw);
    double fsum[3] = {0, 0, 0};    // force on the particles from this wall, this rank
    int ncont = 0;

    for (int i = 0; i < nlocal; ++i) {
      if (!(mask[i] & groupbit)) continue;
      double *h = &whist[i][k * hw];
      const double r = radius[i];
      const double dist = (x[i][0] - P[0]) * nw[0] + (x[i][1] - P[1]) * nw[1] + (x[i][2] - P[2]) * nw[2];
      const double delta = r - dist;
      if (h[0] == 0.0 && delta < 0.0) continue;    // no contact, none to be made
      // one-sided wall: an atom whose centre reached the plane has passed the range of the model
      if (delta >= r && history_update)
        error->one(FLERR,
                   "Fix wall/dust {}: atom {} reached the plane of wall {} at step {} (overlap {:.4g} radii): the "
                   "impact is too fast for the contact model, or the time step too large",
                   id, atom->tag[i], k + 1, update->ntimestep, delta / r);

      WallType &wt = wall_type_for<Normal>(k, type[i], r);
      WallContactInput in;
      wall_input(in, i, nw, P, vw, any_periodic, CH ? quat[i] : nullptr, xu);
      in.dt = dt;
      in.history_update = history_update;
      in.glue = wl.glue;
      if (SHADOW) {
        in.F = &flast[6 * i];
        in.m = rmass[i];
      }
      wall_contact<Normal, Damping, CH, Rolling, SHADOW>(in, wt.sc, wt.cm, wt.tp, layout, h, res);
      for (int m = 0; m < Book::N; ++m) book_acc[m] += res.book[m];
      pending += res.pending;
      // booked dissipation is never negative: a located JKR break whose whole entry is below zero was not resolved
      // by the step (break_total_entry; 0 for events step, whose entry holds its last window's error, and DMT)
      if (res.break_total < 0.0) {
        const double dc = wt.sc.delta_c, u = fabs(dot3(in.vr, nw));
        error->one(FLERR,
                   "Fix wall/dust {}: the contact of atom {} with wall {} broke at step {} with a negative booked "
                   "energy ({:.4g} = {:.3g} F_c,w delta_c,w): its last step moved it by dt u = {:.3g} delta_c,w "
                   "(speed {:.4g}), so the time step does not resolve the adhesive range at this speed. Use "
                   "timestep <= {:.3g} (delta_c,w/(2u))",
                   id, atom->tag[i], k + 1, update->ntimestep, res.break_total,
                   res.break_total / (wt.sc.Fc * dc), dt * u / dc, u, 0.5 * dc / u);
      }
      if (!res.touch) {
        // [events] a located break still gives its step's force (zero otherwise)
        for (int d = 0; d < 3; ++d) {
          f[i][d] += res.f[d];
          fsum[d] += res.f[d];
        }
        continue;
      }
      for (int d = 0; d < 3; ++d) {
        f[i][d] += res.f[d];
        fsum[d] += res.f[d];
        torque[i][d] += res.t[d];
      }
      ++ncont;
      eng[0] += res.u_normal;
      for (int m = 0; m < 3; ++m) eng[1 + m] += res.u_tan[m];
    }

    // work of a moving wall on the particles, trapezoid over the step (the wall moved by vw dt): booked as
    // negative dissipation so that the closure total stays constant
    if (history_update)
      book_work -= 0.5 * dt * ((wl.force_rank_prev[0] + fsum[0]) * vw[0] + (wl.force_rank_prev[1] + fsum[1]) * vw[1] +
                               (wl.force_rank_prev[2] + fsum[2]) * vw[2]);
    for (int d = 0; d < 3; ++d) {
      wl.force_rank_prev[d] = fsum[d];
      forces_all[4 * k + d] = -fsum[d];    // force on the wall
    }
    forces_all[4 * k + 3] = ncont;
  }

  double *book = fix_book->book;
  for (int m = 0; m < Book::N; ++m) book[m] += book_acc[m];
  book[Book::WALL_WORK] += book_work;
  for (int m = 0; m < 4; ++m) energy[m] = eng[m];
  if (history_update) shadow_pending = pending;
}

double FixWallDust::compute_array(int i, int j)
{
  sync_output();
  const Wall &w = walls[i];
  if (j < 3) return w.force[j];
  if (j == 3) return w.ncontact;
  return w.point0[j - 4] + w.disp[j - 4];
}

/* ----------------------------------------------------------------------
   global restart: per wall the displacement and this rank's last force (wall work), so a restart continues
------------------------------------------------------------------------- */

void FixWallDust::write_restart(FILE *fp)
{
  sync_output();
  std::vector<double> buf;
  buf.push_back(nwall);
  buf.push_back((double) step_ref);    // exact below 2^53 steps
  for (const auto &w : walls) {
    for (int d = 0; d < 3; ++d) buf.push_back(w.disp_ref[d]);
    for (int d = 0; d < 3; ++d) buf.push_back(w.disp[d]);
    for (int d = 0; d < 3; ++d) buf.push_back(w.force[d]);
  }
  if (comm->me == 0) {
    int size = (int) (buf.size() * sizeof(double));
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(buf.data(), sizeof(double), buf.size(), fp);
  }
}

void FixWallDust::restart(char *buf)
{
  auto *list = (double *) buf;
  if ((int) list[0] != nwall) error->all(FLERR, "Fix wall/dust: the restart file has {} walls, the fix {}", (int) list[0], nwall);
  step_ref = (bigint) list[1];
  int m = 2;
  for (auto &w : walls) {
    // vel walls continue from the same time origin, so positions are bitwise those of an uninterrupted run
    for (int d = 0; d < 3; ++d) w.disp_ref[d] = list[m++];
    for (int d = 0; d < 3; ++d) w.disp[d] = w.disp_prev[d] = list[m++];
    for (int d = 0; d < 3; ++d) {
      w.force[d] = list[m++];
      // the last force on the particles (wall work): the total, held by rank 0
      w.force_rank_prev[d] = (comm->me == 0) ? -w.force[d] : 0.0;
    }
  }
}

/* ---------------------------------------------------------------------- */

double FixWallDust::memory_usage()
{
  return (double) atom->nmax * nwall * hw * sizeof(double);
}

void FixWallDust::grow_arrays(int nmax)
{
  memory->grow(whist, nmax, nwall * hw, "wall/dust:history");
}

void FixWallDust::copy_arrays(int i, int j, int)
{
  for (int m = 0; m < nwall * hw; ++m) whist[j][m] = whist[i][m];
}

void FixWallDust::set_arrays(int i)
{
  for (int m = 0; m < nwall * hw; ++m) whist[i][m] = 0.0;
}

int FixWallDust::pack_exchange(int i, double *buf)
{
  for (int m = 0; m < nwall * hw; ++m) buf[m] = whist[i][m];
  return nwall * hw;
}

int FixWallDust::unpack_exchange(int nlocal, double *buf)
{
  for (int m = 0; m < nwall * hw; ++m) whist[nlocal][m] = buf[m];
  return nwall * hw;
}

int FixWallDust::pack_restart(int i, double *buf)
{
  buf[0] = 1 + nwall * hw;
  for (int m = 0; m < nwall * hw; ++m) buf[m + 1] = whist[i][m];
  return 1 + nwall * hw;
}

void FixWallDust::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  // a record of another size was written with other pair_style damping/channel keywords (or walls): skip it
  if (static_cast<int>(extra[nlocal][m]) != 1 + nwall * hw) {
    restart_bad_records++;
    restart_file_hw = (static_cast<int>(extra[nlocal][m]) - 1) / nwall;
    return;
  }
  m++;
  for (int k = 0; k < nwall * hw; ++k) whist[nlocal][k] = extra[nlocal][m++];
}

int FixWallDust::size_restart(int)
{
  return 1 + nwall * hw;
}

int FixWallDust::maxsize_restart()
{
  return 1 + nwall * hw;
}

/* ----------------------------------------------------------------------
   the live wall contacts' part of H~ - E at the end of the step, this rank's (pair_dust_jkr_shadow.cpp): the
   normal spring's (a flat wall: no term across the normal) and the wall springs' curvature along the velocity
   relative to the wall
------------------------------------------------------------------------- */

double FixWallDust::live_shadow()
{
  double sum = 0.0;
  Registry::with_normal_law(pair->normal(), [&](auto n) {
    Registry::with_rolling_law(pair->rolling(), [&](auto r) {
      dispatch_channel_bits(pair->channel_bits(), [&](auto ch) {
        sum = this->live_shadow_of<decltype(n), decltype(r), decltype(ch)::value>();
      });
    });
  });
  return sum;
}

template <class Normal, class Rolling, int CH> double FixWallDust::live_shadow_of()
{
  double *radius = atom->radius;
  int *type = atom->type, *mask = atom->mask;
  const bool any_periodic = domain->xperiodic || domain->yperiodic || domain->zperiodic;
  if (CH) fix_orient->sync_host();
  double **quat = CH ? fix_orient->quat : nullptr;
  const WallLayout layout{off_damp, off_ptr, off_anchor, off_twist, hw};
  double sum = 0.0, xu[3];
  for (int k = 0; k < nwall; ++k) {
    const Wall &wl = walls[k];
    const double *nw = wl.normal;
    const double P[3] = {wl.point0[0] + wl.disp[0], wl.point0[1] + wl.disp[1], wl.point0[2] + wl.disp[2]};
    double vw[3];
    wall_velocity(wl, true, vw);
    for (int i = 0; i < atom->nlocal; ++i) {
      if (!(mask[i] & groupbit)) continue;
      const double *h = &whist[i][k * hw];
      if (!flag_is_contact(h[0])) continue;
      const double r = radius[i];
      const WallType &wt = wall_type_for<Normal>(k, type[i], r);
      WallContactInput in;
      wall_input(in, i, nw, P, vw, any_periodic, CH ? quat[i] : nullptr, xu);
      in.dt = dt;
      const double delta = r - ((in.x[0] - P[0]) * nw[0] + (in.x[1] - P[1]) * nw[1] + (in.x[2] - P[2]) * nw[2]);
      // the normal spring as a break would book it (live_normal_shadow); a glued wall by three points along the
      // velocity (its contact passes the fold at -delta_c, where dF/ddelta diverges, into the continuation beyond)
      const double vn = dot3(in.vr, nw);
      double term;
      if (wl.glue) {
        auto UN = [&](double d) { return wall_normal<Normal>(d, wt.sc, !Normal::keeps_contact(d, wt.sc)).energy; };
        term = shadow_curvature3(UN(delta - dt * vn), UN(delta + dt * vn), UN(delta));
      } else {
        term = live_normal_shadow<Normal>(delta, vn, Normal::evaluate(delta, wt.sc), wt.sc, in.inv_m, dt);
      }
      if (CH) {
        double n1[3], anchor[3];
        wall_row_pointer<CH>(in, layout, h, n1, anchor);
        TangentialOut o;
        tangential_zero(o);
        if (CH & (CH_ROLL | CH_SLIDE)) wall_pointer_forces<CH, Rolling>(in.x, n1, anchor, nw, r, wt.tp, o);
        term += wall_spring_curvature<CH, Rolling>(in, wt.tp, in.x, in.vr, in.w, n1, anchor, o.U_r + o.U_s);
      }
      sum += term;
    }
  }
  return sum;
}
