// SPDX-License-Identifier: GPL-2.0-only
// Copyright (c) 2026 the DUSTAGG developers (LICENSE)
// Numerical stability in CI (issue 15, item 4): a long run of a tiny bound aggregate keeps the quaternion and
// contact-pointer norms at round-off and the energy closure bounded, and scenes beyond the stability envelope
// (bench/stability, docs/Howto_stability.rst) stop with a DUSTAGG error instead of running on with NaNs.
#include "lammps_helpers.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace DustTest;

namespace {
constexpr double EPS = 2.220446049250313e-16;    // double machine epsilon

// a relaxed 5-monomer BPCA aggregate of silicate monomers (r = 0.6 micron, all channels inelastic, no damping)
// with random monomer velocities of vfrac * v_stick (no net momentum or spin) and random spins of wfrac v_stick/r, dt = T_shortest/div from compute
// dust/scales (column 22); thermo quantities: E (dust/energy), qmax = max | |q|-1 |, pmax = max | |n|-1 | (p8)
std::vector<std::string> cluster_scene(double vfrac, double wfrac, double div)
{
  return {"units si", "atom_style sphere", "atom_modify map array", "boundary f f f", "comm_modify vel yes",
          "region box block -2e-5 2e-5 -2e-5 2e-5 -2e-5 2e-5", "create_box 1 box",
          "pair_style dust/jkr", "pair_coeff * * " + potentials() + " silicate_seizinger2012",
          "neighbor 1e-7 bin", "neigh_modify delay 0 every 1 check yes",
          "dust_aggregate bpca 5 type 1 radius 6e-7 center 0 0 0 seed 2718 relax yes",
          "fix nve all nve/sphere", "fix q all dust/orient", "compute S all dust/scales", "timestep 1e-12",
          "thermo 0", "run 0 post no", "variable dt equal c_S[1][22]/" + num(div), "timestep ${dt}",
          "variable amp equal " + num(vfrac) + "*c_S[1][10]",
          "variable vx atom ${amp}*random(-1.0,1.0,11)", "variable vy atom ${amp}*random(-1.0,1.0,12)",
          "variable vz atom ${amp}*random(-1.0,1.0,13)", "velocity all set v_vx v_vy v_vz",
          "velocity all zero linear", "velocity all zero angular",
          "variable wamp equal " + num(wfrac) + "*c_S[1][10]/6e-7",
          "variable wx atom ${wamp}*random(-1.0,1.0,14)", "variable wy atom ${wamp}*random(-1.0,1.0,15)",
          "variable wz atom ${wamp}*random(-1.0,1.0,16)", "set group all omega v_wx v_wy v_wz", "compute E all dust/energy",
          "variable qerr atom abs(sqrt(f_q[1]^2+f_q[2]^2+f_q[3]^2+f_q[4]^2)-1.0)",
          "compute qmax all reduce max v_qerr", "compute pl all pair/local p1 p8",
          "compute pmax all reduce max c_pl[2] inputs local", "compute nc all reduce sum c_pl[1] inputs local",
          "variable corr equal c_E[10]+c_E[11]+c_E[12]"};
}

struct Sample {
  double e, ek, q, p, nc, corr;
};

std::vector<Sample> run_chunks(Lmp &L, int chunks, int steps)
{
  std::vector<Sample> s;
  L.cmd("run 0 post no");
  for (int k = 0; k <= chunks; ++k) {
    if (k) L.cmd("run " + std::to_string(steps) + " pre no post no");
    s.push_back({L.equal("c_E"), L.equal("c_E[1]"), L.equal("c_qmax"), L.equal("c_pmax"), L.equal("c_nc"),
                 L.equal("v_corr")});
  }
  return s;
}
}    // namespace

// 1e5 steps at T_shortest/50 with spins that make the inelastic corrections fire (measured: a quarter of E_kin(0)
// booked by corrections, all 4 contacts kept): no NaN, the norms stay at round-off and the
// closure E_total = kinetic + elastic + book is bounded without drift.
TEST(StabilityLammpsTest, BoundClusterNormsAndEnergyOver1e5Steps)
{
  Lmp L;
  L.cmds(cluster_scene(0.3, 3.0, 50.0));
  const auto s = run_chunks(L, 100, 1000);
  const double e0 = s[0].e, k0 = s[0].ek;
  ASSERT_GT(k0, 0.0);
  double qmax = 0.0, pmax = 0.0, emax = 0.0;
  for (const auto &x : s) {
    ASSERT_TRUE(std::isfinite(x.e) && std::isfinite(x.q) && std::isfinite(x.p));
    qmax = std::fmax(qmax, x.q);
    pmax = std::fmax(pmax, x.p);
    emax = std::fmax(emax, std::fabs(x.e - e0) / k0);
  }
  std::printf("contacts %g -> %g, corrections %.3g J (E_kin(0) %.3g J), max||q|-1| %.3g, max||n|-1| %.3g, "
              "max|E-E0|/Ek0 %.3g\n", s[0].nc, s.back().nc, s.back().corr, k0, qmax, pmax, emax);
  // the test needs contacts that stay and corrections that rewrite the pointers
  EXPECT_GT(s.back().nc, 0.0);
  EXPECT_GT(s.back().corr, 0.0);
  // fix dust/orient renormalizes q every step: |q|-1 is the rounding of one normalization (a few eps), never the
  // sqrt(steps) eps = 7e-14 random walk of an unnormalized exact rotation over 1e5 steps
  EXPECT_LT(qmax, 8.0 * EPS);
  // the body-frame pointers are rewritten (creation, corrections) with unit length restored; the lab pointer is one
  // rotation by a unit quaternion, so |n|-1 is a few rounding errors of the rotation matrix, not an accumulation
  EXPECT_LT(pmax, 16.0 * EPS);
  // velocity Verlet: bounded O(dt^2) fluctuation; (2 pi/50)^2 = 1.6e-2 of the oscillation energy is the scale, the
  // measured excursion is 1.6e-3 of E_kin(0); twice that fails
  EXPECT_LT(emax, 3.2e-3);
  // drift: mean closure over the last 20 samples against the first 20 (fluctuations average out; measured 4e-5)
  double m0 = 0.0, m1 = 0.0;
  for (int k = 0; k < 20; ++k) {
    m0 += s[k].e / 20.0;
    m1 += s[s.size() - 1 - k].e / 20.0;
  }
  std::printf("drift of the mean closure %.3g E_kin(0)\n", (m1 - m0) / k0);
  EXPECT_LT(std::fabs(m1 - m0) / k0, 4.0e-4);
}

namespace {
// the oblique collision of bench/stability/in.cell: two silicate monomers of 0.6 micron, impact parameter
// 0.5 (r1 + r2), relative speed v, dt = T_shortest/div (compute dust/scales), extra pair_style keywords
std::vector<std::string> collision_scene(double v, double div, const std::string &keywords)
{
  const double r = 6e-7, gap = 0.02 * r, y = 0.5 * 2 * r, x = std::sqrt((2 * r + gap) * (2 * r + gap) - y * y);
  return {"units si", "atom_style sphere", "atom_modify map array", "boundary f f f", "comm_modify vel yes",
          "region box block -5e-5 5e-5 -5e-5 5e-5 -5e-5 5e-5", "create_box 1 box",
          "create_atoms 1 single 0 0 0 units box", "create_atoms 1 single " + num(x) + " " + num(y) + " 0 units box",
          "set type 1 diameter " + num(2 * r), "set type 1 density 2650", "pair_style dust/jkr " + keywords,
          "pair_coeff * * " + potentials() + " silicate_seizinger2012", "neighbor 1.2e-7 nsq",
          "neigh_modify delay 0 every 1 check yes", "fix nve all nve/sphere", "fix q all dust/orient",
          "compute S all dust/scales", "timestep 1e-12", "thermo 0", "run 0 post no",
          "variable dt equal c_S[1][22]/" + num(div), "timestep ${dt}", "group g1 id 1", "group g2 id 2",
          "velocity g1 set " + num(0.5 * v) + " 0 0 units box", "velocity g2 set " + num(-0.5 * v) + " 0 0 units box",
          "compute E all dust/energy", "thermo 10"};
}

// run the lines and the run; returns the error message ("" if none)
std::string run_until_error(Lmp &L, const std::vector<std::string> &lines, const std::string &run)
{
  try {
    L.cmds(lines);
    L.cmd(run);
  } catch (std::exception &e) {
    return e.what();
  }
  return "";
}

bool state_finite(Lmp &L)
{
  for (const char *name : {"x", "v", "omega"})
    for (double c : L.gather(name))
      if (!std::isfinite(c)) return false;
  return true;
}
}    // namespace

// Beyond the stability envelope with the default checks (bench/stability: cell 1:1, 10 m/s, T/10 and T/5, which the
// time step check lets run with a warning): the run goes on with an energy error of 2 to 8 % (the break check,
// which reads a break's whole entry, finds the located breaks resolved; when it read the break step's share it
// stopped both) or stops with a DUSTAGG error, with a finite state, never a silent NaN
TEST(StabilityLammpsTest, FastCollisionAtCoarseStepStaysFinite)
{
  for (double div : {10.0, 5.0}) {
    Lmp L;
    const std::string msg = run_until_error(L, collision_scene(10.0, div, ""), "run 1000");
    EXPECT_TRUE(msg.empty() || msg.find("Pair dust/jkr:") != std::string::npos) << "T/" << div << ": '" << msg << "'";
    EXPECT_TRUE(state_finite(L)) << "T/" << div;
  }
}

// far beyond the envelope (T/2; the energy grows 2 to 4 orders of magnitude there when the checks are off): the
// default time step check refuses the run before its first step
TEST(StabilityLammpsTest, StepAboveTheLimitIsRefused)
{
  Lmp L;
  const std::string msg = run_until_error(L, collision_scene(10.0, 2.0, ""), "run 1000");
  EXPECT_NE(msg.find("is above the limit T/5"), std::string::npos) << "got '" << msg << "'";
  EXPECT_TRUE(state_finite(L));
}

DUSTTEST_MPI_MAIN
