// SPDX-License-Identifier: GPL-2.0-only
// Copyright (c) 2026 the DUSTAGG developers (LICENSE)
// Run checks of pair dust/jkr and fix wall/dust (issue 12): the total-energy scalar, unresolved breaks, the time
// step, placement at setup, non-finite state, radii beyond the cutoff, the moment of inertia of discs, and the
// complete input decks of the docs.
#include "lammps_helpers.h"

#include "force.h"
#include "pair.h"

#include <fstream>
#include <iomanip>
#include <sstream>

using namespace DustTest;
using namespace DustAgg;

namespace {
const Ice ice;

// shortest contact period of two equal ice monomers: sliding with free rotation (docs/Howto_dust.rst table:
// T_fast = 5.46e-10 s for r = 0.1 micron)
constexpr double T_FAST_ICE = 5.46e-10;

std::string read_file(const std::string &path)
{
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string scratch(const std::string &name)
{
  return std::string(DUSTAGG_SCRATCH) + "/" + name;
}

// run lines with a log file; returns the log text and the error message (empty if none)
struct Outcome {
  std::string log, error;
};
Outcome run_logged(const std::string &name, const std::vector<std::string> &lines)
{
  const std::string log = scratch(name + ".log");
  Outcome o;
  {
    Lmp L;
    L.cmd("log " + log);
    try {
      L.cmds(lines);
    } catch (std::exception &e) {
      o.error = e.what();
    }
  }
  o.log = read_file(log);
  return o;
}

bool has(const std::string &text, const std::string &what)
{
  return text.find(what) != std::string::npos;
}
}    // namespace

// [5] the scalar of compute dust/energy is the total (element 6), not the wall work (element 13): a monomer pushed by
// a moving wall, so that the wall work is not zero
TEST(ChecksTest, EnergyScalarIsTheTotalWithMovingWall)
{
  Lmp L;
  L.cmds({"units si", "atom_style sphere", "atom_modify map array", "boundary f f f", "comm_modify vel yes",
          "region box block -2e-6 2e-6 -2e-6 2e-6 0 4e-6", "create_box 1 box",
          "create_atoms 1 single 0 0 " + num(ice.r + 1e-9) + " units box", "set type 1 diameter " + num(2 * ice.r),
          "set type 1 density 1000", "pair_style dust/jkr", "pair_coeff * * " + potentials() + " ice_wada2007",
          "neighbor 2e-8 bin", "fix nve all nve/sphere", "fix q all dust/orient",
          "fix w all wall/dust wall zlo 0.0 vel 0 0 2.0", "timestep 1e-11", "compute e all dust/energy",
          "thermo_style custom step c_e c_e[6] c_e[13]", "run 2000 post no"});
  const double total = L.equal("c_e[6]"), work = L.equal("c_e[13]"), scalar = L.equal("c_e");
  ASSERT_GT(std::fabs(work), 1e-3 * ice.e_hyst());    // the wall did work
  EXPECT_EQ(scalar, total);
  EXPECT_NE(scalar, work);
}

// [6] a break the step does not resolve stops the run: ice monomers at 1.5 v_s with dt = T_n/2 (dtcheck warn) cross
// the contact in two steps and would leave 5.8 times faster than they came (the break's whole entry -55 E_hyst).
// A head-on impact at 1000 m/s with the README step T_fast/50 jumps 12.8 delta_c per step at the break: the break
// step's share of the entry is negative (-4.2 E_hyst; the run stopped on it before), the second half-kick of the
// located break force on the next step makes the whole entry +3.5 E_hyst, and the run goes on.  With a step that
// resolves the break (dt u = delta_c/4) the entry is close to E_hyst
TEST(ChecksTest, UnresolvedBreakStopsAndFastBreakRuns)
{
  auto l = two_monomer_setup(ice.r, ice.rho, 2e-10, 1.5 * ice.v_stick(), 0.5 * ice.period(), "dust/jkr dtcheck warn",
                             "ice_wada2007");
  l.push_back("neighbor 1e-7 bin");    // the pair stays in the neighbor list through the step that jumps past -delta_c
  l.push_back("run 10 post no");
  expect_error(l, "broke at step 2 with a negative booked energy");

  const double v = 1000.0;
  {
    Lmp L;
    L.cmds(two_monomer_setup(ice.r, ice.rho, 2e-10, v, 1.08e-11, "dust/jkr", "ice_wada2007"));
    L.cmd("run 40 post no");
    ASSERT_GT(L.equal("v_vr"), 0.99 * v);    // separated
    // the book of the located break is the adhesion loss (the jump of the modified energy) also at 12.8 delta_c
    // per step; the step's error shows in the closure instead (measured 0.77 E_hyst, 2.7e-5 of E_kin)
    EXPECT_NEAR(L.equal("c_e[3]") / ice.e_hyst(), 1.0, 1e-6);
  }

  const double dt = 0.25 * ice.scales().delta_c / v;
  Lmp L;
  L.cmds(two_monomer_setup(ice.r, ice.rho, 2e-10, v, dt, "dust/jkr", "ice_wada2007"));
  L.cmd("run " + std::to_string((int) (8e-10 / dt)) + " post no");
  ASSERT_GT(L.equal("v_vr"), 0.99 * v);    // separated
  // the break books the adhesion loss E_hyst (to the 6 digits of E_hyst; with the step's works alone it was
  // E_hyst to O(dt u/delta_c), 25 % here)
  EXPECT_NEAR(L.equal("c_e[3]") / ice.e_hyst(), 1.0, 1e-6);
}

// A live contact whose two atoms one step moves apart by more than the neighbor skin leaves the list at the
// re-neighboring before the pair sees it break: fix NEIGH_HISTORY would drop its row and the book would miss the
// break (U_N(-delta_c)) silently.  The history fix stops the run naming the two atoms (fix_neigh_history_dust.h).
// Two bound ice monomers (delta0) pulled apart at 5 delta_c per step (dt = T_n/50) with a skin of 0.2 delta_c:
// the pair leaves the list in one step; with a skin of 50 delta_c the pair sees the break and books it.  A contact
// whose atom is moved away between runs is not checked (docs/pair_dust_jkr.rst, Checks).
TEST(ChecksTest, ContactLeavingTheNeighborListInOneStepStops)
{
  const auto sc = ice.scales();
  const double dt = ice.period() / 50.0, v = 5.0 * sc.delta_c / dt;
  auto lines = [&](double skin) {
    auto l = two_monomer_setup(ice.r, ice.rho, -sc.delta0, -v, dt, "dust/jkr", "ice_wada2007");
    l.push_back("neighbor " + num(skin) + " bin");
    return l;
  };
  auto l = lines(0.2 * sc.delta_c);
  l.push_back("run 5 post no");
  expect_error(l, "Pair dust/jkr: the contact of atoms 1 and 2 left the neighbor cutoff");

  {
    Lmp L;
    L.cmds(lines(50.0 * sc.delta_c));
    L.cmds({"thermo 0", "run 0 post no"});
    const double e0 = L.equal("c_e[6]");
    L.cmd("run 5 post no");
    printf("[ checks ] torn apart at %.3g m/s: breaking entry %.6f E_hyst, separation %.3g delta_c, closure %.3g of "
           "the kinetic energy\n", v, L.equal("c_e[3]") / ice.e_hyst(), (L.equal("v_sep") - 2 * ice.r) / sc.delta_c,
           std::fabs(L.equal("c_e[6]") - e0) / L.equal("c_e[1]"));
    EXPECT_GT(L.equal("v_sep"), 2.0 * ice.r + 10.0 * sc.delta_c);    // apart
    EXPECT_NEAR(L.equal("c_e[3]"), ice.e_hyst(), 1e-6 * ice.e_hyst());    // the break, booked (E_hyst to 6 digits)
    // E_tot(0) holds the start state's velocity-Verlet fluctuation E - H~ ~ (omega dt)^2/12 of its kinetic energy
    // (T_n/50; measured 2.6e-3), which the break leaves behind
    EXPECT_LT(std::fabs(L.equal("c_e[6]") - e0), 5e-3 * L.equal("c_e[1]"));
  }

  // a contact whose atom is moved away between runs (displace_atoms) is not checked: the next run goes on
  Lmp M;
  M.cmds(two_monomer_setup(ice.r, ice.rho, -sc.delta0, 0.0, dt, "dust/jkr", "ice_wada2007"));
  M.cmds({"thermo 0", "run 2 post no", "displace_atoms b move 1e-6 0 0 units box", "run 5 post no"});
  EXPECT_GT(M.equal("v_sep"), 2.0 * ice.r + 5e-7);
}

// [6] the same at a wall (500 m/s: the break is not resolved), and an impact so fast (1000 m/s) that the atom's
// centre reaches the wall's plane; between pairs, an overlap beyond the radius during a run (3000 m/s) stops on the
// next checked step
TEST(ChecksTest, UnresolvedWallBreakAndOverlapBeyondRadius)
{
  auto wall = [](double v, double dt = 1.09e-11, const std::string &skin = "2e-8") {
    return std::vector<std::string>{"units si", "atom_style sphere", "atom_modify map array", "boundary f f f",
                                    "comm_modify vel yes", "region box block -2e-6 2e-6 -2e-6 2e-6 -1e-6 4e-6",
                                    "create_box 1 box", "create_atoms 1 single 0 0 1.002e-7 units box",
                                    "set type 1 diameter 2e-7", "set type 1 density 1000",
                                    "velocity all set 0 0 " + num(-v) + " units box", "pair_style dust/jkr dtcheck warn",
                                    "pair_coeff * * " + potentials() + " ice_wada2007", "neighbor " + skin + " bin",
                                    "fix nve all nve/sphere", "fix q all dust/orient",
                                    "fix w all wall/dust wall zlo 0.0", "timestep " + num(dt),
                                    "compute e all dust/energy", "thermo 0", "run 60 post no"};
  };
  // dt = T_n/2 (of the pair) at 8.9 m/s: the monomer crosses the contact in two steps and would leave at 32 m/s
  // (the break's whole entry -20.8 F_c,w delta_c,w; the skin keeps the wall within the neighbor cutoff)
  expect_error(wall(8.9, 0.5 * ice.period(), "1e-7"),
               "Fix wall/dust w: the contact of atom 1 with wall 1 broke at step 2 with a negative");
  {
    // 500 m/s at 1.09e-11 s: the break step's share is negative (the run stopped on it before), the whole entry with
    // the located break force's second half-kick positive: the run goes on
    Lmp L;
    L.cmds(wall(500.0));
    EXPECT_GT(L.equal("vz[1]"), 0.99 * 500.0);
    EXPECT_GT(L.equal("c_e[3]"), 0.0);
  }
  expect_error(wall(1000.0), "Fix wall/dust w: atom 1 reached the plane of wall 1 at step 13");

  auto l = two_monomer_setup(ice.r, ice.rho, 2e-10, 3000.0, 1e-12, "dust/jkr nancheck every", "ice_wada2007");
  l.push_back("run 100 post no");
  expect_error(l, "atoms 1 and 2 overlap by 1.023 times the smaller radius at step 35");
}

// [7] time step: the log gives the shortest period (T_fast of the docs' table) and the advice; above T/50 a warning,
// above T/5 an error; dtcheck warn and off override; a timestep command between runs is checked at once
TEST(ChecksTest, TimestepRuleWarningAndLimit)
{
  auto scene = [](double dt, const std::string &ps = "dust/jkr") {
    auto l = two_monomer_setup(ice.r, ice.rho, 2e-9, 0.0, dt, ps, "ice_wada2007");
    l.push_back("run 1 post no");
    return l;
  };
  // below the rule: the advice, no warning
  Outcome o = run_logged("dt_ok", scene(T_FAST_ICE / 60));
  EXPECT_EQ(o.error, "");
  const auto at = o.log.find("DUSTAGG: shortest contact period T = ");
  ASSERT_NE(at, std::string::npos) << o.log;
  const double T = std::stod(o.log.substr(at + 37, 20));
  EXPECT_NEAR(T / T_FAST_ICE, 1.0, 1e-3);    // the table's 3 digits
  EXPECT_TRUE(has(o.log, "(sliding mode of a contact of types 1 and 1"));
  EXPECT_FALSE(has(o.log, "WARNING"));

  o = run_logged("dt_warn", scene(T_FAST_ICE / 30));
  EXPECT_EQ(o.error, "");
  EXPECT_TRUE(has(o.log, "WARNING: Pair dust/jkr: timestep")) << o.log;
  EXPECT_TRUE(has(o.log, "above the recommended T/50"));

  o = run_logged("dt_error", scene(T_FAST_ICE / 4));
  EXPECT_TRUE(has(o.error, "above the limit T/5")) << o.error;
  EXPECT_TRUE(has(o.error, "dtcheck warn"));

  // a run of 0 steps (e.g. to evaluate computes before the time step is set) uses no step: a warning only
  auto zero = two_monomer_setup(ice.r, ice.rho, 2e-9, 0.0, T_FAST_ICE / 4, "dust/jkr", "ice_wada2007");
  zero.push_back("run 0 post no");
  o = run_logged("dt_run0", zero);
  EXPECT_EQ(o.error, "");
  EXPECT_TRUE(has(o.log, "a run of 0 steps or a minimization uses no time step")) << o.log;
  zero.push_back("run 1 post no");
  o = run_logged("dt_run0_then1", zero);
  EXPECT_TRUE(has(o.error, "above the limit T/5")) << o.error;

  o = run_logged("dt_override", scene(T_FAST_ICE / 4, "dust/jkr dtcheck warn"));
  EXPECT_EQ(o.error, "");
  EXPECT_TRUE(has(o.log, "running anyway (dtcheck warn)"));

  o = run_logged("dt_off", scene(T_FAST_ICE / 4, "dust/jkr dtcheck off"));
  EXPECT_EQ(o.error, "");
  EXPECT_FALSE(has(o.log, "WARNING"));

  // normal channel only: the normal period T_n = 1.22e-9 s (docs' table) is the shortest one
  o = run_logged("dt_normal", scene(T_FAST_ICE / 4, "dust/jkr rolling no sliding no twisting no"));
  EXPECT_EQ(o.error, "");
  EXPECT_TRUE(has(o.log, "shortest contact period T = 1.22")) << o.log;

  // a timestep change after a run (Pair::reset_dt) is checked when it is given
  auto l = scene(T_FAST_ICE / 60);
  l.push_back("timestep " + num(T_FAST_ICE / 4));
  o = run_logged("dt_reset", l);
  EXPECT_TRUE(has(o.error, "above the limit T/5")) << o.error;
}

// [7] the existing scenes of the test suite run below the hard limit (they pass with the default dtcheck error);
// a wall of a stiffer material has a shorter period than the ice pairs and sets the advice
TEST(ChecksTest, TimestepWallPeriod)
{
  auto l = two_monomer_setup(ice.r, ice.rho, 2e-9, 0.0, T_FAST_ICE / 60, "dust/jkr", "ice_wada2007");
  l.push_back("fix w all wall/dust wall ylo -1e-6 material " + potentials() + " quartz_wada2007");
  l.push_back("run 0 post no");
  Outcome o = run_logged("dt_wall", l);
  EXPECT_EQ(o.error, "");
  EXPECT_TRUE(has(o.log, "mode of fix w wall 1 with type 1")) << o.log;
}

// [8] placement at setup: overlap beyond 10 delta0 warns, beyond the radius stops, an atom behind a wall stops,
// LAMMPS's default radius 0.5 warns
TEST(ChecksTest, OverlapsAndPlacementAtSetup)
{
  const double d0 = ice.scales().delta0;
  Outcome o = run_logged("ov_warn", [&] {
    auto l = two_monomer_setup(ice.r, ice.rho, -15 * d0, 0.0, 1e-11, "dust/jkr", "ice_wada2007");
    l.push_back("run 0 post no");
    return l;
  }());
  EXPECT_EQ(o.error, "");
  EXPECT_TRUE(has(o.log, "1 pair(s) overlap by more than 10 delta0")) << o.log;
  EXPECT_TRUE(has(o.log, "atoms 1 and 2, 15 delta0"));

  // a contact at equilibrium (delta0) is not reported
  o = run_logged("ov_eq", [&] {
    auto l = two_monomer_setup(ice.r, ice.rho, -d0, 0.0, 1e-11, "dust/jkr", "ice_wada2007");
    l.push_back("run 0 post no");
    return l;
  }());
  EXPECT_FALSE(has(o.log, "WARNING")) << o.log;

  auto l = two_monomer_setup(ice.r, ice.rho, -1.2 * ice.r, 0.0, 1e-11, "dust/jkr", "ice_wada2007");
  l.push_back("run 0 post no");
  expect_error(l, "atoms 1 and 2 overlap by 1.2 times the smaller radius");

  // an atom below a zlo wall (its centre behind the plane)
  l = two_monomer_setup(ice.r, ice.rho, 2e-9, 0.0, 1e-11, "dust/jkr", "ice_wada2007");
  l.push_back("fix w all wall/dust wall xlo -5e-8");
  l.push_back("run 0 post no");
  expect_error(l, "Fix wall/dust w: atom 1 is behind wall 1");
  // touching the wall is fine
  l = two_monomer_setup(ice.r, ice.rho, 2e-9, 0.0, 1e-11, "dust/jkr", "ice_wada2007");
  l.push_back("fix w all wall/dust wall xlo " + num(-2 * ice.r - 1e-9));
  l.push_back("run 0 post no");
  {
    Lmp L;
    EXPECT_NO_THROW(L.cmds(l));
  }

  // no 'set ... diameter': LAMMPS's default diameter 1 (0.5 m in SI); the placement error follows
  o = run_logged("ov_default", {"units si", "atom_style sphere", "boundary f f f", "comm_modify vel yes",
                                "region box block -2 2 -2 2 -2 2", "create_box 1 box",
                                "create_atoms 1 single -1.5 0 0 units box", "create_atoms 1 single 1.5 0 0 units box",
                                "pair_style dust/jkr", "pair_coeff * * " + potentials() + " ice_wada2007",
                                "fix nve all nve/sphere", "fix q all dust/orient", "timestep 1e-3", "run 0 post no"});
  EXPECT_TRUE(has(o.log, "atoms with radius 0.5 (LAMMPS's default diameter 1.0")) << o.log;
}

// [9] non-finite state stops the run naming the atom and the step: a NaN velocity (at the setup, an energy step), a
// NaN quaternion, and an infinite force from another fix, found on the next energy step or, with nancheck every, on
// the next step
TEST(ChecksTest, NonFiniteStateStops)
{
  {
    Lmp L;
    L.cmds(two_monomer_setup(ice.r, ice.rho, 2e-9, 1.0, 1e-11, "dust/jkr", "ice_wada2007"));
    L.cmd("run 0 post no");
    L.lmp->atom->v[L.lmp->atom->map(2)][1] = NAN;
    std::string msg;
    try {
      L.cmd("run 10 post no");
    } catch (std::exception &e) {
      msg = e.what();
    }
    EXPECT_TRUE(has(msg, "non-finite state at step 0: atom 2 (velocity)")) << msg;
  }
  {
    Lmp L;
    L.cmds(two_monomer_setup(ice.r, ice.rho, 2e-9, 1.0, 1e-11, "dust/jkr", "ice_wada2007"));
    L.cmd("run 0 post no");
    int dim = 0;
    auto **quat = (double **) L.lmp->modify->get_fix_by_id("q")->extract("quat", dim);
    ASSERT_NE(quat, nullptr);
    quat[L.lmp->atom->map(1)][2] = INFINITY;
    std::string msg;
    try {
      L.cmd("run 10 post no");
    } catch (std::exception &e) {
      msg = e.what();
    }
    EXPECT_TRUE(has(msg, "atom 1 (quaternion)")) << msg;
  }
  // an infinite force from step 4 on: v is infinite after step 4; no re-neighboring (which would stop on the
  // coordinates) within the run
  for (const std::string mode : {"energy", "every"}) {
    Lmp L;
    auto l = infinite_force_setup(mode);
    l.push_back("thermo 100");
    L.cmds(l);
    std::string msg;
    try {
      L.cmd("run 20 post no");
    } catch (std::exception &e) {
      msg = e.what();
    }
    // every: the first step after the bad kick, 5; energy: an energy step after it, at the latest the last step of
    // the run (20; whether fix addforce asks for energy on every step depends on the LAMMPS version)
    const auto at = msg.find("non-finite state at step ");
    ASSERT_NE(at, std::string::npos) << mode << ": " << msg;
    const int step = std::stoi(msg.substr(at + 25));
    if (mode == "every") EXPECT_EQ(step, 5);
    else EXPECT_TRUE(step >= 5 && step <= 20) << step;
    EXPECT_TRUE(has(msg, ": atom 1 (position, velocity")) << mode << ": " << msg;
  }
}

// [10] a type without atoms at the first run: an atom of it added between runs gets its cutoff at the next init
// and makes contact; one inserted during a run larger than its type's cutoff radius stops the run; maxradius sets
// the cutoff of an empty type
TEST(ChecksTest, CutoffOfTypesWithoutAtoms)
{
  const std::vector<std::string> two_types = two_types_setup();
  {
    Lmp L;
    L.cmds(two_types);
    L.cmds({"pair_style dust/jkr", "pair_coeff * * " + potentials() + " ice_wada2007 ice_wada2007",
            "neighbor 2e-8 bin", "neigh_modify delay 0 every 1 check yes", "fix nve all nve/sphere",
            "fix q all dust/orient", "timestep 1e-11", "compute e all dust/energy", "thermo_style custom step c_e",
            "run 10 post no", "create_atoms 2 single " + num(3 * ice.r + 5e-9) + " 0 0 units box",
            "set type 2 diameter " + num(4 * ice.r), "set type 2 density 1000", "group new type 2",
            "velocity new set -1.0 0 0 units box", "variable gap equal x[2]-x[1]-" + num(3 * ice.r),
            "fix fv all vector 1 v_gap", "run 2000 post no"});
    const auto gap = L.fix_series("fv");
    // they touch after 5e-9 m at 1 m/s (500 steps) and stay near contact; without a contact the gap would reach
    // -1.5e-8 m
    double gmin = 1.0;
    for (double g : gap) gmin = std::min(gmin, g);
    EXPECT_LT(gmin, 0.0);
    EXPECT_GT(gmin, -0.1 * ice.r);
  }
  {
    // fix deposit inserts atoms with LAMMPS's default radius 0.5 during the run
    Lmp L;
    L.cmds(oversize_deposit_setup());
    std::string msg;
    try {
      L.cmd("run 10 post no");
    } catch (std::exception &e) {
      msg = e.what();
    }
    EXPECT_TRUE(has(msg, "atom 2 of type 2 has radius 0.5, larger than the 0 that the neighbor cutoff")) << msg;
    EXPECT_TRUE(has(msg, "maxradius 2 R"));
  }
  {
    Lmp L;
    L.cmds(two_types);
    L.cmds({"pair_style dust/jkr maxradius 2 3e-7", "pair_coeff * * " + potentials() + " ice_wada2007 ice_wada2007",
            "neighbor 2e-8 bin", "fix nve all nve/sphere", "fix q all dust/orient", "timestep 1e-11",
            "run 0 post no"});
    // the cutoff of types 2-2 spans two 3e-7 spheres and their delta_c
    EXPECT_GT(L.lmp->force->pair->cutforce, 6e-7);
  }
}

// [11d] in 2d with fix nve/sphere disc, the rotational energy uses I = m r^2/2: a spinning disc in contact with a
// free one (elastic rolling and sliding exchange rotation and translation) keeps the total to O(dt^2)
TEST(ChecksTest, DiscInertiaIn2d)
{
  Lmp L;
  const double d0 = ice.scales().delta0;
  L.cmds({"units si", "dimension 2", "atom_style sphere", "atom_modify map array", "boundary f f p",
          "comm_modify vel yes", "region box block -2e-6 2e-6 -2e-6 2e-6 -1e-7 1e-7", "create_box 1 box",
          "create_atoms 1 single " + num(-ice.r + 0.5 * d0) + " 0 0 units box",
          "create_atoms 1 single " + num(ice.r - 0.5 * d0) + " 0 0 units box", "set type 1 diameter " + num(2 * ice.r),
          "set type 1 density 1000", "set atom 1 omega 0 0 2e6",
          "pair_style dust/jkr rolling elastic sliding elastic twisting elastic",
          "pair_coeff * * " + potentials() + " ice_wada2007", "neighbor 2e-8 bin", "fix nve all nve/sphere disc",
          "fix q all dust/orient", "timestep " + num(T_FAST_ICE / 100), "compute e all dust/energy", "thermo 0"});
  L.cmd("run 0 post no");
  const double e_rot = L.equal("c_e[1]");
  const Closure c = closure_series(L, 4000);
  // velocity Verlet at T_fast/100: ~1e-3 of the energy exchanged; I = 2/5 m r^2 would miss 20 % of the rotation
  EXPECT_LT(c.max, 0.01 * e_rot);
}

// [11a] every complete input deck of the docs (a code block that starts with 'plugin load') runs; file names are
// pointed at the repository, runs are shortened to 200 steps
TEST(ChecksTest, DocExamplesRun)
{
  int decks = 0;
  for (const char *page : {"pair_dust_jkr.rst", "fix_wall_dust.rst", "compute_dust_energy.rst", "fix_dust_orient.rst"}) {
    std::istringstream in(read_file(std::string(DUSTAGG_DOCS) + "/" + page));
    std::string line;
    std::vector<std::vector<std::string>> blocks;
    bool inblock = false;
    while (std::getline(in, line)) {
      if (line.rfind(".. code-block:: LAMMPS", 0) == 0) {
        inblock = true;
        blocks.emplace_back();
        continue;
      }
      if (!inblock) continue;
      if (!line.empty() && line[0] != ' ') {
        inblock = false;
        continue;
      }
      const auto b = line.find_first_not_of(' ');
      if (b != std::string::npos) blocks.back().push_back(line.substr(b));
    }
    for (auto &blk : blocks) {
      // a complete deck: loads the plugin, creates the box, runs
      auto starts = [&](const char *w) {
        return std::any_of(blk.begin(), blk.end(), [&](const std::string &c) { return c.rfind(w, 0) == 0; });
      };
      if (blk.empty() || blk.front().rfind("plugin load", 0) != 0 || !starts("create_box") || !starts("run "))
        continue;
      ++decks;
      Lmp L;
      for (size_t k = 1; k < blk.size(); ++k) {
        std::string c = blk[k];
        for (size_t p; (p = c.find(" dustagg.materials")) != std::string::npos;)
          c.replace(p, 18, " " + potentials());
        if (c.rfind("run ", 0) == 0) c = "run 200";
        try {
          L.cmd(c);
        } catch (std::exception &e) {
          ADD_FAILURE() << page << ": '" << c << "': " << e.what();
          break;
        }
      }
    }
  }
  EXPECT_GE(decks, 2);
}

DUSTTEST_MPI_MAIN

// compute dust/scales and Pair::extract: the contact scales of a type pair against closed forms written out here
// (Wada et al. 2007 eqs. for JKR; Dominik & Tielens stiffnesses as the pair_style page gives them), the log table,
// a type without atoms (zeros) and DMT (no hysteresis)
TEST(ScalesTest, ComputeAndExtractMatchClosedForms)
{
  const double pi = 3.14159265358979323846;
  const double R = 0.5 * ice.r, Estar = ice.E / (2.0 * (1.0 - ice.nu * ice.nu));
  const double G = ice.E / (2.0 * (1.0 + ice.nu)), Gstar = G / (2.0 * (2.0 - ice.nu));
  const double Fc = 3.0 * pi * ice.gamma * R, a0 = std::cbrt(9.0 * pi * ice.gamma * R * R / Estar);
  const double delta0 = a0 * a0 / (3.0 * R), deltac = a0 * a0 / (2.0 * std::cbrt(6.0) * R);
  const double m = ice.mass(), mu = 0.5 * m;
  const double ks = 8.0 * a0 * Gstar, kt = 16.0 / 3.0 * 0.5 * G * a0 * a0 * a0;
  const double Tslide = 2.0 * pi * std::sqrt(m / (7.0 * ks));    // equal solid spheres, free rotation
  // the two-type scene: only type 1 has atoms
  auto l = two_monomer_setup(ice.r, ice.rho, 2e-9, 0.0, T_FAST_ICE / 60, "dust/jkr", "ice_wada2007");
  for (auto &s : l) {
    if (s.rfind("create_box", 0) == 0) s = "create_box 2 box";
    if (s.rfind("pair_coeff", 0) == 0) s += " quartz_wada2007";
  }
  l.push_back("compute S all dust/scales");
  l.push_back("thermo_style custom step c_S[1][3]");
  l.push_back("run 0 post no");
  const std::string log = scratch("scales.log");
  Lmp L;
  L.cmd("log " + log);
  L.cmds(l);
  // the column order of docs/compute_dust_scales.rst (columns 3-24)
  const std::vector<std::string> names = {"radius_i", "radius_j", "F_c", "a0", "delta0", "delta_c", "E_hyst",
                                          "v_stick", "k_n", "k_r", "k_s", "k_t", "xi_crit", "zeta_crit", "phi_crit",
                                          "T_normal", "T_rolling", "T_sliding", "T_twisting", "T_shortest",
                                          "dt_recommended", "E_roll"};
  auto col = [&](int row, const char *name) {
    for (size_t k = 0; k < names.size(); ++k)
      if (names[k] == name) return L.equal("c_S[" + std::to_string(row) + "][" + std::to_string(k + 3) + "]");
    ADD_FAILURE() << "no column " << name;
    return 0.0;
  };
  EXPECT_EQ(L.equal("c_S[1][1]"), 1.0);
  EXPECT_EQ(L.equal("c_S[2][2]"), 2.0);
  // 1e-12: the same closed forms evaluated in another order
  EXPECT_NEAR(col(1, "radius_i") / ice.r, 1.0, 1e-12);
  EXPECT_NEAR(col(1, "F_c") / Fc, 1.0, 1e-12);
  EXPECT_NEAR(col(1, "a0") / a0, 1.0, 1e-12);
  EXPECT_NEAR(col(1, "delta0") / delta0, 1.0, 1e-12);
  EXPECT_NEAR(col(1, "delta_c") / deltac, 1.0, 1e-12);
  // E_hyst = 0.935503 F_c delta_c (Wada et al. 2007; 6 digits given) and v_stick = sqrt(2 E_hyst / mu)
  EXPECT_NEAR(col(1, "E_hyst") / (Fc * deltac), 0.935503, 1e-6);
  EXPECT_NEAR(col(1, "v_stick") / std::sqrt(2.0 * col(1, "E_hyst") / mu), 1.0, 1e-12);
  EXPECT_NEAR(col(1, "k_n") / (1.2 * Fc / delta0), 1.0, 1e-9);    // dF/ddelta at a0 = (6/5) F_c/delta0
  EXPECT_NEAR(col(1, "k_r") / (4.0 * Fc / R), 1.0, 1e-12);
  EXPECT_NEAR(col(1, "k_s") / ks, 1.0, 1e-12);
  EXPECT_NEAR(col(1, "k_t") / kt, 1.0, 1e-12);
  EXPECT_NEAR(col(1, "xi_crit") / 8.0e-10, 1.0, 1e-12);
  EXPECT_NEAR(col(1, "zeta_crit") / ((2.0 - ice.nu) * a0 / (16.0 * pi)), 1.0, 1e-12);
  EXPECT_NEAR(col(1, "phi_crit") * 16.0 * pi, 1.0, 1e-12);
  EXPECT_NEAR(col(1, "T_sliding") / Tslide, 1.0, 1e-12);
  EXPECT_NEAR(col(1, "T_sliding") / T_FAST_ICE, 1.0, 1e-3);    // the docs' table, 3 digits
  EXPECT_NEAR(col(1, "T_normal") / (2.0 * pi * std::sqrt(mu / (1.2 * Fc / delta0))), 1.0, 1e-9);
  EXPECT_EQ(col(1, "T_shortest"), col(1, "T_sliding"));
  EXPECT_NEAR(col(1, "dt_recommended"), col(1, "T_shortest") / 50.0, 1e-25);
  // E_roll = 6 pi^2 gamma R xi_crit (Wada et al. 2007), R the reduced radius, rolling modifier 1 for ice_wada2007
  EXPECT_NEAR(col(1, "E_roll") / (6.0 * pi * pi * ice.gamma * R * 8.0e-10), 1.0, 1e-12);
  // rows of a type without atoms are zeros
  EXPECT_EQ(col(2, "F_c"), 0.0);
  EXPECT_EQ(col(3, "T_shortest"), 0.0);
  // extract(): the same values as (ntypes+1)^2 tables
  int dim = -1;
  auto **fc = (double **) L.lmp->force->pair->extract("F_c", dim);
  ASSERT_NE(fc, nullptr);
  EXPECT_EQ(dim, 2);
  // 1e-14: an equal-style variable passes the compute's value on at about 15 digits
  EXPECT_NEAR(fc[1][1] / col(1, "F_c"), 1.0, 1e-14);
  EXPECT_NEAR(fc[1][1] / Fc, 1.0, 1e-12);
  auto **dtr = (double **) L.lmp->force->pair->extract("dt_recommended", dim);
  EXPECT_NEAR(dtr[1][1] / col(1, "dt_recommended"), 1.0, 1e-14);
  EXPECT_EQ(L.lmp->force->pair->extract("no_such_scale", dim), nullptr);
  // the log's table, once
  const std::string text = read_file(log);
  EXPECT_TRUE(has(text, "DUSTAGG: contact scales per type pair")) << text;
  EXPECT_TRUE(has(text, "  1  2  (a type without atoms)"));

  // DMT: F_c = 4 pi gamma R, no hysteresis (contacts end at delta = 0)
  L.cmd("pair_style dust/jkr normal dmt");
  L.cmd("pair_coeff * * " + potentials() + " ice_wada2007 quartz_wada2007");
  L.cmd("run 0 post no");
  EXPECT_NEAR(col(1, "F_c") / (4.0 * pi * ice.gamma * R), 1.0, 1e-12);
  EXPECT_EQ(col(1, "E_hyst"), 0.0);
  EXPECT_EQ(col(1, "v_stick"), 0.0);
}

// LAMMPS's citation reminder names the model's papers (pair dust/jkr registers them with citeme at init)
TEST(CitationTest, CitemeListsTheModelPapers)
{
  const std::string file = scratch("cite.txt");
  std::remove(file.c_str());
  {
    std::vector<const char *> args = {"dusttest", "-log", "none", "-screen", "none", "-cite", file.c_str()};
    auto *lmp = new LAMMPS_NS::LAMMPS((int) args.size(), (char **) args.data(), MPI_COMM_WORLD);
    lmp->input->one(std::string("plugin load ") + DUSTAGG_PLUGIN);
    for (const auto &l : two_monomer_setup(ice.r, ice.rho, 2e-9, 0.0, T_FAST_ICE / 60, "dust/jkr", "ice_wada2007"))
      lmp->input->one(l);
    lmp->input->one("run 0 post no");
    delete lmp;    // CiteMe writes its file when LAMMPS ends
  }
  const std::string text = read_file(file);
  EXPECT_TRUE(has(text, "DUSTAGG package (pair dust/jkr)")) << text;
  for (const char *key : {"@Article{Dominik1997", "@Article{Wada2007", "@Article{Seizinger2012"})
    EXPECT_TRUE(has(text, key)) << key;
}
