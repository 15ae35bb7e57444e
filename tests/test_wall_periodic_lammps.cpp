// SPDX-License-Identifier: GPL-2.0-only
// Copyright (c) 2026 the DUSTAGG developers (LICENSE)
// LAMMPS-level scenarios of fix wall/dust in boxes periodic along the wall plane (the set-up of the compression,
// strength and impact examples): a wall contact must survive the wrap of its atom across a periodic boundary,
// and a glued monomer must follow a shearing wall with the energy book closed
#include "lammps_helpers.h"

#include "modify.h"

#include <algorithm>

using namespace DustTest;
using namespace DustAgg;

namespace {
const Ice ice;

// ice monomer on an ice wall (R_w = r, same material mixed with itself)
struct WallIce {
  ContactScales sc;
  TangentialParams tp;
  double m;
  WallIce()
  {
    const auto mm = mix_materials(ice.E, ice.nu, ice.gamma, 0, 0, ice.E, ice.nu, ice.gamma, 0, 0);
    sc = jkr_scales(ice.r, mm.Estar, ice.gamma);
    tp = tangential_params(sc, mm, 8.0e-10, 1, 1, 1, 1, TWIST_SERIES);
    m = ice.mass();
  }
  // tangential impulse at the contact point of a free sphere on an infinitely heavy wall: 1/m + r^2/I = 3.5/m
  double t_fast() const { return 2.0 * JkrConst::pi * std::sqrt(m / (3.5 * tp.k_s)); }
};

// one ice monomer at the equilibrium overlap on a zlo wall, 0.3 r before the upper x boundary of a box periodic
// in x and y, moving with the wall's in-plane velocity V along +x
std::vector<std::string> periodic_scene(const WallIce &w, double V, const std::string &wallopts)
{
  const double L = 2.0e-6;
  return {"units si", "atom_style sphere", "atom_modify map array", "boundary p p f", "comm_modify vel yes",
          "region box block 0 " + num(L) + " 0 " + num(L) + " 0 " + num(L), "create_box 1 box",
          "create_atoms 1 single " + num(L - 0.3 * ice.r) + " " + num(0.5 * L) + " " + num(ice.r - w.sc.delta0) +
              " units box",
          "set type 1 diameter " + num(2.0 * ice.r), "set type 1 density " + num(ice.rho),
          "pair_style dust/jkr", "pair_coeff * * " + potentials() + " ice_wada2007", "neighbor 2e-8 bin",
          "neigh_modify every 1 delay 0 check yes", "fix q all dust/orient",
          "fix w all wall/dust wall zlo 0.0 " + wallopts, "timestep " + num(w.t_fast() / 100.0),
          "compute e all dust/energy", "velocity all set " + num(V) + " 0 0 units box", "fix nve all nve/sphere",
          "variable x1 equal x[1]", "variable vx1 equal vx[1]", "compute pix all property/atom ix",
          "variable ix1 equal C_pix[1]", "thermo 0"};
}
// column 'col' of 'fix ID all vector 1 a b ...' (one row per step)
std::vector<double> series(Lmp &L, const std::string &id, int col)
{
  auto *fix = L.lmp->modify->get_fix_by_id(id);
  std::vector<double> out;
  for (int k = 0; fix && k < fix->size_array_rows; ++k) out.push_back(fix->compute_array(k, col));
  return out;
}
}    // namespace

// A glued monomer on a wall that shears along x at V (its anchors move with it) is carried across the periodic x
// boundary: it keeps its contact, moves with the wall, and the energy book (kinetic + elastic + booked + wall
// work) stays constant; before the wall used unwrapped positions, the wrap put a sliding displacement of one box
// length on the contact (an inelastic slip of L booked and a kick of several m/s)
TEST(WallPeriodicTest, GluedMonomerFollowsShearingWallAcrossPeriodicBoundary)
{
  const WallIce w;
  const double V = 0.5, dt = w.t_fast() / 100.0;
  Lmp L;
  L.cmds(periodic_scene(w, V, "vel " + num(V) + " 0 0 glue yes"));
  L.cmd("variable etot equal c_e[6]");
  L.cmd("variable nc equal f_w[1][4]");
  L.cmd("variable slide equal c_e[11]");
  L.cmd("fix fv all vector 1 v_vx1 v_etot v_nc v_slide");
  const double x0 = L.equal("v_x1");
  const int n = (int) std::lround(0.6 * ice.r / (V * dt));    // 0.6 r: across the boundary at 0.3 r
  L.cmd("run " + std::to_string(n) + " post no");
  EXPECT_EQ(L.equal("v_ix1"), 1.0) << "the monomer must have been wrapped across the x boundary";
  const auto vx = series(L, "fv", 0), e = series(L, "fv", 1), nc = series(L, "fv", 2);
  double dvmax = 0.0, demax = 0.0;
  for (size_t k = 0; k < vx.size(); ++k) {
    dvmax = std::max(dvmax, std::fabs(vx[k] - V));
    demax = std::max(demax, std::fabs(e[k] - e[0]));
    ASSERT_EQ(nc[k], 1.0) << "glued contact lost at sample " << k;
  }
  const double ekin = 0.5 * w.m * V * V;
  printf("[ periodic ] glued monomer across x: max |vx - V| = %.3e V, max energy drift %.3e of m V^2/2\n",
         dvmax / V, demax / ekin);
  // started at rest relative to the wall, in equilibrium: only round-off perturbs it (1e-6 V: far below the
  // several m/s kick of a one-box-length sliding displacement)
  EXPECT_LT(dvmax / V, 1e-6);
  // no sliding beyond the elastic range, so nothing booked, and the energy stays at its start value
  EXPECT_EQ(L.equal("v_slide"), 0.0);
  EXPECT_LT(demax / ekin, 1e-6);
  // the unwrapped position followed the wall: x + ix L - x0 = V t
  const double xu = L.equal("v_x1") + L.equal("v_ix1") * 2.0e-6;
  EXPECT_NEAR((xu - x0) / (n * V * dt), 1.0, 1e-6);
}

// A glued monomer on a floor that moves away from it (zlo wall at vel -V, V = 2 v_s,w): the contact is stretched past the
// breaking separation delta_c,w, holds (the glue's linear continuation), accelerates the monomer and carries it
// along at the wall's speed; the energy book (kinetic + elastic + booked, with the wall's work) stays constant
TEST(WallPeriodicTest, GluedMonomerFollowsRetreatingWallEnergyCloses)
{
  const WallIce w;
  // twice the sticking velocity on the wall: an unglued contact would break (test_wall_lammps T6)
  const double vsw = std::sqrt(2.0 * 0.935503 * w.sc.Fc * w.sc.delta_c / w.m);
  const double V = 2.0 * vsw, dt = w.t_fast() / 100.0, z0 = 1.5e-6;
  Lmp L;
  auto l = periodic_scene(w, 0.0, "");
  for (auto &c : l) {
    if (c.rfind("create_atoms", 0) == 0)
      c = "create_atoms 1 single 1e-6 1e-6 " + num(z0 + ice.r - w.sc.delta0) + " units box";
    if (c.rfind("fix w ", 0) == 0) c = "fix w all wall/dust wall zlo " + num(z0) + " glue yes vel 0 0 " + num(-V);
  }
  L.cmds(l);
  L.cmd("variable vz1 equal vz[1]");
  L.cmd("variable z1 equal z[1]");
  L.cmd("variable gap equal z[1]-f_w[1][7]-" + num(ice.r));    // -delta: the stretch of the glued contact
  L.cmd("variable etot equal c_e[6]");
  L.cmd("variable work equal -c_e[13]");
  L.cmd("variable nc equal f_w[1][4]");
  L.cmd("variable e14 equal c_e[14]");
  L.cmd("fix fv all vector 1 v_vz1 v_gap v_etot v_work v_nc v_e14");
  const int n = (int) std::lround(12.0 * ice.r / (V * dt));    // the wall retreats by 12 r (35 normal periods)
  L.cmd("run " + std::to_string(n) + " post no");
  const auto vz = series(L, "fv", 0), gap = series(L, "fv", 1), e = series(L, "fv", 2), work = series(L, "fv", 3),
             nc = series(L, "fv", 4), e14 = series(L, "fv", 5);
  double gmax = 0.0, demax = 0.0, vmean = 0.0, dEmax = 0.0;
  for (size_t k = 0; k < vz.size(); ++k) {
    ASSERT_EQ(nc[k], 1.0) << "glued contact lost at step " << k;
    gmax = std::max(gmax, gap[k]);
    demax = std::max(demax, std::fabs(e[k] - e[0]));
    dEmax = std::max(dEmax, std::fabs(e[k] - e14[k] - e[0] + e14[0]));
    if (2 * k >= vz.size()) vmean += vz[k] / (vz.size() - vz.size() / 2);
  }
  printf("[ periodic ] glued monomer, retreating wall: largest stretch %.3f delta_c,w, mean vz %.4f V, drift %.3e "
         "of the wall's work %.3e J (without element 14: %.3e)\n", gmax / w.sc.delta_c, vmean / V, demax / work.back(),
         work.back(), dEmax / work.back());
  EXPECT_GT(gmax, w.sc.delta_c);    // stretched past the breaking separation of an unglued contact
  // carried along: the mean velocity of the second half is the wall's (the undamped oscillation about it has an
  // amplitude of V; 3 %: 17 periods in the averaging window, so a part period weighs up to 1/(17 pi))
  EXPECT_NEAR(vmean / V, -1.0, 0.03);
  EXPECT_GT(work.back(), 0.0);
  EXPECT_LT(demax / work.back(), 1e-3);    // the closure bound of the moving-wall test of test_wall_lammps
}

// An unglued monomer sliding freely on a fixed wall (rolling off, so it must slide: inelastic sliding with the
// anchor dragged along) across the periodic x boundary: the sliding dissipation grows smoothly, at the rate of
// the plastic sliding force k_s zeta_crit times the path, with no jump of one box length at the wrap
TEST(WallPeriodicTest, SlidingAcrossPeriodicBoundaryHasNoJump)
{
  const WallIce w;
  const double V = 16.0, dt = w.t_fast() / 100.0;    // the speed of the sliding test of test_wall_lammps
  Lmp L;
  auto l = periodic_scene(w, V, "");
  for (auto &s : l)
    if (s == "pair_style dust/jkr") s = "pair_style dust/jkr rolling no twisting no";
  L.cmds(l);
  L.cmd("variable slide equal c_e[11]");
  L.cmd("variable etot equal c_e[6]");
  L.cmd("fix fv all vector 1 v_slide v_etot");
  const int n = (int) std::lround(0.6 * ice.r / (V * dt));
  L.cmd("run " + std::to_string(n) + " post no");
  EXPECT_EQ(L.equal("v_ix1"), 1.0) << "the monomer must have been wrapped across the x boundary";
  const auto sl = series(L, "fv", 0), e = series(L, "fv", 1);
  // the largest dissipation in one step is the plastic force times one step's slip, k_s zeta_crit V dt; a wrap
  // with wrapped positions would book k_s zeta_crit L (2e-6 m: 2e4 times more) in one step
  double dmax = 0.0;
  for (size_t k = 1; k < sl.size(); ++k) dmax = std::max(dmax, sl[k] - sl[k - 1]);
  const double per_step = w.tp.k_s * w.tp.zeta_crit * V * dt;
  EXPECT_GT(sl.back(), 0.0) << "the monomer must slide";
  EXPECT_LT(dmax, 1.5 * per_step);    // 1.5: the slip speed relative to the anchor stays below the initial V
  double demax = 0.0;
  for (size_t k = 0; k < e.size(); ++k) demax = std::max(demax, std::fabs(e[k] - e[0]));
  EXPECT_LT(demax / sl.back(), 1e-3);    // the closure of the wall sliding tests of test_wall_lammps
}

DUSTTEST_MPI_MAIN
