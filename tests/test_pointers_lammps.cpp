// SPDX-License-Identifier: GPL-2.0-only
// Copyright (c) 2026 the DUSTAGG developers (LICENSE)
// LAMMPS-level scenarios of the contact-pointer channels (docs/Howto_dust.rst, Validation: T8-T12)
#include "report_rows.h"
#include "lammps_helpers.h"

#include "compute.h"
#include "force.h"
#include "pair.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>

using namespace DustTest;
using namespace DustAgg;

namespace {
const Ice ice;

struct Tan {
  ContactScales sc;
  TangentialParams tp;
};
// ice contact of two equal monomers, modifiers 1, series twisting (the pair's defaults)
Tan ice_tangential()
{
  const auto m = mix_materials(ice.E, ice.nu, ice.gamma, 0, 0, ice.E, ice.nu, ice.gamma, 0, 0);
  Tan t;
  t.sc = jkr_scales(0.5 * ice.r, m.Estar, ice.gamma);
  t.tp = tangential_params(t.sc, m, 8.0e-10, 1, 1, 1, 1, TWIST_SERIES);
  return t;
}

// two ice monomers at the JKR equilibrium distance on the x axis (atom 1 at -x); no integrator unless added
std::vector<std::string> pair_scene(const std::string &style, double dt, const std::string &newton = "on")
{
  const double d = 2.0 * ice.r - ice.scales().delta0;
  return {"units si", "atom_style sphere", "atom_modify map array", "boundary f f f", "newton " + newton,
          "comm_modify vel yes", "region box block -2e-6 2e-6 -2e-6 2e-6 -2e-6 2e-6", "create_box 1 box",
          "create_atoms 1 single " + num(-0.5 * d) + " 0 0 units box",
          "create_atoms 1 single " + num(0.5 * d) + " 0 0 units box", "set type 1 diameter " + num(2.0 * ice.r),
          "set type 1 density " + num(ice.rho), "group a id 1", "group b id 2", "pair_style " + style,
          "pair_coeff * * " + potentials() + " ice_wada2007", "neighbor 2e-8 bin",
          "neigh_modify delay 0 every 1 check yes", "fix q all dust/orient", "timestep " + num(dt),
          "compute e all dust/energy", "compute tqx all property/atom tqx", "compute tqz all property/atom tqz",
          "compute pl all pair/local p5 p6 p7", "compute xi all reduce sum c_pl[1] inputs local",
          "compute zeta all reduce sum c_pl[2] inputs local", "compute phi all reduce sum c_pl[3] inputs local",
          "variable t1x equal C_tqx[1]", "variable t1z equal C_tqz[1]", "variable f1x equal fx[1]",
          "variable vxi equal c_xi", "variable vzeta equal c_zeta",
          "variable f1y equal fy[1]", "variable f1z equal fz[1]", "thermo 0"};
}

int history_size(Lmp &L)
{
  int dim;
  return *(int *) L.lmp->force->pair->extract("size_history", dim);
}

std::vector<double> series(Lmp &L, const std::string &what, int steps)
{
  L.cmd("fix fv all vector 1 " + what);
  L.cmd("run " + std::to_string(steps) + " post no");
  auto s = L.fix_series("fv");
  L.cmd("unfix fv");
  return s;
}
}    // namespace

// T8 rolling: counter-rotating spheres (pure rolling, zeta = 0) at prescribed omega.  Elastic torque
// -k_r R^2 sin(2 theta) (relative angle 2 theta, i.e. theta_rel = M/(k_r R^2) for small angles), plastic at
// M_crit = k_r R xi_crit, and a relative pointer rotation of pi/2 dissipates k_r xi_crit (pi R/2 - xi_crit), i.e.
// E_roll = 6 pi^2 gamma R xi_crit less the elastic part
TEST(PointerLammpsTest, RollingT8)
{
  const Tan t = ice_tangential();
  const double R = t.sc.R, w = 1.0e7, dt = 1.0e-11;    // relative rotation 2e-4 rad per step
  Lmp L;
  L.cmds(pair_scene("dust/jkr", dt));
  L.cmds({"set atom 1 omega 0 0 " + num(w), "set atom 2 omega 0 0 " + num(-w)});
  const int nsteps = (int) std::lround(0.25 * JkrConst::pi / (w * dt));    // theta_rel = pi/2
  L.cmd("fix fz all vector 1 v_t1z v_vxi v_vzeta");
  L.cmd("run " + std::to_string(nsteps) + " post no");
  auto *fv = L.lmp->modify->get_fix_by_id("fz");
  const double Mcrit = t.tp.k_r * R * t.tp.xi_crit;
  int elastic = 0, plastic = 0;
  for (int n = 0; n < fv->size_array_rows; ++n) {
    const int step = n;    // fix vector stores step 0 first
    const double theta = step * w * dt, M = fv->compute_array(n, 0), xi = fv->compute_array(n, 1);
    EXPECT_LT(fv->compute_array(n, 2), 1e-9 * t.tp.zeta_crit);    // no sliding in pure rolling
    if (2.0 * R * std::sin(theta) < 0.999 * t.tp.xi_crit) {
      ASSERT_NEAR(M, -t.tp.k_r * R * R * std::sin(2.0 * theta), 1e-9 * Mcrit) << step;
      ++elastic;
    } else if (2.0 * R * std::sin(theta) > 1.01 * t.tp.xi_crit) {
      ASSERT_NEAR(xi / t.tp.xi_crit, 1.0, 1e-10) << step;
      ASSERT_NEAR(-M / Mcrit, 1.0, 1e-3) << step;    // cos of the pointer tilt, |p| <= xi_crit/2R
      ++plastic;
    }
  }
  EXPECT_GT(elastic, 20);
  EXPECT_GT(plastic, 7000);
  const double theta_rel = 2.0 * nsteps * w * dt;
  const double expected = t.tp.k_r * t.tp.xi_crit * (R * theta_rel - t.tp.xi_crit);
  const double D = L.equal("c_e[10]");
  // the path is R theta_rel to O(tilt^2) ~ 1e-4
  EXPECT_NEAR(D / expected, 1.0, 1e-3);
  report_row("T8 rolling dissipation / k_r xi_crit (path - xi_crit)", D / expected, 1.0, 1e-3,
             "Dominik & Tielens 1997 / Wada et al. 2007: plastic rolling beyond xi_crit, M_crit = k_r R xi_crit");
  EXPECT_NEAR(6.0 * JkrConst::pi * JkrConst::pi * ice.gamma * R * t.tp.xi_crit / (t.tp.k_r * t.tp.xi_crit * JkrConst::pi * R / 2.0), 1.0, 1e-12);
  EXPECT_EQ(L.equal("c_e[11]"), 0.0);    // nothing dissipated by sliding
}

// T9 sliding: atom 2 translated tangentially at constant speed, rotations locked (omega = 0): the tangential force
// on atom 1 is k_s (v.n)(P v)/d (about k_s zeta (r1+r2)/d) up to |zeta| = zeta_crit = (2 - nu) a0/(16 pi), then
// constant; the dissipation is k_s zeta_crit times the zeta path beyond the elastic range
TEST(PointerLammpsTest, SlidingT9)
{
  const Tan t = ice_tangential();
  const double V = 0.1, dt = 1.0e-11;    // 1e-12 m per step
  const int nsteps = 4000;
  Lmp L;
  L.cmds(pair_scene("dust/jkr", dt));
  L.cmd("fix mv b move linear 0 " + num(V) + " 0");
  L.cmd("variable x2 equal x[2]-x[1]");
  L.cmd("variable y2 equal y[2]-y[1]");
  L.cmd("fix fs all vector 1 v_f1x v_f1y v_x2 v_y2 v_vzeta v_vxi");
  L.cmd("run " + std::to_string(nsteps) + " post no");
  auto *fv = L.lmp->modify->get_fix_by_id("fs");
  const double rsum = 2.0 * ice.r;
  int elastic = 0, plastic = 0;
  double alpha = 0.0;
  for (int n = 0; n < fv->size_array_rows; ++n) {
    const double fx = fv->compute_array(n, 0), fy = fv->compute_array(n, 1);
    const double X = fv->compute_array(n, 2), Y = fv->compute_array(n, 3), zeta = fv->compute_array(n, 4);
    const double d = std::sqrt(X * X + Y * Y);
    const double nx = -X / d, ny = -Y / d;    // n_ab = (x1 - x2)/d
    const double ft = -fx * ny + fy * nx;     // tangential component of the force on atom 1
    alpha = std::atan2(Y, X);
    EXPECT_LT(fv->compute_array(n, 5), 1e-9 * t.tp.xi_crit);    // no rolling without rotation
    // elastic: pointers n1 = +x, n2 = -x fixed, v = r1 n1 - r2 n2 = (r1 + r2) x
    const double vn = rsum * nx;
    const double zeta_el = rsum * std::fabs(ny);
    if (n == 0) continue;    // step 0: not yet displaced
    if (zeta_el < 0.999 * t.tp.zeta_crit) {
      // F_1 = k_s (v.n)(P v)/d, (P v)_t = rsum * (x.t) with t = (-ny, nx)
      ASSERT_NEAR(ft, t.tp.k_s * vn * rsum * (-ny) / d, 1e-9 * t.tp.k_s * t.tp.zeta_crit) << n;
      ASSERT_NEAR(zeta / zeta_el, 1.0, 1e-9) << n;
      ++elastic;
    } else if (zeta_el > 1.01 * t.tp.zeta_crit) {
      ASSERT_NEAR(zeta / t.tp.zeta_crit, 1.0, 1e-10) << n;
      ASSERT_NEAR(std::fabs(ft) / (t.tp.k_s * rsum * t.tp.zeta_crit / d), 1.0, 2e-3) << n;
      ++plastic;
    }
  }
  EXPECT_GT(elastic, 200);
  EXPECT_GT(plastic, 3000);
  // zeta path = rsum * alpha (the pointers follow the normal once plastic)
  const double expected = t.tp.k_s * t.tp.zeta_crit * (rsum * std::fabs(alpha) - t.tp.zeta_crit);
  EXPECT_NEAR(L.equal("c_e[11]") / expected, 1.0, 1e-2);
  report_row("T9 sliding dissipation / k_s zeta_crit (path - zeta_crit)", L.equal("c_e[11]") / expected, 1.0, 1e-2,
             "Wada et al. 2007: plastic sliding beyond zeta_crit = (2 - nu) a0/(16 pi)");
  EXPECT_EQ(L.equal("c_e[10]"), 0.0);
}

// T10 twisting, both signs: M = -k_t phi n up to phi_crit = 1/(16 pi), then k_t phi_crit with the sign of phi
// (the Seizinger code limits only phi > 0); dissipation k_t phi_crit (|phi| path - phi_crit)
TEST(PointerLammpsTest, TwistingBothSignsT10)
{
  const Tan t = ice_tangential();
  const double dt = 1.0e-11;
  for (double sign : {1.0, -1.0}) {
    const double w = sign * 1.0e7;    // 1e-4 rad per step
    Lmp L;
    L.cmds(pair_scene("dust/jkr", dt));
    L.cmd("set atom 1 omega " + num(w) + " 0 0");
    const int nsteps = 2000;
    const auto s = series(L, "v_t1x", nsteps);
    const double Mc = t.tp.k_t * t.tp.phi_crit;
    int elastic = 0, plastic = 0;
    for (int n = 0; n < (int) s.size(); ++n) {
      // n_ab = -x: phi = int (w_1 - w_2).n_ab dt = -w t, M_1 = -k_t phi n_ab: M_1x = -k_t w t
      const double phi = -n * w * dt;    // entry n is step n
      if (std::fabs(phi) < 0.999 * t.tp.phi_crit) {
        ASSERT_NEAR(s[n], -t.tp.k_t * n * w * dt, 1e-10 * Mc) << n;
        ++elastic;
      } else if (std::fabs(phi) > 1.001 * t.tp.phi_crit) {
        ASSERT_NEAR(s[n], -sign * Mc, 1e-10 * Mc) << n;
        ++plastic;
      }
    }
    EXPECT_GT(elastic, 150);
    EXPECT_GT(plastic, 1700);
    L.cmd("run 0 post no");
    EXPECT_NEAR(L.equal("c_phi"), -sign * t.tp.phi_crit, 1e-12);
    const double path = nsteps * std::fabs(w) * dt;
    const double expected = Mc * (path - t.tp.phi_crit);
    EXPECT_NEAR(L.equal("c_e[12]") / expected, 1.0, 1e-9) << sign;    // phi advances exactly w dt per step
    report_row(sign > 0 ? "T10 twisting phi/phi_crit at the clamp, + sense" : "T10 twisting phi/phi_crit at the clamp, - sense",
               -sign * L.equal("c_phi") / t.tp.phi_crit, 1.0, 1e-12 / t.tp.phi_crit,
               "Wada et al. 2007: phi_crit = 1/(16 pi), both senses");
    report_row(sign > 0 ? "T10 twisting dissipation / k_t phi_crit (path - phi_crit), +" :
                          "T10 twisting dissipation / k_t phi_crit (path - phi_crit), -",
               L.equal("c_e[12]") / expected, 1.0, 1e-9, "Wada et al. 2007 (twisting), plastic beyond phi_crit");
  }
}

namespace {
// a small aggregate: 20 ice monomers on a jittered 3x3x3 lattice, random velocities and spins (seeded)
std::vector<std::string> aggregate(const std::string &style, double dt, double vscale, double wscale)
{
  const double a = 2.0 * ice.r - ice.scales().delta0;
  return {"units si", "atom_style sphere", "atom_modify map array", "boundary f f f", "newton on",
          "comm_modify vel yes", "region box block -2e-6 2e-6 -2e-6 2e-6 -2e-6 2e-6", "create_box 1 box",
          "lattice sc " + num(a), "region cl block -1.5 1.5 -1.5 1.5 -1.5 1.5", "create_atoms 1 region cl",
          "group extra id 21:27", "delete_atoms group extra",
          "set type 1 diameter " + num(2.0 * ice.r), "set type 1 density " + num(ice.rho),
          "velocity all create 1.0 8821 dist gaussian mom yes rot yes", "velocity all scale " + num(vscale),
          "pair_style " + style, "pair_coeff * * " + potentials() + " ice_wada2007", "neighbor 2e-8 bin",
          "neigh_modify delay 0 every 1 check yes", "fix nve all nve/sphere", "fix q all dust/orient init random 77",
          "variable wx atom " + num(wscale) + "*(2.0*random(0,1,71)-1.0)",
          "variable wy atom " + num(wscale) + "*(2.0*random(0,1,72)-1.0)",
          "variable wz atom " + num(wscale) + "*(2.0*random(0,1,73)-1.0)",
          "set group all omega v_wx v_wy v_wz", "timestep " + num(dt), "compute e all dust/energy",
          "compute pl all pair/local p5 p6 p7", "thermo 0"};
}

std::array<double, 3> angular_momentum(Lmp &L)
{
  const auto x = L.gather("x"), v = L.gather("v"), w = L.gather("omega");
  const int n = (int) L.lmp->atom->natoms;
  std::vector<double> m(n), r(n);
  lammps_gather_atoms(L.lmp, (char *) "rmass", 1, 1, m.data());
  lammps_gather_atoms(L.lmp, (char *) "radius", 1, 1, r.data());
  std::array<double, 3> Lt = {0, 0, 0};
  for (int i = 0; i < n; ++i) {
    const double *xi = &x[3 * i], *vi = &v[3 * i], *wi = &w[3 * i];
    const double I = 0.4 * m[i] * r[i] * r[i];
    Lt[0] += m[i] * (xi[1] * vi[2] - xi[2] * vi[1]) + I * wi[0];
    Lt[1] += m[i] * (xi[2] * vi[0] - xi[0] * vi[2]) + I * wi[1];
    Lt[2] += m[i] * (xi[0] * vi[1] - xi[1] * vi[0]) + I * wi[2];
  }
  return Lt;
}

// per-contact (|xi|, |zeta|, phi), sorted
std::vector<std::array<double, 3>> contact_state(Lmp &L)
{
  L.cmd("run 0 post no");
  auto *c = L.lmp->modify->get_compute_by_id("pl");
  c->compute_local();
  std::vector<std::array<double, 3>> out;
  for (int k = 0; k < c->size_local_rows; ++k)
    if (c->array_local[k][0] > 0.0 || c->array_local[k][1] > 0.0)
      out.push_back({c->array_local[k][0], c->array_local[k][1], c->array_local[k][2]});
  std::sort(out.begin(), out.end());
  return out;
}
}    // namespace

// T11 objectivity: a rigid rotation + translation of the aggregate (positions and orientations) leaves every
// contact's xi, zeta, phi and all potentials unchanged to round-off; a free run conserves angular momentum
TEST(PointerLammpsTest, ObjectivityT11)
{
  Lmp L;
  L.cmds(aggregate("dust/jkr", ice.period() / 100.0, 0.3, 2e7));
  L.cmd("run 1500 post no");    // load the contacts (inelastic events fire)
  const auto before = contact_state(L);
  const double U[4] = {L.equal("c_e[2]"), L.equal("c_e[7]"), L.equal("c_e[8]"), L.equal("c_e[9]")};
  ASSERT_GT(before.size(), 10u);
  ASSERT_GT(U[1], 0.0);
  ASSERT_GT(U[2], 0.0);
  ASSERT_GT(U[3], 0.0);
  // rigid motion: rotate positions by 1.1 rad about an oblique axis through a point, translate, rotate every
  // orientation by the same rotation
  const double ax[3] = {0.36, -0.48, 0.8}, angle = 1.1;
  L.cmd("displace_atoms all rotate 1e-7 -2e-7 3e-7 " + num(ax[0]) + " " + num(ax[1]) + " " + num(ax[2]) + " " +
        num(angle * 180.0 / JkrConst::pi) + " units box");
  L.cmd("displace_atoms all move 3.1e-7 -1.7e-7 0.9e-7 units box");
  int dim;
  auto *fix = L.lmp->modify->get_fix_by_id("q");
  auto **quat = (double **) fix->extract("quat", dim);
  const double c = std::cos(0.5 * angle), s = std::sin(0.5 * angle);
  const double r[4] = {c, s * ax[0], s * ax[1], s * ax[2]};
  for (int i = 0; i < L.lmp->atom->nlocal; ++i) {
    double *q = quat[i];
    const double q0 = q[0], q1 = q[1], q2 = q[2], q3 = q[3];
    q[0] = r[0] * q0 - r[1] * q1 - r[2] * q2 - r[3] * q3;
    q[1] = r[0] * q1 + r[1] * q0 + r[2] * q3 - r[3] * q2;
    q[2] = r[0] * q2 - r[1] * q3 + r[2] * q0 + r[3] * q1;
    q[3] = r[0] * q3 + r[1] * q2 - r[2] * q1 + r[3] * q0;
  }
  const auto after = contact_state(L);
  ASSERT_EQ(after.size(), before.size());
  for (size_t k = 0; k < before.size(); ++k)
    for (int m = 0; m < 3; ++m) EXPECT_NEAR(after[k][m], before[k][m], 1e-9 * (std::fabs(before[k][m]) + 1e-12)) << k;
  const double Ua[4] = {L.equal("c_e[2]"), L.equal("c_e[7]"), L.equal("c_e[8]"), L.equal("c_e[9]")};
  for (int m = 0; m < 4; ++m) EXPECT_NEAR(Ua[m] / U[m], 1.0, 1e-9) << m;

  // free run: total angular momentum (orbital + spin) is conserved
  const auto L0 = angular_momentum(L);
  L.cmd("run 2000 post no");
  const auto L1 = angular_momentum(L);
  const double norm = std::sqrt(L0[0] * L0[0] + L0[1] * L0[1] + L0[2] * L0[2]);
  ASSERT_GT(norm, 0.0);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(L1[k], L0[k], 1e-10 * norm) << k;
  double dU = 0.0, dL = 0.0;
  for (int m = 0; m < 4; ++m) dU = std::max(dU, std::fabs(Ua[m] / U[m] - 1.0));
  for (int k = 0; k < 3; ++k) dL = std::max(dL, std::fabs(L1[k] - L0[k]) / norm);
  report_row("T11 potentials after a rigid rotation: max |U'/U - 1|", dU, 0.0, 1e-9,
             "objectivity of the body-frame contact pointers (Wada et al. 2007)");
  report_row("T11 angular momentum drift / |L| over 2000 steps", dL, 0.0, 1e-10, "torques of a contact sum to zero");
  EXPECT_GT(L.equal("c_e[10]+c_e[11]+c_e[12]"), 0.0);    // inelastic events did fire
}

namespace {
// the shortest contact period: tangential sliding with free rotations.  A tangential impulse J at the contact
// point changes its velocity by J (1/m1 + r1^2/I1 + 1/m2 + r2^2/I2) = 7 J/m for equal spheres (I = 2/5 m r^2),
// so T_fast = 2 pi sqrt(m/(7 k_s)), 0.45 T_n for ice (the Seizinger code's dt <= 0.05 T_s is T_fast/7.6)
double t_fast()
{
  return 2.0 * JkrConst::pi * std::sqrt(ice.mass() / (7.0 * ice_tangential().tp.k_s));
}

struct PointerClosure {
  double max, last, dissipated;
};
// bound pair, atom 1 given a tangential velocity and a spin; all channels; energy closure over a run
PointerClosure pointer_closure(double frac, double vt, double w, int periods, const std::string &expr = "c_e[6]")
{
  Lmp L;
  const double dt = t_fast() * frac;
  L.cmds(pair_scene("dust/jkr", dt));
  L.cmds({"fix nve all nve/sphere", "velocity a set 0 " + num(vt) + " " + num(0.5 * vt) + " units box",
          "set atom 1 omega " + num(w) + " " + num(-0.7 * w) + " " + num(0.4 * w)});
  L.cmd("variable ev equal " + expr);
  L.cmd("fix fv all vector 1 v_ev");
  L.cmd("run " + std::to_string((int) std::lround(periods / frac)) + " post no");
  const auto s = L.fix_series("fv");
  PointerClosure c{0.0, std::fabs(s.back() - s.front()), L.equal("c_e[10]+c_e[11]+c_e[12]")};
  for (double x : s) c.max = std::max(c.max, std::fabs(x - s.front()));
  EXPECT_LT(L.equal("x[2]-x[1]"), 2.0 * ice.r + ice.scales().delta_c) << "the pair must stay bound";
  return c;
}
}    // namespace

// T12 with all channels, damping off: without events the closure error is second order in dt; with rolling,
// sliding and twisting corrections firing it is <= 1e-3 of the dissipated energy at dt = T/100 (T = t_fast(), the
// shortest contact period) and shrinks with dt
TEST(PointerLammpsTest, EnergyClosureAllChannelsT12)
{
  // E (element 14, the modified energy's live part, removed from the total): Verlet's second order
  const std::string E = "c_e[6]-c_e[14]";
  const auto el1 = pointer_closure(1.0 / 100.0, 0.2, 2e6, 40, E), el2 = pointer_closure(1.0 / 200.0, 0.2, 2e6, 40, E);
  const auto h1 = pointer_closure(1.0 / 100.0, 0.2, 2e6, 40), h2 = pointer_closure(1.0 / 200.0, 0.2, 2e6, 40);
  printf("[ closure ] elastic channels: max %.3e %.3e J (E), %.3e %.3e J (total, H~), dissipated %.1e\n", el1.max,
         el2.max, h1.max, h2.max, el1.dissipated);
  EXPECT_EQ(el1.dissipated, 0.0);
  EXPECT_GT(el1.max / el2.max, 3.5);
  EXPECT_LT(el1.max / el2.max, 4.5);
  // the total conserves H~ (the pointer springs' curvature and the atoms' forces in element 14): O(dt^4)
  EXPECT_LT(h1.max, 0.1 * el1.max);
  EXPECT_GT(h1.max / h2.max, 10.0);
  // Verlet's bounded fluctuation, ~(2 pi/100)^2/8 of the oscillation energy (initial kinetic energy ~1.3e-19 J)
  EXPECT_LT(el1.max, 1e-3 * 1.3e-19);

  const auto p1 = pointer_closure(1.0 / 100.0, 4.0, 6e7, 40), p2 = pointer_closure(1.0 / 200.0, 4.0, 6e7, 40);
  printf("[ closure ] inelastic channels: final %.3e %.3e, max %.3e %.3e (of dissipated %.3e J)\n",
         p1.last / p1.dissipated, p2.last / p2.dissipated, p1.max / p1.dissipated, p2.max / p2.dissipated,
         p1.dissipated);
  EXPECT_GT(p1.dissipated, 0.1 * ice.e_hyst());
  EXPECT_LT(p1.max / p1.dissipated, 1e-3);
  report_row("T12 all channels elastic: error ratio dt -> dt/2", el1.max / el2.max, 4.0, 0.5,
             "second order of velocity Verlet without events");
  report_row("T12 inelastic channels: max energy error / dissipated (dt = T/100)", p1.max / p1.dissipated, 0.0, 1e-3,
             "energy book of compute dust/energy closes (rolling, sliding, twisting corrections)");
  EXPECT_GT(p1.max / p2.max, 3.0);    // second order with events (no O(dt) drift from the corrections)
}

// a channel switched off is absent: no torque/force from it, no history slot; with all three off the pair gives
// exactly the normal-only model, with or without fix dust/orient
TEST(PointerLammpsTest, ChannelsOffAreAbsent)
{
  const Tan t = ice_tangential();
  const double dt = 1e-11;
  {    // twisting no: a spin about the normal meets no resistance and nothing is stored for it
    Lmp L;
    L.cmds(pair_scene("dust/jkr twisting no", dt));
    L.cmd("set atom 1 omega 1e7 0 0");
    const auto s = series(L, "v_t1x", 500);
    for (double m : s) EXPECT_EQ(m, 0.0);
    EXPECT_EQ(history_size(L), 8);    // flag, event force, pointers (6)
    EXPECT_EQ(L.equal("c_e[12]"), 0.0);
  }
  {    // rolling no: pure rolling leaves only round-off torques (the sliding channel sees zeta ~ 1e-17 r)
    Lmp L;
    L.cmds(pair_scene("dust/jkr rolling no", dt));
    L.cmds({"set atom 1 omega 0 0 1e7", "set atom 2 omega 0 0 -1e7"});
    const auto s = series(L, "v_t1z", 500);
    for (double m : s) EXPECT_LT(std::fabs(m), 1e-9 * t.tp.k_r * t.sc.R * t.tp.xi_crit);
    EXPECT_EQ(history_size(L), 9);    // flag, event force, pointers (6), twist
  }
  {    // all off: no pointer or twist history at all
    Lmp L;
    L.cmds(pair_scene("dust/jkr rolling no sliding no twisting no", dt));
    EXPECT_EQ(history_size(L), 2);    // flag, event force
  }
  // a grazing collision with spin: all channels off == normal-only model without fix dust/orient (bitwise);
  // with the channels on the trajectory differs
  std::vector<double> x[3];
  for (int k = 0; k < 3; ++k) {
    Lmp L;
    auto setup = two_monomer_setup(ice.r, ice.rho, 2e-10, 1.5 * ice.v_stick(), ice.period() / 200.0,
                                   k == 2 ? "dust/jkr" : "dust/jkr rolling no sliding no twisting no", "ice_wada2007");
    if (k == 1) setup.erase(std::find(setup.begin(), setup.end(), "fix q all dust/orient"));
    L.cmds(setup);
    L.cmds({"set atom 1 y 3e-8", "set atom 1 omega 0 0 3e7"});
    L.cmd("run 3000 post no");
    x[k] = L.gather("x");
  }
  for (size_t i = 0; i < x[0].size(); ++i) EXPECT_EQ(x[0][i], x[1][i]);
  double diff = 0.0;
  for (size_t i = 0; i < x[0].size(); ++i) diff = std::max(diff, std::fabs(x[0][i] - x[2][i]));
  EXPECT_GT(diff, 1e-12);
}

// restart in the middle of a spinning, sliding contact (pointers, twist angle, quaternions) continues bitwise
TEST(PointerLammpsTest, RestartWithPointersAndQuaternions)
{
  const std::string restart = std::string(DUSTAGG_SCRATCH) + "/pointers.restart";
  std::vector<double> xa, va, wa, qa;
  double ea = 0;
  auto quats = [](Lmp &L) {
    int dim;
    auto **q = (double **) L.lmp->modify->get_fix_by_id("q")->extract("quat", dim);
    std::vector<double> out;
    for (int tag = 1; tag <= 2; ++tag)
      for (int k = 0; k < 4; ++k) out.push_back(q[L.lmp->atom->map(tag)][k]);
    return out;
  };
  const double dt = ice.period() / 100.0;
  {
    Lmp L;
    L.cmds(pair_scene("dust/jkr", dt));
    L.cmds({"fix nve all nve/sphere", "velocity a set 0 3.0 1.0 units box", "set atom 1 omega 4e7 -3e7 2e7"});
    L.cmd("run 700 post no");
    L.cmd("write_restart " + restart);
    L.cmd("run 700 post no");
    xa = L.gather("x");
    va = L.gather("v");
    wa = L.gather("omega");
    qa = quats(L);
    ea = L.equal("c_e[6]");
  }
  Lmp L;
  L.cmds({"read_restart " + restart, "comm_modify vel yes", "neighbor 2e-8 bin",
          "neigh_modify delay 0 every 1 check yes", "fix nve all nve/sphere", "fix q all dust/orient",
          "compute e all dust/energy", "thermo 0", "run 700 post no"});
  const auto xb = L.gather("x"), vb = L.gather("v"), wb = L.gather("omega");
  const auto qb = quats(L);
  for (size_t i = 0; i < xa.size(); ++i) {
    EXPECT_EQ(xa[i], xb[i]) << i;
    EXPECT_EQ(va[i], vb[i]) << i;
    EXPECT_EQ(wa[i], wb[i]) << i;
  }
  for (size_t i = 0; i < qa.size(); ++i) EXPECT_EQ(qa[i], qb[i]) << i;
  EXPECT_NEAR(L.equal("c_e[6]"), ea, 1e-12 * std::fabs(ea));
  EXPECT_GT(L.equal("c_e[10]+c_e[11]+c_e[12]"), 0.0);
}

// bad input around the orientation fix and the channel keywords
TEST(PointerLammpsTest, BadInput)
{
  auto scene = pair_scene("dust/jkr", 1e-12);
  auto without_fix = scene;
  without_fix.erase(std::find(without_fix.begin(), without_fix.end(), "fix q all dust/orient"));
  without_fix.push_back("run 0 post no");
  expect_error(without_fix, "requires fix dust/orient");
  auto partial = without_fix;
  partial.insert(partial.end() - 1, "fix q a dust/orient");
  expect_error(partial, "must be defined for group all");
  auto twice = scene;
  twice.insert(twice.end(), {"fix q2 all dust/orient", "run 0 post no"});
  expect_error(twice, "Only one fix dust/orient");
  auto incons = scene;
  incons.push_back("pair_style dust/jkr twisting no twisting_stiffness mindlin");
  expect_error(incons, "twisting_stiffness given with 'twisting no'");
  auto badkey = scene;
  badkey.push_back("fix q3 all dust/orient spin 3");
  expect_error(badkey, "unknown keyword 'spin'");
  auto badseed = scene;
  badseed.push_back("fix q3 all dust/orient init random -4");
  expect_error(badseed, "seed must be > 0");
  expect_error({"units si", "atom_style atomic", "region box block 0 1 0 1 0 1", "create_box 1 box",
                "fix q all dust/orient"},
               "requires atom attributes omega and radius");
  const std::string noxi = write_scratch_file("noxi.dust", "material m\n E 7e9\n nu 0.25\n gamma 0.1\nend\n");
  auto nox = scene;
  nox.insert(nox.end(), {"pair_coeff * * " + noxi + " m", "run 0 post no"});
  expect_error(nox, "has no xi_crit > 0");
}

// fix dust/orient: orientations from atom-style variables, and a rotation prescribed by fix move rotate is
// followed exactly (q(t) = rotation by 2 pi t/period about the axis, times q(0))
TEST(OrientLammpsTest, InitVariablesAndFixMoveRotate)
{
  Lmp L;
  auto scene = pair_scene("dust/jkr", 1e-11);
  scene.erase(std::find(scene.begin(), scene.end(), "fix q all dust/orient"));
  L.cmds(scene);
  L.cmds({"variable qw atom 1.0", "variable qx atom 0.0", "variable qy atom 2.0*(id==2)", "variable qz atom 0.5",
          "fix q all dust/orient init variables v_qw qx v_qy qz"});
  int dim;
  auto **q = (double **) L.lmp->modify->get_fix_by_id("q")->extract("quat", dim);
  auto *atom = L.lmp->atom;
  const double *q2 = q[atom->map(2)], *q1 = q[atom->map(1)];
  const double n2 = std::sqrt(1.0 + 4.0 + 0.25), n1 = std::sqrt(1.25);
  EXPECT_NEAR(q2[0], 1.0 / n2, 1e-15);
  EXPECT_NEAR(q2[2], 2.0 / n2, 1e-15);
  EXPECT_NEAR(q2[3], 0.5 / n2, 1e-15);
  EXPECT_NEAR(q1[0], 1.0 / n1, 1e-15);
  EXPECT_NEAR(q1[2], 0.0, 0.0);
  const Eigen::Quaterniond e1(q1[0], q1[1], q1[2], q1[3]);
  // rotate atom 1 about its own centre
  const double period = 2e-8, ax[3] = {0.0, 0.6, 0.8};
  L.cmd("fix mv a move rotate $(x[1]) 0 0 " + num(ax[0]) + " " + num(ax[1]) + " " + num(ax[2]) + " " + num(period));
  const int n = 1234;
  L.cmd("run " + std::to_string(n) + " post no");
  q = (double **) L.lmp->modify->get_fix_by_id("q")->extract("quat", dim);
  const double *qn = q[atom->map(1)];
  const double angle = 2.0 * JkrConst::pi * n * 1e-11 / period;
  const Eigen::Quaterniond ref = Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d(ax[0], ax[1], ax[2]))) * e1;
  EXPECT_NEAR(std::fabs(qn[0] * ref.w() + qn[1] * ref.x() + qn[2] * ref.y() + qn[3] * ref.z()), 1.0, 1e-12);
  // the quaternions are a per-atom array for dump custom and computes: f_q[1..4]
  L.cmd("compute qs all reduce sum f_q[1] f_q[2] f_q[3] f_q[4]");
  L.cmd("run 0 post no");
  q = (double **) L.lmp->modify->get_fix_by_id("q")->extract("quat", dim);
  for (int k = 0; k < 4; ++k) {
    const double sum = q[atom->map(1)][k] + q[atom->map(2)][k];
    EXPECT_NEAR(L.equal("c_qs[" + std::to_string(k + 1) + "]"), sum, 1e-14) << k;    // a few ulp
  }
  L.cmd("write_dump all custom " + std::string(DUSTAGG_SCRATCH) + "/q.dump id f_q[1] f_q[2] f_q[3] f_q[4]");
}

TEST(OrientLammpsTest, InitVariablesErrors)
{
  for (const auto &c : std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{"variable z atom 0.0", "fix q all dust/orient init variables z z z z"}, "quaternion of zero length"},
           {{"fix q all dust/orient init variables nope nope nope nope"}, "variable nope does not exist"},
           {{"variable e equal 1.0", "fix q all dust/orient init variables e e e e"}, "is not atom-style"},
           {{"variable w atom 1.0", "fix q all dust/orient init random 5 init variables w w w w"}, "only one of"}}) {
    Lmp L;
    auto scene = pair_scene("dust/jkr", 1e-11);
    scene.erase(std::find(scene.begin(), scene.end(), "fix q all dust/orient"));
    std::string msg;
    try {
      L.cmds(scene);
      L.cmds(c.first);
    } catch (std::exception &e) {
      msg = e.what();
    }
    EXPECT_NE(msg.find(c.second), std::string::npos) << "expected '" << c.second << "', got '" << msg << "'";
  }
}

DUSTTEST_MPI_MAIN
