// SPDX-License-Identifier: GPL-2.0-only
// Copyright (c) 2026 the DUSTAGG developers (LICENSE)
// The Kokkos styles (issue 5) against the CPU styles: pair dust/jkr/kk, fix dust/orient/kk and fix wall/dust/kk
// must reproduce pair dust/jkr, fix dust/orient and fix wall/dust per step (forces, torques, positions, velocities,
// angular velocities, quaternions), every energy channel, and the energy closure; restart files go both ways;
// under MPI (2 ranks, test kokkos_np2) atoms migrate with their history and orientations.  The Kokkos styles do not
// book the shadow terms of the tangential channels: the CPU styles run with 'shadow no' here.
// Runs only when the plugin was built with DUSTAGG_KOKKOS against a LAMMPS with KOKKOS; otherwise skipped.
#include "lammps_helpers.h"

#ifdef DUSTAGG_KOKKOS
#include "atom_vec.h"
#include "compute.h"
#include "fix_dust_orient_kokkos.h"
#include "fix_wall_dust_kokkos.h"
#include "modify.h"
#endif

#include <algorithm>
#include <functional>

using namespace DustTest;

namespace {
const Ice ice;

#ifdef DUSTAGG_KOKKOS
const std::vector<const char *> KK = {"-k", "on", "t", "2", "-sf", "kk", "-pk", "kokkos", "neigh", "half", "newton", "off"};

// per-atom quantities gathered in atom-ID order
struct State {
  std::vector<double> x, v, omega, f, torque, quat;
};

State gather_state(Lmp &L)
{
  State s;
  s.x = L.gather("x");
  s.v = L.gather("v");
  s.omega = L.gather("omega");
  s.f = L.gather("f");
  s.torque = L.gather("torque");
  s.quat.resize(4 * (size_t) L.lmp->atom->natoms);
  lammps_gather(L.lmp, "f_q", 1, 4, s.quat.data());
  return s;
}

struct Trace {
  std::vector<State> steps;          // per step over the traced window
  std::vector<double> energy;        // c_e[1..13] at the end
  std::vector<double> extra;         // further expressions at the end
  double closure = 0.0;              // max |E_tot(t) - E_tot(0)| over the whole run
  double scale = 0.0;                // initial kinetic energy (closure and energy scale)
  int migrated = 0;                  // atoms owned by another rank at the end than at the start
};

struct Spec {
  std::vector<std::string> scene;
  int pre = 100;      // steps after first contact before the traced window
  int traced = 100;   // steps traced one by one
  int after = 1000;   // steps after the window
  std::vector<std::string> extra;
};

// run the scene until the first contact (normal energy appears), then pre, traced (one by one), after
Trace run_trace(const Spec &sp, const std::vector<const char *> &args)
{
  Trace tr;
  Lmp L(MPI_COMM_WORLD, false, args);
  L.cmds(sp.scene);
  L.cmd("fix dusttest_fv all vector 1 c_e[6]");
  L.cmd("run 0 post no");
  tr.scale = L.equal("c_e[1]");
  std::vector<int> owned0(L.lmp->atom->tag, L.lmp->atom->tag + L.lmp->atom->nlocal);
  int k = 0;
  for (; k < 200 && L.equal("c_e[2]") == 0.0; ++k) L.cmd("run 10 post no");
  EXPECT_LT(k, 200) << "no contact";
  if (sp.pre) L.cmd("run " + std::to_string(sp.pre) + " post no");
  for (int step = 0; step < sp.traced; ++step) {
    L.cmd("run 1 post no");
    tr.steps.push_back(gather_state(L));
  }
  if (sp.after) L.cmd("run " + std::to_string(sp.after) + " post no");
  for (int e = 1; e <= 13; ++e) tr.energy.push_back(L.equal("c_e[" + std::to_string(e) + "]"));
  for (const auto &x : sp.extra) tr.extra.push_back(L.equal(x));
  int moved = 0;
  for (int i = 0; i < L.lmp->atom->nlocal; ++i)
    moved += std::find(owned0.begin(), owned0.end(), (int) L.lmp->atom->tag[i]) == owned0.end();
  MPI_Allreduce(&moved, &tr.migrated, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  const auto s = L.fix_series("dusttest_fv");
  for (double x : s) tr.closure = std::max(tr.closure, std::fabs(x - s.front()));
  return tr;
}

// largest |a - b| / max|a| over the window, for one quantity
double worst(const Trace &a, const Trace &b, std::vector<double> State::*q)
{
  double w = 0.0;
  EXPECT_EQ(a.steps.size(), b.steps.size());
  for (size_t s = 0; s < std::min(a.steps.size(), b.steps.size()); ++s) {
    const auto &va = a.steps[s].*q, &vb = b.steps[s].*q;
    double scale = 0.0;
    for (double x : va) scale = std::max(scale, std::fabs(x));
    if (scale == 0.0) continue;
    for (size_t i = 0; i < va.size(); ++i) w = std::max(w, std::fabs(va[i] - vb[i]) / scale);
  }
  return w;
}

// the acceptance of issue 5: per step <= 1e-10 relative, energies, closure within 10 %
void compare(const char *what, const Trace &cpu, const Trace &kk, double energy_tol = 1e-9)
{
  const std::pair<const char *, std::vector<double> State::*> q[] = {
      {"x", &State::x},         {"v", &State::v},           {"omega", &State::omega},
      {"f", &State::f},         {"torque", &State::torque}, {"quat", &State::quat}};
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0) printf("[ kokkos ] %s: max relative difference per step:", what);
  for (const auto &[name, ptr] : q) {
    const double w = worst(cpu, kk, ptr);
    EXPECT_LT(w, 1e-10) << what << " " << name;
    if (rank == 0) printf(" %s %.1e", name, w);
  }
  if (rank == 0) printf("\n");
  for (size_t e = 0; e < cpu.energy.size(); ++e)
    EXPECT_NEAR(kk.energy[e], cpu.energy[e], energy_tol * std::max(std::fabs(cpu.energy[e]), 1e-6 * cpu.scale))
        << what << " c_e[" << e + 1 << "]";
  for (size_t e = 0; e < cpu.extra.size(); ++e)
    EXPECT_NEAR(kk.extra[e], cpu.extra[e], energy_tol * std::max(std::fabs(cpu.extra[e]), 1e-30)) << what << " extra " << e;
  // inelastic events fired in the tangential channels (c_e[10..12]), so the closure is not round-off
  EXPECT_GT(cpu.energy[9] + cpu.energy[10] + cpu.energy[11], 0.0) << what;
  EXPECT_GT(cpu.closure, 0.0);
  EXPECT_NEAR(kk.closure / cpu.closure, 1.0, 0.1) << what;
  if (rank == 0) printf("[ kokkos ] %s: closure max |dE| / E_kin(0): cpu %.3e, kk %.3e\n", what, cpu.closure / cpu.scale,
         kk.closure / cpu.scale);
}

// two monomers: a glancing, spinning collision at half the sticking speed (they stick, then roll, slide, twist)
std::vector<std::string> two_monomers(const std::string &newton)
{
  const double dt = ice.period() / 100.0;
  auto l = two_monomer_setup(ice.r, ice.rho, 0.02 * ice.r, 0.5 * ice.v_stick(), dt, "dust/jkr shadow no", "ice_wada2007", newton);
  l.insert(l.end(), {"velocity a set " + num(0.25 * ice.v_stick()) + " 3.0 1.0 units box",
                     "set atom 1 omega 4e7 -3e7 2e7", "set atom 2 omega -1e7 2e7 0"});
  return l;
}

// two monomers in contact rolling on each other (counter-rotating about z) beyond the rolling limit
std::vector<std::string> rolling(const std::string &newton)
{
  const double dt = ice.period() / 100.0;
  auto l = two_monomer_setup(ice.r, ice.rho, -ice.scales().delta0, 0.0, dt, "dust/jkr shadow no", "ice_wada2007", newton);
  l.insert(l.end(), {"set atom 1 omega 0 0 3e7", "set atom 2 omega 0 0 -3e7"});
  return l;
}

// two clusters of n^3 ice monomers (simple cubic at the JKR equilibrium spacing), 2 v_s, offset and spinning
std::vector<std::string> clusters(int n, const std::string &newton, const std::string &boundary = "f f f",
                                  double drift = 0.0)
{
  const double a = 2.0 * ice.r - ice.scales().delta0;
  const double L = (n + 2) * a;
  std::vector<std::string> l = {"units si", "atom_style sphere", "atom_modify map array", "boundary " + boundary,
                                "newton " + newton, "comm_modify vel yes",
                                "region box block " + num(-2.2 * L) + " " + num(2.2 * L) + " " + num(-0.8 * L) + " " +
                                    num(0.8 * L) + " " + num(-0.8 * L) + " " + num(0.8 * L) + " units box",
                                "create_box 1 box"};
  const double h = 0.5 * (n - 1) * a;
  for (auto &c : cubic_block(n, n, n, a, -2 * h - 0.6 * a, -h + 0.21 * a, -h)) l.push_back(c);
  for (auto &c : cubic_block(n, n, n, a, 0.6 * a, -h - 0.21 * a, -h + 0.13 * a)) l.push_back(c);
  const int nc = n * n * n;
  const double v = 2.0 * ice.v_stick();
  for (const std::string &c :
       {"group g1 id 1:" + std::to_string(nc), "group g2 id " + std::to_string(nc + 1) + ":" + std::to_string(2 * nc),
        "set type 1 diameter " + num(2.0 * ice.r), "set type 1 density " + num(ice.rho),
        "velocity g1 set " + num(v + drift) + " " + num(0.3 * v) + " 0 units box",
        "velocity g2 set " + num(-v + drift) + " 0 " + num(0.2 * v) + " units box",
        std::string("set group g1 omega 0 0 3e6"), std::string("pair_style dust/jkr shadow no"),
        "pair_coeff * * " + potentials() + " ice_wada2007", std::string("neighbor 2e-8 bin"),
        std::string("neigh_modify delay 0 every 1 check yes"), std::string("fix nve all nve/sphere"),
        std::string("fix q all dust/orient"), "timestep " + num(ice.period() / 100.0),
        std::string("compute e all dust/energy"), std::string("thermo 0")})
    l.push_back(c);
  return l;
}

// a 27-monomer cluster, spinning, approaching the wall xlo (fix w) at 1.5 v_s
const std::string WALL_FIX = "fix w all wall/dust wall xlo ";
std::vector<std::string> wall_scene()
{
  const double a = 2.0 * ice.r - ice.scales().delta0;
  std::vector<std::string> l = {"units si", "atom_style sphere", "atom_modify map array", "boundary f f f",
                                "newton off", "comm_modify vel yes",
                                "region box block " + num(-6 * a) + " " + num(6 * a) + " " + num(-6 * a) + " " +
                                    num(6 * a) + " " + num(-6 * a) + " " + num(6 * a) + " units box",
                                "create_box 1 box"};
  for (auto &c : cubic_block(3, 3, 3, a, -4.0 * a + ice.r + 0.02 * ice.r, -a + 0.1 * a, -a)) l.push_back(c);
  for (const std::string &c :
       {"set type 1 diameter " + num(2.0 * ice.r), "set type 1 density " + num(ice.rho),
        "velocity all set " + num(-1.5 * ice.v_stick()) + " 2.0 0.5 units box", std::string("set group all omega 2e6 0 1e6"),
        std::string("pair_style dust/jkr shadow no"), "pair_coeff * * " + potentials() + " ice_wada2007",
        std::string("neighbor 2e-8 bin"), std::string("neigh_modify delay 0 every 1 check yes"),
        std::string("fix nve all nve/sphere"), std::string("fix q all dust/orient"),
        WALL_FIX + num(-4.0 * a), "timestep " + num(ice.period() / 100.0),
        std::string("compute e all dust/energy"), std::string("thermo 0")})
    l.push_back(c);
  return l;
}

// the wall scene in a box periodic along the wall plane (boundary f p p), the cluster sliding across the y boundary:
// wall contacts see positions unwrapped along the plane, as fix wall/dust does (a wrap must not kick the contact)
std::vector<std::string> wall_scene_periodic()
{
  const double a = 2.0 * ice.r - ice.scales().delta0;
  std::vector<std::string> l = wall_scene();
  for (auto &c : l) {
    if (c == "boundary f f f") c = "boundary f p p";
    // the top of the box just above the cluster's highest atoms (y = 1.1 a): at 2 m/s they cross it within the
    // run (1 nm; 0.04 a, 8 nm, was not reached), and re-neighboring on every step wraps them when they do (with
    // 'check yes' the 20 nm skin is not used up, so no image flag would change)
    if (c.rfind("region box", 0) == 0)
      c = "region box block " + num(-6 * a) + " " + num(6 * a) + " " + num(-6 * a) + " " + num(1.1 * a + 0.005 * a) +
          " " + num(-6 * a) + " " + num(6 * a) + " units box";
    if (c == "neigh_modify delay 0 every 1 check yes") c = "neigh_modify delay 0 every 1 check no";
  }
  for (const char *c : {"compute dusttest_im all property/atom iy", "variable dusttest_ay atom abs(c_dusttest_im)",
                        "compute dusttest_imr all reduce max v_dusttest_ay"})
    l.push_back(c);
  return l;
}
#endif

}    // namespace

#ifndef DUSTAGG_KOKKOS
#define KOKKOS_TEST(name) \
  TEST(KokkosTest, name) { GTEST_SKIP() << "skipped: no Kokkos build (configure with -D DUSTAGG_KOKKOS=ON against a LAMMPS with KOKKOS)"; } \
  [[maybe_unused]] static void name##_unused()
#else
#define KOKKOS_TEST(name) TEST(KokkosTest, name)
#endif

// two monomers colliding (CPU with newton on and off against kk, which needs newton off)
KOKKOS_TEST(TwoMonomerCollision)
{
#ifdef DUSTAGG_KOKKOS
  for (const char *newton : {"off", "on"}) {
    const Trace cpu = run_trace(Spec{two_monomers(newton)}, {});
    const Trace kk = run_trace(Spec{two_monomers("off")}, KK);
    compare((std::string("two monomers, cpu newton ") + newton).c_str(), cpu, kk);
  }
#endif
}

// the checks of the CPU style that the kk style runs as device reductions (the host names the atom where one
// fails): a non-finite state stops the run naming the atom and the step (an infinite force from another fix, found
// on the next step with nancheck every), and an atom inserted during a run larger than its type's cutoff radius
// stops the run (test_checks_lammps.cpp [9] and [10] for the CPU style)
KOKKOS_TEST(ChecksAsDeviceReductions)
{
#ifdef DUSTAGG_KOKKOS
  auto has = [](const std::string &text, const std::string &what) { return text.find(what) != std::string::npos; };
  {
    Lmp L(MPI_COMM_WORLD, false, KK);
    L.cmds(infinite_force_setup("every", "off"));
    const std::string msg = error_of(L, "run 20 post no");
    EXPECT_TRUE(has(msg, "non-finite state at step 5: atom 1 (position, velocity")) << msg;
  }
  {
    Lmp L(MPI_COMM_WORLD, false, KK);
    L.cmds(oversize_deposit_setup("off"));
    const std::string msg = error_of(L, "run 10 post no");
    EXPECT_TRUE(has(msg, "atom 2 of type 2 has radius 0.5, larger than the 0 that the neighbor cutoff")) << msg;
  }
  // the overlap check, a device reduction with the CPU style's error (test_checks_lammps, test_jkr_errors): at the
  // setup of a run, during one (3000 m/s head-on, nancheck every), and two atoms at one position
  {
    Lmp L(MPI_COMM_WORLD, false, KK);
    L.cmds(two_monomer_setup(ice.r, ice.rho, -1.2 * ice.r, 0.0, 1e-11, "dust/jkr shadow no", "ice_wada2007", "off"));
    const std::string msg = error_of(L, "run 0 post no");
    EXPECT_TRUE(has(msg, "atoms 1 and 2 overlap by 1.2 times the smaller radius")) << msg;
    EXPECT_TRUE(has(msg, "at the setup of the run")) << msg;
  }
  {
    Lmp L(MPI_COMM_WORLD, false, KK);
    L.cmds(two_monomer_setup(ice.r, ice.rho, 2e-10, 3000.0, 1e-12, "dust/jkr nancheck every shadow no", "ice_wada2007", "off"));
    const std::string msg = error_of(L, "run 100 post no");
    EXPECT_TRUE(has(msg, "atoms 1 and 2 overlap by 1.023 times the smaller radius at step 35")) << msg;
  }
  {
    Lmp L(MPI_COMM_WORLD, false, KK);
    auto l = two_monomer_setup(ice.r, ice.rho, 2e-9, 0.0, 1e-11, "dust/jkr shadow no", "ice_wada2007", "off");
    l.insert(l.begin() + 9, "create_atoms 1 single " + num(-ice.r - 1e-9) + " 0.0 0.0 units box");
    L.cmds(l);
    const std::string msg = error_of(L, "run 0 post no");
    EXPECT_TRUE(has(msg, "are at the same position (created twice?)")) << msg;
  }
#endif
}

KOKKOS_TEST(Rolling)
{
#ifdef DUSTAGG_KOKKOS
  Spec sp{rolling("off")};
  sp.pre = 0;
  const Trace cpu = run_trace(sp, {});
  const Trace kk = run_trace(sp, KK);
  compare("rolling", cpu, kk);
  EXPECT_GT(cpu.energy[9], 0.0);    // rolling dissipation
#endif
}

// two 27-monomer clusters: the first version's test, now with every per-atom quantity
KOKKOS_TEST(SmallClusters)
{
#ifdef DUSTAGG_KOKKOS
  Spec sp{clusters(3, "off")};
  const Trace cpu = run_trace(sp, {});
  const Trace kk = run_trace(sp, KK);
  compare("2 x 27 monomers", cpu, kk);
#endif
}

// compute pair's vector is the book (the dissipation channels; pair dust/jkr page).  The kk pair brings its device
// book to the host for it on energy steps only where a compute pair exists (without one, energy steps leave the
// book on the device until fix DUST/BOOK reads it): with one, the vector must be the CPU style's
KOKKOS_TEST(ComputePairReadsDeviceBook)
{
#ifdef DUSTAGG_KOKKOS
  Spec sp{clusters(3, "off")};
  sp.scene.push_back("compute P all pair dust/jkr");
  for (int k = 1; k <= DustAgg::Book::N; ++k) sp.extra.push_back("c_P[" + std::to_string(k) + "]");
  const Trace cpu = run_trace(sp, {});
  const Trace kk = run_trace(sp, KK);
  double booked = 0.0;
  for (size_t k = 0; k < cpu.extra.size(); ++k) {
    booked += std::fabs(cpu.extra[k]);
    // as the energies in compare(): relative 1e-9 (the book sums contacts in another order), floor 1e-6 E_kin(0)
    EXPECT_NEAR(kk.extra[k], cpu.extra[k], 1e-9 * std::max(std::fabs(cpu.extra[k]), 1e-6 * cpu.scale))
        << "c_P[" << k + 1 << "]";
  }
  EXPECT_GT(booked, 1e-3 * cpu.scale);    // the collision booked energy (creations, breaks, inelastic events)
#endif
}

// two 512-monomer clusters (1024 monomers), all channels, inelastic events
KOKKOS_TEST(LargeClusters)
{
#ifdef DUSTAGG_KOKKOS
  Spec sp{clusters(8, "off")};
  sp.after = 1500;
  const Trace cpu = run_trace(sp, {});
  const Trace kk = run_trace(sp, KK);
  // after the window the collision is chaotic: round-off grows, energies agree to 1e-6
  compare("2 x 512 monomers", cpu, kk, 1e-6);
#endif
}

// a spinning cluster hits a wall (fix wall/dust/kk against fix wall/dust), with the wall's output
KOKKOS_TEST(Wall)
{
#ifdef DUSTAGG_KOKKOS
  Spec sp{wall_scene()};
  sp.extra = {"f_w[1][1]", "f_w[1][2]", "f_w[1][4]"};
  const Trace cpu = run_trace(sp, {});
  const Trace kk = run_trace(sp, KK);
  compare("cluster on a wall", cpu, kk, 1e-8);
  EXPECT_GT(cpu.extra[2], 0.0);    // contacts with the wall at the end
#endif
}

// the wall moving towards the cluster (vel): its work (c_e[13], the trapezoid over each step, compute dust/energy
// page), which fix wall/dust/kk books on the device after each step's reduction, must be the CPU fix's
KOKKOS_TEST(MovingWallWork)
{
#ifdef DUSTAGG_KOKKOS
  Spec sp{wall_scene()};
  for (auto &c : sp.scene)
    if (c.rfind(WALL_FIX, 0) == 0) c += " vel " + num(0.5 * ice.v_stick()) + " 0 0";
  sp.extra = {"f_w[1][1]", "f_w[1][4]"};
  const Trace cpu = run_trace(sp, {});
  const Trace kk = run_trace(sp, KK);
  compare("cluster on a moving wall", cpu, kk, 1e-8);
  EXPECT_LT(cpu.energy[12], -1e-3 * cpu.scale);    // the wall put energy in (minus its work, negative)
#endif
}

// the same across a periodic boundary parallel to the wall (fix wall/dust/kk unwraps along the plane as the CPU fix)
KOKKOS_TEST(WallPeriodicAlongPlane)
{
#ifdef DUSTAGG_KOKKOS
  Spec sp{wall_scene_periodic()};
  sp.extra = {"f_w[1][1]", "f_w[1][2]", "f_w[1][4]", "c_dusttest_imr"};
  const Trace cpu = run_trace(sp, {});
  const Trace kk = run_trace(sp, KK);
  compare("cluster on a wall, periodic along the wall", cpu, kk, 1e-8);
  EXPECT_GT(cpu.extra[2], 0.0);    // contacts with the wall at the end
  EXPECT_GT(cpu.extra[3], 0.0);    // atoms were wrapped across the y boundary
#endif
}

// growing the per-atom arrays (more atoms or ghosts: atom->avec->grow calls the fixes' grow_arrays) keeps the rows
// where the modified flags say they are.  After steps the device copy is the current one; grow_arrays must not mark
// the host copy newer (on a GPU it is a fresh, zeroed mirror after DualView::resize, and the next device sync
// would overwrite the quaternions and wall history with zeros).  Where host and device share one memory space
// (OpenMP, Serial) a DualView has one copy and no flags, so the test needs a GPU build; on the GPU device
// bench/kokkos/kk_check.py's periodic scene (re-neighboring adds ghosts) shows the same as NaN energies.
KOKKOS_TEST(GrowKeepsDeviceRows)
{
#ifdef DUSTAGG_KOKKOS
  using DV = DAT::tdual_float_2d;
  if (std::is_same_v<DV::t_host::memory_space, DV::t_dev::memory_space>)
    GTEST_SKIP() << "skipped: host and device share memory in this Kokkos build (needs a GPU build)";
  Lmp L(MPI_COMM_WORLD, false, KK);
  L.cmds(wall_scene());
  L.cmd("run 50 post no");
  auto *q = L.lmp->modify->get_fix_by_id("q");
  auto *w = L.lmp->modify->get_fix_by_id("w");
  ASSERT_TRUE(q && q->kokkosable && w && w->kokkosable);
  auto &kq = static_cast<LAMMPS_NS::FixDustOrientKokkos<LMPDeviceType> *>(q)->k_quat;
  auto &kw = static_cast<LAMMPS_NS::FixWallDustKokkos<LMPDeviceType> *>(w)->k_whist;
  ASSERT_FALSE(kq.need_sync_device());
  ASSERT_FALSE(kw.need_sync_device());
  const int nlocal = L.lmp->atom->nlocal, nmax = L.lmp->atom->nmax;
  auto before_q = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), kq.d_view);
  auto before_w = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), kw.d_view);
  double wall_rows = 0.0;
  for (int i = 0; i < nlocal; ++i)
    for (int k = 0; k < (int) before_w.extent(1); ++k) wall_rows += std::fabs(before_w(i, k));
  EXPECT_GT(wall_rows, 0.0);    // the cluster touches the wall: there is history to lose
  L.lmp->atom->avec->grow(0);
  ASSERT_GT(L.lmp->atom->nmax, nmax);
  EXPECT_FALSE(kq.need_sync_device()) << "fix dust/orient/kk: grow_arrays marked the host copy newer";
  EXPECT_FALSE(kw.need_sync_device()) << "fix wall/dust/kk: grow_arrays marked the host copy newer";
  kq.sync_device();
  kw.sync_device();
  auto after_q = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), kq.d_view);
  auto after_w = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), kw.d_view);
  for (int i = 0; i < nlocal; ++i) {
    for (int k = 0; k < 4; ++k) EXPECT_EQ(after_q(i, k), before_q(i, k)) << "atom " << i;
    for (int k = 0; k < (int) before_w.extent(1); ++k) EXPECT_EQ(after_w(i, k), before_w(i, k)) << "atom " << i;
  }
  // and the host copy, read through the flags, holds the same rows
  kq.sync_host();
  for (int i = 0; i < nlocal; ++i)
    for (int k = 0; k < 4; ++k) EXPECT_EQ(kq.h_view(i, k), before_q(i, k)) << "atom " << i;
  L.cmd("run 20 post no");    // and the run goes on
#endif
}

// compute pair/local through single(): the kk pair looks the history up in host copies of its device list and
// history.  Two monomers at the equilibrium spacing, spinning, pulled apart at 0.49 v_s: the neck stretches
// (delta < 0 while the contact holds) and the pair rebounds; every value p1..p7 equals the CPU style's.
KOKKOS_TEST(PairLocalSeesStretchedContacts)
{
#ifdef DUSTAGG_KOKKOS
  int nprocs = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
  // on several ranks the monomers change rank in a run's setup, and LAMMPS 4Feb2025's NeighborKokkos does not mark
  // compute pair/local's occasional list stale at that re-neighboring (kokkos/README.md, known issues): there the
  // scene re-neighbors every step, which rebuilds the occasional list before each sample
  const double dt = ice.period() / 100.0;
  auto scene = two_monomer_setup(ice.r, ice.rho, -ice.scales().delta0, -0.98 * ice.v_stick(), dt, "dust/jkr shadow no",
                                 "ice_wada2007", "off");
  if (nprocs > 1) scene.push_back("neigh_modify delay 0 every 1 check no");
  scene.insert(scene.end(), {"set atom 1 omega 0 2e7 3e7", "set atom 2 omega 0 -1e7 0",
                             "compute pl all pair/local p1 p2 p3 p4 p5 p6 p7",
                             "compute pls all reduce sum c_pl[1] c_pl[2] c_pl[3] c_pl[4] c_pl[5] c_pl[6] c_pl[7] inputs local"});
  auto samples = [&](const std::vector<const char *> &args) {
    std::vector<std::vector<double>> out;
    Lmp L(MPI_COMM_WORLD, false, args);
    L.cmds(scene);
    for (int k = 0; k < 40; ++k) {
      L.cmd("run 5 post no");
      std::vector<double> row;
      for (int c = 1; c <= 7; ++c) row.push_back(L.equal("c_pls[" + std::to_string(c) + "]"));
      out.push_back(row);
    }
    return out;
  };
  const auto cpu = samples({}), kk = samples(KK);
  int stretched = 0;
  for (size_t k = 0; k < cpu.size(); ++k) {
    if (cpu[k][0] == 1.0 && cpu[k][1] < 0.0) ++stretched;
    for (int c = 0; c < 7; ++c)    // same trajectory to ~1e-15; 1e-9 of the value or of the scale (F_c for p4)
      EXPECT_NEAR(kk[k][c], cpu[k][c], 1e-9 * std::max(std::fabs(cpu[k][c]), c == 3 ? ice.scales().Fc : 1e-30))
          << "sample " << k << " p" << c + 1;
  }
  EXPECT_GT(stretched, 2);    // the scene has stretched contacts to see
#endif
}

// compute dust/aggregate and dust/fragment/atom read the live contacts through the kk pair's live_contacts() (host
// copies of the device list and history): two colliding 27-monomer clusters, sampled while contacts form, stretch
// and break, give the CPU styles' fragments and coordination numbers exactly, R_g and phi_g to round-off
KOKKOS_TEST(AggregateComputesSeeDeviceContacts)
{
#ifdef DUSTAGG_KOKKOS
  auto scene = clusters(3, "off");
  scene.push_back("compute agg all dust/aggregate");
  scene.push_back("compute frag all dust/fragment/atom");
  auto samples = [&](const std::vector<const char *> &args) {
    std::vector<std::vector<double>> out;
    Lmp L(MPI_COMM_WORLD, false, args);
    L.cmds(scene);
    for (int k = 0; k < 20; ++k) {
      L.cmd("run 100 post no");
      auto *c = L.lmp->modify->get_compute_by_id("agg");
      c->compute_vector();
      std::vector<double> row(c->vector, c->vector + c->size_vector);
      std::vector<double> pa(2 * (size_t) L.lmp->atom->natoms);
      L.lmp->modify->get_compute_by_id("frag")->compute_peratom();
      lammps_gather(L.lmp, "c_frag", 1, 2, pa.data());
      row.insert(row.end(), pa.begin(), pa.end());
      out.push_back(row);
    }
    return out;
  };
  const auto cpu = samples({}), kk = samples(KK);
  double contacts = 0;
  for (size_t k = 0; k < cpu.size(); ++k) {
    contacts = std::max(contacts, cpu[k][3]);
    for (size_t c = 0; c < cpu[k].size(); ++c)    // same trajectory to ~1e-15: counts exact, R_g to 1e-12
      EXPECT_NEAR(kk[k][c], cpu[k][c], (c == 1 || c == 2 || c == 6) ? 1e-9 * std::fabs(cpu[k][c]) : 0.0)
          << "sample " << k << " value " << c;
  }
  EXPECT_GT(contacts, 3.0);    // the clusters' contacts are seen (block coordination 4 plus the collision's)
#endif
}

// restart files: kk -> CPU and CPU -> kk continue the run as an uninterrupted CPU run does (a spinning, sliding
// contact; a cluster on a wall with wall history and wall restart data); CPU -> CPU is the control
KOKKOS_TEST(RestartBothWays)
{
#ifdef DUSTAGG_KOKKOS
  const std::string file = std::string(DUSTAGG_SCRATCH) + "/kokkos.restart";
  const double a = 2.0 * ice.r - ice.scales().delta0;
  for (int sc = 0; sc < 2; ++sc) {
    const auto scene = sc == 0 ? two_monomers("off") : wall_scene();
    const int n1 = sc == 0 ? 600 : 400, n2 = 600;
    std::vector<std::string> redefine = {"comm_modify vel yes", "neighbor 2e-8 bin",
                                         "neigh_modify delay 0 every 1 check yes", "fix nve all nve/sphere",
                                         "fix q all dust/orient"};
    if (sc == 1) redefine.push_back(WALL_FIX + num(-4.0 * a));
    redefine.insert(redefine.end(), {"compute e all dust/energy", "thermo 0"});
    auto finish = [&](Lmp &L) {
      State s = gather_state(L);
      std::vector<double> e;
      for (int k = 1; k <= 13; ++k) e.push_back(L.equal("c_e[" + std::to_string(k) + "]"));
      if (sc == 1) e.push_back(L.equal("f_w[1][1]"));
      return std::make_pair(s, e);
    };
    auto final_state = [&](const std::vector<const char *> &first, const std::vector<const char *> &second) {
      {
        Lmp L(MPI_COMM_WORLD, false, first);
        L.cmds(scene);
        L.cmd("run " + std::to_string(n1) + " post no");
        L.cmd("write_restart " + file);
      }
      Lmp L(MPI_COMM_WORLD, false, second);
      L.cmd("read_restart " + file);
      L.cmds(redefine);
      L.cmd("run " + std::to_string(n2) + " post no");
      return finish(L);
    };
    // reference: CPU without a restart (the same two runs)
    std::pair<State, std::vector<double>> ref;
    {
      Lmp L;
      L.cmds(scene);
      L.cmd("run " + std::to_string(n1) + " post no");
      L.cmd("run " + std::to_string(n2) + " post no");
      ref = finish(L);
    }
    const auto &eref = ref.second;
    EXPECT_GT(eref[9] + eref[10] + eref[11], 0.0);
    for (int dir = 0; dir < 3; ++dir) {
      const auto [s, e] = dir == 0 ? final_state(KK, {}) : dir == 1 ? final_state({}, KK) : final_state({}, {});
      const std::string what = std::string(sc == 0 ? "two monomers " : "wall ") +
                               (dir == 0 ? "kk -> cpu" : dir == 1 ? "cpu -> kk" : "cpu -> cpu");
      auto rel = [](const std::vector<double> &a, const std::vector<double> &b) {
        double scale = 0, w = 0;
        for (double x : a) scale = std::max(scale, std::fabs(x));
        for (size_t i = 0; i < a.size(); ++i) w = std::max(w, std::fabs(a[i] - b[i]) / scale);
        return w;
      };
      const double wx = rel(ref.first.x, s.x), wv = rel(ref.first.v, s.v), ww = rel(ref.first.omega, s.omega),
                   wq = rel(ref.first.quat, s.quat);
      EXPECT_LT(wx, 1e-12) << what;
      EXPECT_LT(wv, 1e-9) << what;
      EXPECT_LT(ww, 1e-9) << what;
      EXPECT_LT(wq, 1e-12) << what;
      for (size_t k = 0; k < e.size(); ++k)
        EXPECT_NEAR(e[k], eref[k], 1e-9 * std::max(std::fabs(eref[k]), 1e-6 * eref[0])) << what << " entry " << k;
      printf("[ kokkos ] restart %s: x %.1e v %.1e omega %.1e quat %.1e\n", what.c_str(), wx, wv, ww, wq);
    }
  }
#endif
}

// 2 MPI ranks (ctest kokkos_np2): clusters drifting through a periodic box cross the rank boundary, so atoms
// migrate with their contact history, orientations and wall-free state; kk against CPU on the same 2 ranks, with
// the Kokkos communication mode comm ('device': the fixes' Kokkos exchange, pack_exchange_kokkos; 'no': LAMMPS's
// classic host communication)
#ifdef DUSTAGG_KOKKOS
static void migration_check(const char *comm, const std::string &label)
{
  int nprocs = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
  const double a = 2.0 * ice.r - ice.scales().delta0;
  // a common drift of half the box length (4.4 (n + 2) a, clusters()) per run: every atom crosses a rank boundary
  const int nsteps = 3000;
  const double drift = 0.5 * 4.4 * 6 * a / (nsteps * ice.period() / 100.0);
  Spec sp{clusters(4, "off", "p p p", drift)};
  sp.after = nsteps;
  sp.extra = {"count(all)"};
  const Trace cpu = run_trace(sp, {});
  std::vector<const char *> kk = KK;
  // one thread per rank under MPI (a separate process: Kokkos is initialized once per process, with the
  // thread count of the first instance, so a single process keeps the count of the other tests)
  if (nprocs > 1) kk[3] = "1";
  kk.insert(kk.end(), {"comm", comm});
  const Trace kkt = run_trace(sp, kk);
  compare((label + (nprocs > 1 ? ", 2 ranks" : ", 1 rank")).c_str(), cpu, kkt, 1e-6);
  if (nprocs > 1) {
    EXPECT_GT(kkt.migrated, 64) << "most of the 128 atoms change rank";
    EXPECT_EQ(kkt.migrated, cpu.migrated);
  }
}
#endif

KOKKOS_TEST(MigrationAcrossRanks)
{
#ifdef DUSTAGG_KOKKOS
  migration_check("device", "migration");
#endif
}

// the classic communication, as GPU runs on several ranks without GPU-aware MPI use it: fix dust/orient/kk's host
// forward communication then carries quaternions and omega (on a GPU the classic atom communication leaves the
// ghosts' omega stale on the device; with OpenMP host and device share memory, so this checks the host path's
// packing, not that staleness)
KOKKOS_TEST(MigrationClassicComm)
{
#ifdef DUSTAGG_KOKKOS
  migration_check("no", "classic comm");
#endif
}

DUSTTEST_MPI_MAIN
