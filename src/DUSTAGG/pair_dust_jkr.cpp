// SPDX-License-Identifier: GPL-2.0-only
// Copyright (c) 2026 the DUSTAGG developers (LICENSE)
/* ----------------------------------------------------------------------
   DUSTAGG: pair_style dust/jkr (docs/pair_dust_jkr.rst)

   One time step of the contact model, in the order of Seizinger, Speith & Kley 2012 (A&A 541, A59;
   docs/design.md, One time step):
     fix nve/sphere initial_integrate      predict x, half-kick v and omega
     fix dust/orient post_integrate        q(t+dt) from omega(t+dt/2); ghost quaternions in pre_force
     pair compute (this file)              contact creation (delta >= 0) / breaking (delta < -delta_c),
                                           JKR normal force and damping; pointers: sliding then rolling
                                           correction, twisting integrated and clamped, forces and torques;
                                           energy book
     fix wall/dust post_force              the same at walls
     fix nve/sphere final_integrate        correct v and omega
------------------------------------------------------------------------- */

#include "pair_dust_jkr.h"

#include "atom.h"
#include "citeme.h"
#include "comm.h"
#include "error.h"
#include "fix_dust_book.h"
#include "fix_dust_last_force.h"
#include "dust_lammps.h"
#include "fix_dust_orient.h"
#include "fix_neigh_history_dust.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"
#include "utils.h"

#include <cmath>
#include <cstring>
#include <map>
#include <vector>

using namespace LAMMPS_NS;
using namespace DustAgg;

// LAMMPS's citation reminder (citeme): the contact model's papers
static const char cite_dustagg[] =
    "DUSTAGG package (pair dust/jkr): doi:10.1086/303996, doi:10.1086/514332, doi:10.1051/0004-6361/201218855\n\n"
    "@Article{Dominik1997,\n"
    " author = {C. Dominik and A. G. G. M. Tielens},\n"
    " title = {The Physics of Dust Coagulation and the Structure of Dust Aggregates in Space},\n"
    " journal = {The Astrophysical Journal}, year = 1997, volume = 480, pages = {647--673}\n}\n\n"
    "@Article{Wada2007,\n"
    " author = {K. Wada and H. Tanaka and T. Suyama and H. Kimura and T. Yamamoto},\n"
    " title = {Numerical Simulation of Dust Aggregate Collisions: Compression and Disruption of\n"
    "          Three-Dimensional Aggregates in Head-on Collisions},\n"
    " journal = {The Astrophysical Journal}, year = 2007, volume = 661, pages = {320--333}\n}\n\n"
    "@Article{Seizinger2012,\n"
    " author = {A. Seizinger and R. Speith and W. Kley},\n"
    " title = {Compression Behavior of Porous Dust Agglomerates},\n"
    " journal = {Astronomy \\& Astrophysics}, year = 2012, volume = 541, pages = {A59}\n}\n\n";

static constexpr const char *HISTORY_ID = "NEIGH_HISTORY_DUST";
static constexpr const char *HISTORY_DUMMY_ID = "NEIGH_HISTORY_DUST_DUMMY";
static constexpr const char *BOOK_ID = "DUST_BOOK";
static constexpr const char *LAST_FORCE_ID = "DUST_LAST_FORCE";
static constexpr int EVENTS_MAGIC = 0x56454444;    // "DDEV": the event scheme in the restart section
static constexpr int SHADOW_MAGIC = 0x48534444;    // "DDSH": the shadow keyword, after it
// radii outside this range (m) are no dust monomers: a warning at init (LAMMPS's default diameter is 1)
static constexpr double RADIUS_SANE_MIN = 1.0e-9, RADIUS_SANE_MAX = 1.0e-3;

/* ---------------------------------------------------------------------- */

PairDustJKR::PairDustJKR(LAMMPS *lmp) : Pair(lmp)
{
  single_enable = 1;
  no_virial_fdotr_compute = 1;
  finitecutflag = 1;
  restartinfo = 1;
  one_coeff = 1;
  manybody_flag = 0;
  beyond_contact = 1;
  nondefault_history_transfer = 0;    // tag-canonical storage: the default negation is correct
  single_extra = 8;
  svector = new double[single_extra];
  nextra = NBOOK;
  pvector = new double[nextra];
  for (int k = 0; k < nextra; ++k) pvector[k] = 0.0;

  normal_law = NORMAL_JKR;
  damping_law = DAMPING_NONE;
  rolling_law = 0;
  events_mode = EVENTS_LOCATED;
  rolling_mode = sliding_mode = twisting_mode = CHANNEL_INELASTIC;
  twist_stiffness = TWIST_SERIES;
  fix_orient = nullptr;
  eng_tangential[0] = eng_tangential[1] = eng_tangential[2] = 0.0;
  layout_history();
  size_history_created = 0;
  fix_history = nullptr;
  fix_book = nullptr;
  fix_last_force = nullptr;
  dt = update->dt;
  dtcheck = DTCHECK_ERROR;
  nancheck = NANCHECK_ENERGY;
  period_min = INFINITY;
  dt_reported = period_reported = -1.0;

  // placeholder that keeps the history fix's position in the fix list (replaced in init_style)
  modify->add_fix(std::string(HISTORY_DUMMY_ID) + " all DUMMY");
}

PairDustJKR::~PairDustJKR()
{
  delete[] svector;
  delete[] pvector;
  for (auto *t : scale_tables) memory->destroy(t);
  memory->destroy(rotation);
  if (modify->get_fix_by_id(HISTORY_ID)) modify->delete_fix(HISTORY_ID);
  if (modify->get_fix_by_id(HISTORY_DUMMY_ID)) modify->delete_fix(HISTORY_DUMMY_ID);
  if (modify->get_fix_by_id(BOOK_ID)) modify->delete_fix(BOOK_ID);
  if (modify->get_fix_by_id(LAST_FORCE_ID)) modify->delete_fix(LAST_FORCE_ID);
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
  }
}

/* ---------------------------------------------------------------------- */

void PairDustJKR::allocate()
{
  allocated = 1;
  const int n = atom->ntypes;
  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  for (int i = 0; i <= n; i++)
    for (int j = 0; j <= n; j++) setflag[i][j] = 0;
  ntypes_plus1 = n + 1;
  type_material.assign(n + 1, Material());
  pair_material.assign((n + 1) * (n + 1), ContactMaterial());
  pair_tangential.assign((n + 1) * (n + 1), TangentialMix());
  scale_cache.assign((n + 1) * (n + 1), ScaleCache());
  maxrad.assign(n + 1, 0.0);
  maxrad_all.assign(n + 1, 0.0);
  maxrad_cut.assign(n + 1, 0.0);
  rep_radius.assign(n + 1, 0.0);
  rep_mass.assign(n + 1, 0.0);
  rep_inertia.assign(n + 1, 0.4);
}

/* ----------------------------------------------------------------------
   pair_style dust/jkr [normal LAW] [damping LAW] [rolling_law LAW] (the laws of dust_core_registry.h)
                       [events located|step]
                       [rolling|sliding|twisting no|elastic|inelastic|yes] [twisting_stiffness series|mindlin]
                       [dtcheck error|warn|off] [nancheck energy|every|off] [maxradius TYPES R ...]
                       [shadow yes|no]
------------------------------------------------------------------------- */

static int parse_channel_mode(const std::string &key, const std::string &val, Error *error)
{
  if (val == "no" || val == "off") return PairDustJKR::CHANNEL_OFF;
  if (val == "elastic") return PairDustJKR::CHANNEL_ELASTIC;
  if (val == "inelastic" || val == "yes" || val == "on") return PairDustJKR::CHANNEL_INELASTIC;
  error->all(FLERR, "Pair style dust/jkr {} '{}' unknown: use no, elastic or inelastic (= yes)", key, val);
  return 0;
}

void PairDustJKR::settings(int narg, char **arg)
{
  if (!unit_style_supported(update->unit_style))
    error->all(FLERR, "Pair style dust/jkr does not support units {}: use si, cgs, micro or nano",
               update->unit_style);
  // a re-issued pair_style starts from the defaults: the full model
  normal_law = NORMAL_JKR;
  damping_law = DAMPING_NONE;
  rolling_law = 0;
  events_mode = EVENTS_LOCATED;
  rolling_mode = sliding_mode = twisting_mode = CHANNEL_INELASTIC;
  twist_stiffness = TWIST_SERIES;
  dtcheck = DTCHECK_ERROR;
  nancheck = NANCHECK_ENERGY;
  shadow_mode = 1;
  maxradius_args.clear();
  bool twist_stiffness_set = false;
  int iarg = 0;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (iarg + 2 > narg) error->all(FLERR, "Pair style dust/jkr keyword '{}' needs a value", key);
    const std::string val = arg[iarg + 1];
    // the laws: keyword values of the registry (dust_core_registry.h)
    auto law = [&](const auto &laws, const char *what) {
      const int k = Registry::find_law(laws, val);
      if (k < 0) error->all(FLERR, "Pair style dust/jkr {} '{}' unknown: use {}", what, val, Registry::law_names(laws));
      return k;
    };
    if (key == "normal") {
      normal_law = law(Registry::normal_laws, "normal law");
    } else if (key == "damping") {
      damping_law = law(Registry::damping_laws, "damping law");
    } else if (key == "rolling_law") {
      rolling_law = law(Registry::rolling_laws, "rolling_law");
    } else if (key == "events") {
      if (val == "located") events_mode = EVENTS_LOCATED;
      else if (val == "step") events_mode = EVENTS_STEP;
      else error->all(FLERR, "Pair style dust/jkr events '{}' unknown: use located or step", val);
    } else if (key == "rolling") {
      rolling_mode = parse_channel_mode(key, val, error);
    } else if (key == "sliding") {
      sliding_mode = parse_channel_mode(key, val, error);
    } else if (key == "twisting") {
      twisting_mode = parse_channel_mode(key, val, error);
    } else if (key == "twisting_stiffness") {
      if (val == "series") twist_stiffness = TWIST_SERIES;
      else if (val == "mindlin") twist_stiffness = TWIST_MINDLIN;
      else error->all(FLERR, "Pair style dust/jkr twisting_stiffness '{}' unknown: use series or mindlin", val);
      twist_stiffness_set = true;
    } else if (key == "dtcheck") {
      if (val == "error") dtcheck = DTCHECK_ERROR;
      else if (val == "warn") dtcheck = DTCHECK_WARN;
      else if (val == "off" || val == "no") dtcheck = DTCHECK_OFF;
      else error->all(FLERR, "Pair style dust/jkr dtcheck '{}' unknown: use error, warn or off", val);
    } else if (key == "nancheck") {
      if (val == "energy") nancheck = NANCHECK_ENERGY;
      else if (val == "every") nancheck = NANCHECK_EVERY;
      else if (val == "off" || val == "no") nancheck = NANCHECK_OFF;
      else error->all(FLERR, "Pair style dust/jkr nancheck '{}' unknown: use energy, every or off", val);
    } else if (key == "shadow") {
      // the shadow bookings of the tangential channels (dust_core_shadow.h); 'no' books the step's works only, as
      // the Kokkos styles do
      shadow_mode = utils::logical(FLERR, val, false, lmp);
    } else if (key == "maxradius") {
      // maxradius TYPES R: the cutoff of these types assumes radii up to R (types resolved in init_style)
      if (iarg + 3 > narg) error->all(FLERR, "Pair style dust/jkr maxradius needs a type (range) and a radius");
      const double R = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      if (!(R > 0.0)) error->all(FLERR, "Pair style dust/jkr maxradius {} must be > 0", arg[iarg + 2]);
      maxradius_args.emplace_back(val, R);
      iarg += 1;
    } else {
      error->all(FLERR,
                 "Pair style dust/jkr: unknown keyword '{}' (known: normal, damping, rolling_law, events, rolling, "
                 "sliding, twisting, twisting_stiffness, dtcheck, nancheck, maxradius)",
                 key);
    }
    iarg += 2;
  }
  if (twist_stiffness_set && twisting_mode == CHANNEL_OFF)
    error->all(FLERR, "Pair style dust/jkr: twisting_stiffness given with 'twisting no'; drop one of them");
  layout_history();
}

/* History layout: contact_layout() of the damping law and channels (dust_core_pair.h); a disabled channel has no
   block, so its history is neither loaded nor stored. */
void PairDustJKR::layout_history()
{
  // the plain half list carries no touch bit, so fix NEIGH_HISTORY must look up every neighbor's row (both laws)
  beyond_contact = 1;
  channels = (rolling_mode ? CH_ROLL : 0) | (sliding_mode ? CH_SLIDE : 0) | (twisting_mode ? CH_TWIST : 0);
  const ContactLayout L = contact_layout(Registry::damping_laws[damping_law].history, channels);
  off_damp = L.damp;
  off_ptr = L.ptr;
  off_twist = L.twist;
  size_history = L.size;
}

// the layout a kernel was compiled with against the one its history fix was created with (CPU and kk kernels)
void PairDustJKR::check_kernel_layout(const ContactLayout &L)
{
  if (L.size != size_history || L.ptr != off_ptr || L.twist != off_twist || L.damp != off_damp)
    error->all(FLERR, "Pair dust/jkr: the kernel's history layout differs from the history fix's (a DUSTAGG bug)");
}

/* ----------------------------------------------------------------------
   pair_coeff * * FILE MAT_1 ... MAT_ntypes
------------------------------------------------------------------------- */

void PairDustJKR::coeff(int narg, char **arg)
{
  if (!allocated) allocate();
  const int ntypes = atom->ntypes;
  if (narg < 3) error->all(FLERR, "Pair coeff dust/jkr: expected '* * FILE MAT_1 ... MAT_{}'", ntypes);
  if (strcmp(arg[0], "*") != 0 || strcmp(arg[1], "*") != 0)
    error->all(FLERR, "Pair coeff dust/jkr must be 'pair_coeff * * FILE MAT_1 ... MAT_N' (materials mix per pair)");
  if (narg != 3 + ntypes)
    error->all(FLERR, "Pair coeff dust/jkr: {} material names given for {} atom types", narg - 3, ntypes);
  if (!unit_style_supported(update->unit_style))
    error->all(FLERR, "Pair style dust/jkr does not support units {}: use si, cgs, micro or nano",
               update->unit_style);

  const std::map<std::string, Material> mats = read_material_file(lmp, arg[2], "Pair coeff dust/jkr");

  for (int t = 1; t <= ntypes; ++t) {
    const std::string name = arg[2 + t];
    auto it = mats.find(name);
    if (it == mats.end())
      error->all(FLERR, "Pair coeff dust/jkr: material {} (type {}) not found in {}", name, t, arg[2]);
    Material m = it->second;
    convert_material_from_si(update->unit_style, m);
    type_material[t] = m;
  }
  for (int i = 1; i <= ntypes; ++i)
    for (int j = i; j <= ntypes; ++j) setflag[i][j] = 1;
  mix_all();
}

void PairDustJKR::mix_all()
{
  const int n = atom->ntypes;
  for (int i = 1; i <= n; ++i)
    for (int j = 1; j <= n; ++j) {
      const Material &a = type_material[i], &b = type_material[j];
      cmat(i, j) = mix_materials(a.E, a.nu, a.gamma, a.t_vis, a.k_d, b.E, b.nu, b.gamma, b.t_vis, b.k_d);
      // tangential limits and modifiers: arithmetic means (docs/Howto_dust.rst, "Mixing of materials"); an elastic
      // channel gets an infinite limit, so the correction never fires
      TangentialMix &m = pair_tangential[i * ntypes_plus1 + j];
      m.xi_crit = (rolling_mode == CHANNEL_INELASTIC) ? 0.5 * (a.xi_crit + b.xi_crit) : INFINITY;
      m.rolling_mod = 0.5 * (a.rolling_modifier + b.rolling_modifier);
      m.sliding_mod = 0.5 * (a.sliding_modifier + b.sliding_modifier);
      m.twisting_mod = 0.5 * (a.twisting_modifier + b.twisting_modifier);
      m.crit_sliding_mod = (sliding_mode == CHANNEL_INELASTIC) ? 0.5 * (a.crit_sliding_modifier + b.crit_sliding_modifier) : INFINITY;
    }
}

/* ---------------------------------------------------------------------- */

void PairDustJKR::init_style()
{
  if (!atom->radius_flag || !atom->rmass_flag)
    error->all(FLERR, "Pair style dust/jkr requires per-atom radius and mass (atom_style sphere)");
  if (comm->ghost_velocity == 0)
    error->all(FLERR, "Pair style dust/jkr requires ghost velocities: use 'comm_modify vel yes'");
  if (force->pair != this)
    error->all(FLERR, "Pair style dust/jkr cannot be used as a sub-style of pair hybrid");
  if (!unit_style_supported(update->unit_style))
    error->all(FLERR, "Pair style dust/jkr does not support units {}: use si, cgs, micro or nano",
               update->unit_style);
  // the damping law's material parameter, for the material of each type
  Registry::with_damping_law(damping_law, [&](auto d) {
    using Damping = decltype(d);
    for (int t = 1; t <= atom->ntypes; ++t) {
      const Material &a = type_material[t];
      if (!Damping::material_ok(mix_materials(a.E, a.nu, a.gamma, a.t_vis, a.k_d, a.E, a.nu, a.gamma, a.t_vis, a.k_d)))
        error->all(FLERR, "Pair style dust/jkr damping {}: material {} (type {}) has no {}",
                   Registry::damping_laws[damping_law].name, a.name, t, Damping::needs);
    }
  });

  mix_all();    // the channel modes enter the mixed table; a re-issued pair_style calls only settings()
  scale_cache.assign(scale_cache.size(), ScaleCache());

  // tangential channels need the per-atom orientation of fix dust/orient, on every atom
  fix_orient = nullptr;
  if (channels) {
    auto fixes = modify->get_fix_by_style("^dust/orient");
    if (fixes.empty())
      error->all(FLERR,
                 "Pair style dust/jkr with rolling, sliding or twisting requires fix dust/orient (e.g. 'fix q all "
                 "dust/orient'), or 'rolling no sliding no twisting no'");
    if (fixes.size() > 1) error->all(FLERR, "Only one fix dust/orient may be defined");
    fix_orient = dynamic_cast<FixDustOrient *>(fixes.front());
    if (fix_orient->igroup != 0)
      error->all(FLERR, "Fix dust/orient must be defined for group all: pair dust/jkr needs every atom's orientation");
    if (!atom->torque_flag || !atom->omega_flag)
      error->all(FLERR, "Pair style dust/jkr with rolling, sliding or twisting requires atom torque and omega");
    if (rolling_mode == CHANNEL_INELASTIC)
      for (int t = 1; t <= atom->ntypes; ++t)
        if (!(type_material[t].xi_crit > 0.0))
          error->all(FLERR, "Pair style dust/jkr inelastic rolling: material {} (type {}) has no xi_crit > 0",
                     type_material[t].name, t);
  }

  // radii: positive, and the largest per type sets the cutoff (contacts reach out to r_i + r_j + delta_c)
  double *radius = atom->radius;
  int *type = atom->type;
  const int nlocal = atom->nlocal;
  int badradius = 0;
  std::fill(maxrad.begin(), maxrad.end(), 0.0);
  for (int i = 0; i < nlocal; ++i) {
    if (!(radius[i] > 0.0)) badradius = 1;
    maxrad[type[i]] = MAX(maxrad[type[i]], radius[i]);
  }
  int anybad = 0;
  MPI_Allreduce(&badradius, &anybad, 1, MPI_INT, MPI_MAX, world);
  if (anybad) error->all(FLERR, "Pair style dust/jkr requires all atom radii > 0 (use 'set ... diameter')");
  MPI_Allreduce(maxrad.data() + 1, maxrad_all.data() + 1, atom->ntypes, MPI_DOUBLE, MPI_MAX, world);
  // the radius the cutoff assumes per type: the largest present, or maxradius if larger (types without atoms yet)
  for (int t = 1; t <= atom->ntypes; ++t) maxrad_cut[t] = maxrad_all[t];
  for (const auto &mr : maxradius_args) {
    int lo, hi;
    utils::bounds(FLERR, mr.first, 1, atom->ntypes, lo, hi, error);
    for (int t = lo; t <= hi; ++t) maxrad_cut[t] = MAX(maxrad_cut[t], mr.second);
  }
  // radii that are no dust monomers: LAMMPS's default diameter 1 (radius 0.5) or sizes outside 1 nm - 1 mm
  {
    double rlo = INFINITY, rhi = 0.0;
    int half = 0;
    for (int i = 0; i < nlocal; ++i) {
      rlo = MIN(rlo, radius[i]);
      rhi = MAX(rhi, radius[i]);
      if (radius[i] == 0.5) half = 1;
    }
    double loc[3] = {-rlo, rhi, (double) half}, glob[3];
    MPI_Allreduce(loc, glob, 3, MPI_DOUBLE, MPI_MAX, world);
    const double Lsi = unit_length_si(update->unit_style);
    if (comm->me == 0 && atom->natoms > 0) {
      if (glob[2] > 0.0)
        error->warning(FLERR, "Pair dust/jkr: atoms with radius 0.5 (LAMMPS's default diameter 1.0, i.e. {} m in "
                              "units {}): set the monomer size with 'set ... diameter'",
                       0.5 * Lsi, update->unit_style);
      else if (glob[1] * Lsi > RADIUS_SANE_MAX || -glob[0] * Lsi < RADIUS_SANE_MIN)
        error->warning(FLERR, "Pair dust/jkr: atom radii from {} to {} m are outside the range of dust monomers "
                              "({} to {} m); check 'set ... diameter' and the units",
                       -glob[0] * Lsi, glob[1] * Lsi, RADIUS_SANE_MIN, RADIUS_SANE_MAX);
    }
  }

  // history: a plain half list (not a size list, which would drop necks longer than the skin) with history
  neighbor->add_request(this, NeighConst::REQ_HISTORY);

  if (!fix_history) {
    auto *old = modify->get_fix_by_id(HISTORY_ID);
    if (old) {
      fix_history = dynamic_cast<FixNeighHistory *>(old);
    } else {
      // (fix NEIGH_HISTORY_DUST: exact restart files with a layout record, fix_neigh_history_dust.h)
      fix_history = dynamic_cast<FixNeighHistory *>(modify->replace_fix(
          HISTORY_DUMMY_ID, fmt::format("{} all NEIGH_HISTORY_DUST {}", HISTORY_ID, size_history), 1));
    }
    if (!fix_history) error->all(FLERR, "Pair style dust/jkr could not create its neighbor history fix");
    size_history_created = size_history;
  }
  fix_history->pair = this;
  check_history_restart();    // (the kk pair creates its history fix itself)
  // the history size is fixed when the fix is created; a changed pair_style creates a new pair
  if (size_history_created && size_history_created != size_history)
    error->all(FLERR, "Pair style dust/jkr: the damping or channel keywords changed the contact history layout since "
                      "the last run; give 'pair_style none' before redefining the pair style");

  fix_book = dynamic_cast<FixDustBook *>(modify->get_fix_by_id(BOOK_ID));
  if (!fix_book) fix_book = dynamic_cast<FixDustBook *>(modify->add_fix(fmt::format("{} all DUST/BOOK {}", BOOK_ID, (int) NBOOK)));
  if (!fix_book) error->all(FLERR, "Pair style dust/jkr could not create its energy book fix");
  // the shadow bookings of the tangential channels read the last step's total forces (CPU kernels; the Kokkos
  // styles do not book them)
  fix_last_force = nullptr;
  if (channels && shadow_mode && !kokkosable) {
    fix_last_force = dynamic_cast<FixDustLastForce *>(modify->get_fix_by_id(LAST_FORCE_ID));
    if (!fix_last_force)
      fix_last_force = dynamic_cast<FixDustLastForce *>(
          modify->add_fix(fmt::format("{} all DUST/LAST_FORCE", LAST_FORCE_ID)));
    if (!fix_last_force) error->all(FLERR, "Pair style dust/jkr could not create its last-force fix");
  }
  check_unmatched_restart_fixes();

  dt = update->dt;
  scan_periods();
  if (lmp->citeme) lmp->citeme->add(cite_dustagg);
}

/* ----------------------------------------------------------------------
   cutoff: the largest centre distance at which a contact still exists, r_i + r_j + delta_c(R)
   (delta_c grows with R, so the largest radii of the two types bound it)
------------------------------------------------------------------------- */

template <class Normal> double PairDustJKR::cut_for(int i, int j)
{
  const double ri = maxrad_cut[i], rj = maxrad_cut[j];
  if (ri <= 0.0 || rj <= 0.0) return ri + rj;
  const ContactScales sc = Normal::scales(reduced_radius(ri, rj), cmat(i, j));
  return ri + rj + sc.delta_c;
}

double PairDustJKR::init_one(int i, int j)
{
  if (setflag[i][j] == 0) {
    setflag[i][j] = 1;    // materials mix automatically; the table is already complete
  }
  return Registry::with_normal_law(normal_law, [&](auto n) { return cut_for<decltype(n)>(i, j); });
}

void PairDustJKR::reset_dt()
{
  dt = update->dt;
  // a timestep change (the timestep command between runs, fix dt/reset during one): the shortest period of the
  // contacts and walls found at init
  if (std::isfinite(period_min)) check_timestep(period_min, period_what);
}

/* ---------------------------------------------------------------------- */

void PairDustJKR::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  if (eflag_either) eng_tangential[0] = eng_tangential[1] = eng_tangential[2] = 0.0;
  // checks outside the contact loop: placement at the setup of a run, radii after each re-neighboring
  if (update->setupflag) check_overlaps(true);
  if (neighbor->ago == 0) check_radii_vs_cutoff();
  // the specialised kernel is chosen here, outside all loops, from the pair_style keywords
  dispatch_laws(normal_law, damping_law, rolling_law, events_mode, [&](auto n, auto d, auto r) {
    this->dispatch_channels<decltype(n), decltype(d), decltype(r)>();
  });
  for (int k = 0; k < NBOOK; ++k) pvector[k] = fix_book->book[k];
  if (nancheck == NANCHECK_EVERY || (nancheck == NANCHECK_ENERGY && eflag_either)) {
    check_finite();
    if (!update->setupflag) check_overlaps(false);
  }
}

template <class Normal, class Damping, class Rolling> void PairDustJKR::dispatch_channels()
{
  dispatch_channel_bits(channels, [&](auto ch) { dispatch_ev<Normal, Damping, Rolling, decltype(ch)::value>(); });
}

template <class Normal, class Damping, class Rolling, int CH> void PairDustJKR::dispatch_ev()
{
  const bool newton = (force->newton_pair != 0);
  if (evflag) {
    if (newton) eval<Normal, Damping, Rolling, CH, 1, 1>();
    else eval<Normal, Damping, Rolling, CH, 1, 0>();
  } else {
    if (newton) eval<Normal, Damping, Rolling, CH, 0, 1>();
    else eval<Normal, Damping, Rolling, CH, 0, 0>();
  }
}

// tangential stiffnesses and limits of a type pair for this contact's scales; elastic channels get infinite limits
TangentialParams PairDustJKR::tangential(int itype, int jtype, const ContactScales &sc)
{
  const TangentialMix &m = pair_tangential[itype * ntypes_plus1 + jtype];
  TangentialParams tp = tangential_params(sc, cmat(itype, jtype), m.xi_crit, m.rolling_mod, m.sliding_mod,
                                          m.twisting_mod, m.crit_sliding_mod, twist_stiffness,
                                          twisting_mode == CHANNEL_INELASTIC);
  return tp;
}

/* ----------------------------------------------------------------------
   The kernel: gather the inputs of each neighbor pair, call the core's evaluator pair_contact<Normal, Damping, CH>
   (dust_contact_core.h: events, normal force, damping, pointer corrections, torques, energy book), scatter the
   results.  History per contact: size_history doubles, tag-canonical and sign-tagged, so that the default
   negating transfer of fix NEIGH_HISTORY is exact in both newton modes (docs/design.md); the damping force
   depends on positions and history only, so a restart or a new 'run' continues it (to the order of the force
   sums, which a re-neighboring at setup changes: docs/pair_dust_jkr.rst, Restart info).
------------------------------------------------------------------------- */

template <class Normal, class Damping, class Rolling, int CH, int EVFLAG, int NEWTON_PAIR> void PairDustJKR::eval()
{
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  double **omega = atom->omega;
  double **torque = atom->torque;
  double *radius = atom->radius;
  double *rmass = atom->rmass;
  int *type = atom->type;
  tagint *tag = atom->tag;
  const int nlocal = atom->nlocal;
  const int ntp1 = atom->ntypes + 1;
  const bool history_update = (update->setupflag == 0);
  // the layout as a constant of the law and channels (layout_history's, from the law's index)
  constexpr ContactLayout layout = contact_layout(Registry::LawHistory<Damping>::value, CH);
  check_kernel_layout(layout);
  constexpr int nh = layout.size;
  constexpr bool POINTERS = (CH & (CH_ROLL | CH_SLIDE)) != 0;
  if (POINTERS) update_rotations();
  const double *rot = rotation;
  // the shadow bookings (CH != 0): the last step's total force and torque of owned and ghost atoms; with
  // 'shadow no' the same kernel books them with weight 0 (zero forces stand in: no store is kept)
  constexpr bool SHADOW = CH != 0;
  static const double zero_force[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  const double *flast = zero_force;    // with stride 0 every atom reads the zeros (no branch per contact)
  int fstride = 0;
  const double shadow_weight = (SHADOW && fix_last_force) ? 1.0 : 0.0;
  if (SHADOW && fix_last_force) {
    if (history_update) comm->forward_comm(fix_last_force);
    flast = fix_last_force->last;
    fstride = 6;
  }

  int *ilist = list->ilist;
  int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  int **firsttouch = fix_history->firstflag;
  double **firsthistory = fix_history->firstvalue;

  double book_acc[NBOOK] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  double eng_t[3] = {0.0, 0.0, 0.0};
  double pending = 0.0;    // [shadow] this step's new contacts, booked on the next step
  PairContactInput in;
  in.dt = dt;
  in.history_update = history_update;
  in.need_energy = EVFLAG && eflag_either;    // U_N is tallied only on energy steps
  PairContactResult res;

  // the per-atom arrays as flat blocks (LAMMPS allocates them contiguously): no row-pointer load per access
  const double *xf = x ? x[0] : nullptr, *vf = v ? v[0] : nullptr, *wf = (CH && omega) ? omega[0] : nullptr;
  double *ff = f ? f[0] : nullptr, *tf = (CH && torque) ? torque[0] : nullptr;

  for (int ii = 0; ii < list->inum; ii++) {
    const int i = ilist[ii];
    const double ri = radius[i];
    const double inv_mi = 1.0 / rmass[i];
    const int itype = type[i];
    const tagint tagi = tag[i];
    const double xi[3] = {xf[3 * i], xf[3 * i + 1], xf[3 * i + 2]};
    const double vi[3] = {vf[3 * i], vf[3 * i + 1], vf[3 * i + 2]};
    int *jlist = firstneigh[i];
    int *touch = firsttouch[i];
    double *allhistory = firsthistory[i];
    // the force and torque on i, summed over its row and added once
    double fi[3] = {0.0, 0.0, 0.0}, ti[3] = {0.0, 0.0, 0.0};

    for (int jj = 0; jj < numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      double *h = &allhistory[nh * jj];
      for (int k = 0; k < 3; ++k) in.dx[k] = xi[k] - xf[3 * j + k];
      const double rj = radius[j];
      const double radsum = ri + rj;
      if (h[0] == 0.0 && dot3(in.dx, in.dx) >= radsum * radsum) {    // no contact, none to be made
        touch[jj] = 0;
        continue;
      }
      if (dot3(in.dx, in.dx) == 0.0)    // no contact normal: NaN everywhere after this
        error->one(FLERR, "Pair dust/jkr: atoms {} and {} are at the same position (created twice?)", tagi,
                   tag[j]);
      const int jtype = type[j];
      const int ij = itype * ntp1 + jtype;
      // contact scales (a cube root) and tangential parameters depend only on the two radii and types
      ScaleCache &cache = scale_cache[ij];
      if (cache.ri != ri || cache.rj != rj) {
        cache.ri = ri;
        cache.rj = rj;
        cache.sc = Normal::scales(reduced_radius(ri, rj), pair_material[ij]);
        if (CH) cache.tp = tangential(itype, jtype, cache.sc);
      }
      const ContactScales &sc = cache.sc;
      const TangentialParams &tp = cache.tp;
      // canonical pair: a = the lower tag
      const tagint tagj = tag[j];
      in.s = (tagi < tagj) ? 1.0 : -1.0;
      const int a = (in.s > 0.0) ? i : j, b = (in.s > 0.0) ? j : i;
      for (int k = 0; k < 3; ++k) in.vij[k] = vi[k] - vf[3 * j + k];
      in.ra = (in.s > 0.0) ? ri : rj;
      in.rb = (in.s > 0.0) ? rj : ri;
      in.inv_mu = inv_mi + 1.0 / rmass[j];
      // with newton off an owned-ghost pair is computed on two ranks: each books half
      in.weight = (NEWTON_PAIR || j < nlocal) ? 1.0 : 0.5;
      if (POINTERS) {
        in.Ra = &rot[9 * a];
        in.Rb = &rot[9 * b];
      }
      if (CH) {
        in.wa = &wf[3 * a];
        in.wb = &wf[3 * b];
      }
      if (SHADOW) {
        in.Fa = &flast[fstride * a];
        in.Fb = &flast[fstride * b];
        in.ma = rmass[a];
        in.mb = rmass[b];
        in.shadow_weight = shadow_weight * in.weight;
      }

      pair_contact<Normal, Damping, CH, Rolling, SHADOW>(in, sc, pair_material[ij], tp, layout, h, res);

      for (int k = 0; k < NBOOK; ++k) book_acc[k] += res.book[k];
      if (SHADOW) pending += res.pending;
      // booked dissipation is never negative: a located JKR break whose whole entry is below zero was not resolved
      // by the step (break_total_entry; 0 for events step, whose entry holds its last window's error, and DMT)
      if (res.break_total < 0.0) unresolved_break(in, sc, res.break_total, tag[a], tag[b]);
      touch[jj] = res.touch ? 1 : 0;
      if (!res.touch) continue;
      for (int k = 0; k < 3; ++k) fi[k] += res.f_i[k];
      if (NEWTON_PAIR || j < nlocal)
        for (int k = 0; k < 3; ++k) ff[3 * j + k] -= res.f_i[k];
      if (CH) {
        for (int k = 0; k < 3; ++k) ti[k] += res.t_i[k];
        if (NEWTON_PAIR || j < nlocal)
          for (int k = 0; k < 3; ++k) tf[3 * j + k] += res.t_j[k];
        if (EVFLAG && eflag_either)
          for (int k = 0; k < 3; ++k) eng_t[k] += in.weight * res.u_tan[k];
      }
      if (EVFLAG)
        ev_tally_xyz(i, j, nlocal, NEWTON_PAIR,
                     eflag_either ? res.u_normal + res.u_tan[0] + res.u_tan[1] + res.u_tan[2] : 0.0, 0.0,
                     res.f_i[0], res.f_i[1], res.f_i[2], in.dx[0], in.dx[1], in.dx[2]);
    }
    for (int k = 0; k < 3; ++k) ff[3 * i + k] += fi[k];
    if (CH)
      for (int k = 0; k < 3; ++k) tf[3 * i + k] += ti[k];
  }
  double *book = fix_book->book;
  for (int k = 0; k < NBOOK; ++k) book[k] += book_acc[k];
  for (int k = 0; k < 3; ++k) eng_tangential[k] += eng_t[k];
  if (history_update) shadow_pending = pending;
}

/* ----------------------------------------------------------------------
   rotation matrices of all owned and ghost atoms from the quaternions of fix dust/orient (current after its
   pre_force communication): one quat_to_rotation per atom and step instead of two per contact
------------------------------------------------------------------------- */

void PairDustJKR::update_rotations()
{
  fix_orient->sync_host();
  double **quat = fix_orient->quat;
  const int nall = atom->nlocal + atom->nghost;
  if (nall > nmax_rotation) {
    nmax_rotation = atom->nmax > nall ? atom->nmax : nall;
    memory->destroy(rotation);
    memory->create(rotation, 9 * (bigint) nmax_rotation, "pair:rotation");
  }
  for (int i = 0; i < nall; ++i) quat_to_rotation(quat[i], &rotation[9 * (bigint) i]);
}

/* ----------------------------------------------------------------------
   contact state of the pair (i,j) from the neighbor history; hist_out gets i's row if found
------------------------------------------------------------------------- */

bool PairDustJKR::contact_flag(int i, int j, double **hist_out)
{
  *hist_out = nullptr;
  if (!list || !fix_history || !fix_history->firstvalue) return false;
  auto numneigh = [&](int a) { return list->numneigh[a]; };
  auto neigh = [&](int a, int jj) { return list->firstneigh[a][jj]; };
  auto hist = [&](int a, int jj) { return &fix_history->firstvalue[a][size_history * jj]; };
  return find_history(i, j, atom->nlocal, numneigh, neigh, hist, hist_out);
}

/* ----------------------------------------------------------------------
   live contacts from the half list and fix NEIGH_HISTORY's rows: flag h[0] != 0 (tag-canonical, sign-tagged)
------------------------------------------------------------------------- */

bool PairDustJKR::live_contacts(std::vector<int> &pairs)
{
  pairs.clear();
  if (!list || !fix_history || !fix_history->firstvalue || !list->ilist) return false;
  double **firsthistory = fix_history->firstvalue;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    const double *allhistory = firsthistory[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++)
      if (flag_is_contact(allhistory[size_history * jj])) {    // [events] not a row broken on the last step
        pairs.push_back(i);
        pairs.push_back(jlist[jj] & NEIGHMASK);
      }
  }
  return true;
}

/* ----------------------------------------------------------------------
   single(): energy U_N; fforce = F_n/r; svector = {in_contact, delta, a, F_n, |xi|, |zeta|, phi,
   max(| |n_1|-1 |, | |n_2|-1 |)} (the last: norm drift of the stored contact pointers, a diagnostic)
------------------------------------------------------------------------- */

double PairDustJKR::single(int i, int j, int itype, int jtype, double rsq, double /*factor_coul*/,
                           double /*factor_lj*/, double &fforce)
{
  fforce = 0.0;
  for (int k = 0; k < single_extra; ++k) svector[k] = 0.0;
  double *radius = atom->radius;
  const double r = sqrt(rsq);
  const double delta = radius[i] + radius[j] - r;
  double *h;
  bool in_contact = contact_flag(i, j, &h);
  const ContactMaterial &cm = cmat(itype, jtype);
  const double R = reduced_radius(radius[i], radius[j]);
  NormalState ns;
  bool keep;
  Registry::with_normal_law(normal_law, [&](auto n) {
    using Normal = decltype(n);
    const ContactScales sc = Normal::scales(R, cm);
    keep = in_contact ? Normal::keeps_contact(delta, sc) : (delta >= 0.0);
    ns = Normal::evaluate(delta, sc);
  });
  svector[1] = delta;
  if (!keep || r == 0.0) return 0.0;
  double fn = ns.force;
  if (damping_law != DAMPING_NONE) {
    double **x = atom->x, **v = atom->v;
    const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
    const double ddelta =
        -((v[i][0] - v[j][0]) * dx + (v[i][1] - v[j][1]) * dy + (v[i][2] - v[j][2]) * dz) / r;
    fn += Registry::with_damping_law(damping_law, [&](auto d) { return decltype(d)::force(ns.a, ddelta, cm); });
  }
  fforce = fn / r;
  svector[0] = 1.0;
  svector[2] = ns.a;
  svector[3] = fn;
  // tangential displacements |xi|, |zeta| and phi of an existing contact (docs: svector[4..6])
  if (h && in_contact && channels) {
    tagint *tag = atom->tag;
    double **x = atom->x;
    const double s = (tag[i] < tag[j]) ? 1.0 : -1.0;
    const int a = (s > 0.0) ? i : j, b = (s > 0.0) ? j : i;
    const double nab[3] = {(x[a][0] - x[b][0]) / r, (x[a][1] - x[b][1]) / r, (x[a][2] - x[b][2]) / r};
    // the history row found may be j's (then its sign is the opposite one)
    const double sh = (h[0] > 0.0) ? 1.0 : -1.0;
    if (channels & (CH_ROLL | CH_SLIDE)) {
      double n1[3], n2[3], xi[3], zeta[3];
      fix_orient->sync_host();
      double Aa[9], Ab[9];
      quat_to_rotation(fix_orient->quat[a], Aa);
      quat_to_rotation(fix_orient->quat[b], Ab);
      load_pointers(&h[off_ptr], sh, Aa, Ab, n1, n2);
      Registry::with_rolling_law(rolling_law, [&](auto rl) {
        decltype(rl)::displacement(n1, n2, nab, reduced_radius(radius[a], radius[b]), xi);
      });
      sliding_displacement(n1, n2, nab, radius[a], radius[b], zeta);
      svector[4] = sqrt(dot3(xi, xi));
      svector[5] = sqrt(dot3(zeta, zeta));
      // the lab-frame pointers are unit vectors: their norm error is the round-off of storage and rotation
      svector[7] = fmax(fabs(sqrt(dot3(n1, n1)) - 1.0), fabs(sqrt(dot3(n2, n2)) - 1.0));
    }
    if (channels & CH_TWIST) svector[6] = sh * h[off_twist];
  }
  return ns.energy;
}

/* ---------------------------------------------------------------------- */

double PairDustJKR::equilibrium_overlap(int itype, int jtype, double ri, double rj) const
{
  const ContactMaterial &m = pair_material[itype * ntypes_plus1 + jtype];
  const double R = reduced_radius(ri, rj);
  return Registry::with_normal_law(normal_law, [&](auto n) { return decltype(n)::scales(R, m).delta0; });
}

/* ---------------------------------------------------------------------- */

void *PairDustJKR::extract(const char *str, int &dim)
{
  dim = 0;
  if (strcmp(str, "dust_book") == 0 && fix_book) {
    dim = 1;
    fix_book->flush();    // the Kokkos styles' device shares
    return (void *) fix_book->book;
  }
  if (strcmp(str, "size_history") == 0) return (void *) &size_history;    // int: doubles per contact
  // contact scales per type pair (pair_dust_jkr_scales.cpp): double[ntypes+1][ntypes+1], from the last init
  for (int k = 0; k < NSCALES; ++k)
    if (strcmp(str, SCALE_NAMES[k]) == 0) {
      fill_scale_tables();
      dim = 2;
      return (void *) scale_tables[k];
    }
  return nullptr;
}

double PairDustJKR::memory_usage()
{
  return (double) pair_material.size() * sizeof(ContactMaterial) + (double) type_material.size() * sizeof(Material) +
      (double) pair_tangential.size() * sizeof(TangentialMix) + (double) scale_cache.size() * sizeof(ScaleCache) +
      9.0 * nmax_rotation * sizeof(double);
}

/* ----------------------------------------------------------------------
   restart: settings, then the per-type materials (run units)
------------------------------------------------------------------------- */

void PairDustJKR::write_restart_settings(FILE *fp)
{
  const int s[6] = {normal_law, damping_law, rolling_mode, sliding_mode, twisting_mode, twist_stiffness};
  fwrite(s, sizeof(int), 6, fp);
}

void PairDustJKR::read_restart_settings(FILE *fp)
{
  int s[6];
  if (comm->me == 0) utils::sfread(FLERR, s, sizeof(int), 6, fp, nullptr, error);
  MPI_Bcast(s, 6, MPI_INT, 0, world);
  if (s[0] < 0 || s[0] >= Registry::NNORMAL || s[1] < 0 || s[1] >= Registry::NDAMPING)
    error->all(FLERR, "Pair style dust/jkr: the restart file names normal law {} and damping law {}, which this "
               "build of DUSTAGG does not have (it has {} and {})", s[0], s[1], Registry::NNORMAL, Registry::NDAMPING);
  normal_law = s[0];
  damping_law = s[1];
  rolling_mode = s[2];
  sliding_mode = s[3];
  twisting_mode = s[4];
  twist_stiffness = s[5];
  layout_history();
}

void PairDustJKR::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  for (int t = 1; t <= atom->ntypes; ++t) {
    fwrite(&setflag[t][t], sizeof(int), 1, fp);
    const int len = (int) type_material[t].name.size() + 1;
    fwrite(&len, sizeof(int), 1, fp);
    fwrite(type_material[t].name.c_str(), sizeof(char), len, fp);
    double buf[MATERIAL_NDOUBLE];
    material_to_doubles(type_material[t], buf);
    fwrite(buf, sizeof(double), MATERIAL_NDOUBLE, fp);
  }
  // the contact history layout and the keywords it follows, checked when the history is read (magic first)
  int rec[DustHistoryLayout::NINT];
  history_layout().to_record(rec);
  fwrite(rec, sizeof(int), DustHistoryLayout::NINT, fp);
  // the event scheme, behind its own magic number (files without it: the default, located)
  const int ev[2] = {EVENTS_MAGIC, events_mode};
  fwrite(ev, sizeof(int), 2, fp);
  const int sh[2] = {SHADOW_MAGIC, shadow_mode};
  fwrite(sh, sizeof(int), 2, fp);
}

void PairDustJKR::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  for (int t = 1; t <= atom->ntypes; ++t) {
    int flag = 0, len = 0;
    double buf[MATERIAL_NDOUBLE];
    std::vector<char> name;
    if (comm->me == 0) {
      utils::sfread(FLERR, &flag, sizeof(int), 1, fp, nullptr, error);
      utils::sfread(FLERR, &len, sizeof(int), 1, fp, nullptr, error);
    }
    MPI_Bcast(&flag, 1, MPI_INT, 0, world);
    MPI_Bcast(&len, 1, MPI_INT, 0, world);
    name.resize(len > 0 ? len : 1, '\0');
    if (comm->me == 0) {
      utils::sfread(FLERR, name.data(), sizeof(char), len, fp, nullptr, error);
      utils::sfread(FLERR, buf, sizeof(double), MATERIAL_NDOUBLE, fp, nullptr, error);
    }
    MPI_Bcast(name.data(), len, MPI_CHAR, 0, world);
    MPI_Bcast(buf, MATERIAL_NDOUBLE, MPI_DOUBLE, 0, world);
    type_material[t] = material_from_doubles(std::string(name.data()), buf);
    for (int j = t; j <= atom->ntypes; ++j) setflag[t][j] = flag;
  }
  mix_all();
  // the layout record; files of earlier versions end here (the next int is LAMMPS's section flag: step back)
  int rec[DustHistoryLayout::NINT] = {0};
  if (comm->me == 0) {
    utils::sfread(FLERR, rec, sizeof(int), 1, fp, nullptr, error);
    if (rec[0] == DustHistoryLayout::MAGIC)
      utils::sfread(FLERR, rec + 1, sizeof(int), DustHistoryLayout::NINT - 1, fp, nullptr, error);
    else
      fseek(fp, -(long) sizeof(int), SEEK_CUR);
  }
  MPI_Bcast(rec, DustHistoryLayout::NINT, MPI_INT, 0, world);
  int ev[2] = {0, EVENTS_LOCATED}, sh[2] = {0, 1};
  if (comm->me == 0 && rec[0] == DustHistoryLayout::MAGIC) {
    utils::sfread(FLERR, ev, sizeof(int), 1, fp, nullptr, error);
    if (ev[0] == EVENTS_MAGIC) {
      utils::sfread(FLERR, ev + 1, sizeof(int), 1, fp, nullptr, error);
      // the shadow keyword (files of earlier versions end before it: the default, yes)
      utils::sfread(FLERR, sh, sizeof(int), 1, fp, nullptr, error);
      if (sh[0] == SHADOW_MAGIC) utils::sfread(FLERR, sh + 1, sizeof(int), 1, fp, nullptr, error);
      else {
        fseek(fp, -(long) sizeof(int), SEEK_CUR);
        sh[1] = 1;
      }
    } else {
      fseek(fp, -(long) sizeof(int), SEEK_CUR);
      ev[1] = EVENTS_LOCATED;
    }
  }
  MPI_Bcast(ev, 2, MPI_INT, 0, world);
  MPI_Bcast(sh, 2, MPI_INT, 0, world);
  events_mode = ev[1];
  shadow_mode = sh[1];
  restart_layout_rec.clear();
  if (rec[0] == DustHistoryLayout::MAGIC) restart_layout_rec.assign(rec, rec + DustHistoryLayout::NINT);
}

/* ----------------------------------------------------------------------
   restart checks: the history layout of the file, and restart state of DUSTAGG fixes left without a fix
------------------------------------------------------------------------- */

DustHistoryLayout PairDustJKR::history_layout() const
{
  DustHistoryLayout l;
  l.size = size_history;
  l.off_damp = off_damp;
  l.off_ptr = off_ptr;
  l.off_twist = off_twist;
  l.damping = damping_law;
  l.normal = normal_law;
  l.rolling = rolling_mode;
  l.sliding = sliding_mode;
  l.twisting = twisting_mode;
  return l;
}

// right after the history fix was created (and matched the restart file's per-atom records, if any): records of
// another layout were skipped by the fix; stop (or, with 'pair_modify restart_mismatch discard', warn)
void PairDustJKR::check_history_restart()
{
  auto *state = dynamic_cast<DustHistoryRestartState *>(fix_history);
  if (!state) return;
  int mine[2] = {state->nbad_records, state->nbad_contacts}, all[2] = {0, 0};
  MPI_Allreduce(mine, all, 2, MPI_INT, MPI_SUM, world);
  int fsize = -1;
  MPI_Allreduce(&state->file_size, &fsize, 1, MPI_INT, MPI_MAX, world);
  state->nbad_records = state->nbad_contacts = 0;
  if (all[1] == 0) return;
  DustHistoryLayout file;
  if (restart_layout_rec.size() == (size_t) DustHistoryLayout::NINT) {
    file.from_record(restart_layout_rec.data());
  } else {    // a file without the layout record (earlier versions): the record sizes tell the blocks
    file = DustHistoryLayout();
    file.size = fsize;
    file.off_damp = 1;
    file.off_ptr = (fsize == 5 || fsize == 6 || fsize >= 11) ? 5 : 1;
    file.off_twist = file.off_ptr + ((fsize == 7 || fsize == 8 || fsize >= 11) ? 6 : 0);
    file.damping = -1;
  }
  const int ncontact = all[1] / 2;    // each contact is stored with both of its atoms
  if (restart_mismatch == RESTART_MISMATCH_DISCARD) {
    error->warning(FLERR,
                   "Pair style dust/jkr: dropped the restart file's history of {} contacts ({}; the pair style "
                   "now needs {}): they re-form where delta >= 0, with fresh tangential springs",
                   ncontact, file.describe(), history_layout().describe());
    return;
  }
  error->all(FLERR,
             "Pair style dust/jkr: the damping or channel keywords changed the contact history layout since the "
             "restart file was written (file: {}; now: {}); give the pair_style keywords of the run that wrote it, "
             "or drop the history of its {} contacts with 'pair_modify restart_mismatch discard'",
             file.describe(), history_layout().describe(), ncontact);
}

namespace {
// The restart records of fixes that no fix has claimed yet; Modify keeps them (protected) until its next init().
// A pointer to a protected member formed through a derived class is the standard way to read them.
struct UnclaimedRestartFixes : public Modify {
  struct Entry {
    std::string id, style;
  };
  static std::vector<Entry> list(Modify *m)
  {
    std::vector<Entry> out;
    char **Modify::*gid = &UnclaimedRestartFixes::id_restart_global;
    char **Modify::*gstyle = &UnclaimedRestartFixes::style_restart_global;
    int *Modify::*gused = &UnclaimedRestartFixes::used_restart_global;
    char **Modify::*pid = &UnclaimedRestartFixes::id_restart_peratom;
    char **Modify::*pstyle = &UnclaimedRestartFixes::style_restart_peratom;
    int *Modify::*pused = &UnclaimedRestartFixes::used_restart_peratom;
    auto add = [&](const char *id, const char *style) {
      for (const auto &e : out)
        if (e.id == id && e.style == style) return;
      out.push_back({id, style});
    };
    for (int i = 0; i < m->nfix_restart_global; ++i)
      if (!(m->*gused)[i]) add((m->*gid)[i], (m->*gstyle)[i]);
    for (int i = 0; i < m->nfix_restart_peratom; ++i)
      if (!(m->*pused)[i]) add((m->*pid)[i], (m->*pstyle)[i]);
    return out;
  }
};
}    // namespace

// fix dust/orient and fix wall/dust state in the restart file that no fix of that ID and style took: Modify's next
// init() would drop it with a log line (identity quaternions under the stored pointers, lost wall contacts)
void PairDustJKR::check_unmatched_restart_fixes()
{
  for (const auto &e : UnclaimedRestartFixes::list(modify)) {
    const char *what = nullptr;
    if (e.style == "dust/orient")
      what = "the orientation of every atom, which the contact pointers are stored against (a fix dust/orient "
             "with another ID starts from identity quaternions)";
    else if (e.style == "wall/dust")
      what = "the wall positions and every wall contact";
    if (!what) continue;
    if (restart_mismatch == RESTART_MISMATCH_DISCARD) {
      error->warning(FLERR, "Pair style dust/jkr: the restart file's state of fix {} (style {}) is discarded: {}",
                     e.id, e.style, what);
      continue;
    }
    error->all(FLERR,
               "Pair style dust/jkr: the restart file holds the state of fix {} (style {}): {}; define 'fix {} "
               "<group> {} ...' with that ID before the first run (or other command that initializes the system), "
               "or discard that state with 'pair_modify restart_mismatch discard'",
               e.id, e.style, what, e.id, e.style);
  }
}

/* ----------------------------------------------------------------------
   pair_modify restart_mismatch error|discard (the other keywords go to Pair)
------------------------------------------------------------------------- */

void PairDustJKR::modify_params(int narg, char **arg)
{
  std::vector<char *> rest;
  for (int i = 0; i < narg; ++i) {
    if (strcmp(arg[i], "restart_mismatch") == 0) {
      if (i + 1 >= narg) utils::missing_cmd_args(FLERR, "pair_modify restart_mismatch", error);
      const std::string v = arg[++i];
      if (v == "error") restart_mismatch = RESTART_MISMATCH_ERROR;
      else if (v == "discard") restart_mismatch = RESTART_MISMATCH_DISCARD;
      else error->all(FLERR, "Pair_modify restart_mismatch '{}' unknown: use error or discard", v);
    } else {
      rest.push_back(arg[i]);
    }
  }
  if (!rest.empty() || narg == 0) Pair::modify_params((int) rest.size(), rest.data());
}
