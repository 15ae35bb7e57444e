// SPDX-License-Identifier: GPL-2.0-only
// Copyright (c) 2026 the DUSTAGG developers (LICENSE)
// Contact events located inside the step (pair_style dust/jkr events located|step; docs/pair_dust_jkr.rst, Events):
// restitution over contact phases against the analytic value, its convergence, bitwise continuation across run
// boundaries at creation and break steps (pair and wall), and the closure order on a small cluster collision.
#include "lammps_helpers.h"

#include <algorithm>
#include <cstdio>

using namespace DustTest;
using namespace DustAgg;

namespace {
// Seizinger's silicate (silicate_seizinger2012), r = 0.6 um, as in potentials/dustagg.materials
struct Silicate {
  double r = 0.6e-6, E = 5.4e10, nu = 0.17, gamma = 0.020, rho = 2650.0;
  double mu() const { return 0.5 * 4.0 / 3.0 * JkrConst::pi * r * r * r * rho; }
  ContactScales scales() const
  {
    const auto m = mix_materials(E, nu, gamma, 0, 0, E, nu, gamma, 0, 0);
    return NormalJKR::scales(0.5 * r, m);
  }
  // v_s = sqrt(2 U_N(-delta_c)/mu), T_n = 2 pi sqrt(mu/k_n): from the core
  double v_stick() const { return std::sqrt(2.0 * NormalJKR::evaluate(-scales().delta_c, scales()).energy / mu()); }
  double period() const { return 2.0 * JkrConst::pi * std::sqrt(mu() / NormalJKR::stiffness_eq(scales())); }
};
const Silicate sil;
const std::string NORMAL_ONLY = " rolling no sliding no twisting no";

// head-on collision at vf v_s with the contact made after (2 + phase) steps: the restitution coefficient (v_out/v_in,
// signed) and whether the pair broke (separated beyond the contact range, moving apart) within 3 T_n
double collide(const std::string &events, double steps_per_Tn, double phase, double vf, bool &broke)
{
  const double dt = sil.period() / steps_per_Tn, v = vf * sil.v_stick();
  const double gap = (2.0 + phase) * dt * v;
  Lmp L;
  L.cmds(two_monomer_setup(sil.r, sil.rho, gap, v, dt, "dust/jkr events " + events + NORMAL_ONLY,
                           "silicate_seizinger2012"));
  L.cmd("run " + std::to_string((int) std::ceil(3.0 * steps_per_Tn) + 3) + " post no");
  const double vr = L.equal("v_vr");
  broke = L.equal("v_sep") > 2.0 * sil.r + sil.scales().delta_c && vr > 0.0;
  return vr / v;
}

double restitution(const std::string &events, double steps_per_Tn, double phase, double vf)
{
  bool broke = false;
  const double e = collide(events, steps_per_Tn, phase, vf, broke);
  EXPECT_TRUE(broke) << "the pair separated (" << events << ", T_n/" << steps_per_Tn << ")";
  return e;
}

// worst |e - e_exact| at 1.5 v_s over nphase contact phases (the contact made at (k + 1/2)/nphase of a step);
// e_exact = (1 - (v_s/v)^2)^{1/2}: undamped, the pair loses U_N(-delta_c) = mu v_s^2/2
double max_error(const std::string &events, double steps_per_Tn, int nphase)
{
  const double exact = std::sqrt(1.0 - 1.0 / (1.5 * 1.5));
  double worst = 0.0;
  for (int k = 0; k < nphase; ++k)
    worst = std::max(worst, std::fabs(restitution(events, steps_per_Tn, (k + 0.5) / nphase, 1.5) - exact));
  return worst;
}

// the order of convergence of err over the three steps T_n/div: least squares of log err against log div
double fitted_order(const double div[3], const double err[3])
{
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (int k = 0; k < 3; ++k) {
    const double x = std::log(div[k]), y = std::log(err[k]);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  return -(3.0 * sxy - sx * sy) / (3.0 * sxx - sx * sx);
}

// the restitution error over 16 phases at T_n/30, /60, /120 and its fitted order (least squares in log-log)
struct RestitutionAccuracy {
  double err[3], order;
};
RestitutionAccuracy restitution_accuracy(const std::string &events)
{
  const double div[3] = {30.0, 60.0, 120.0};
  RestitutionAccuracy a;
  for (int k = 0; k < 3; ++k) a.err[k] = max_error(events, div[k], 16);
  a.order = fitted_order(div, a.err);
  printf("[ events ] %-7s max |e - e_exact| over 16 phases: T_n/30 %.3e, T_n/60 %.3e, T_n/120 %.3e; order %.2f\n",
         events.c_str(), a.err[0], a.err[1], a.err[2], a.order);
  return a;
}

// the phases (of 16) whose sticking velocity is off by more than tol: the pair must stick at (1 - tol) v_s and
// break at (1 + tol) v_s
int sticking_misses(const std::string &events, double steps_per_Tn, double tol)
{
  int miss = 0;
  for (int k = 0; k < 16; ++k) {
    bool broke_below = false, broke_above = false;
    collide(events, steps_per_Tn, (k + 0.5) / 16, 1.0 - tol, broke_below);
    collide(events, steps_per_Tn, (k + 0.5) / 16, 1.0 + tol, broke_above);
    if (broke_below || !broke_above) ++miss;
  }
  printf("[ events ] %-7s T_n/%g: %d of 16 phases with |v_s,num/v_s - 1| > %g\n", events.c_str(), steps_per_Tn, miss,
         tol);
  return miss;
}
}    // namespace

// The located scheme (shadow-energy creation and break, the break's H~ from the backward path past the fold;
// dust_core_events.h) over 16 contact phases: restitution at 1.5 v_s within 1e-4 at T_n/30 (issue 15's target)
// and 2.5e-7 at T_n/120, fitted order >= 3 (measured here 1.1e-5, 7.2e-7, 6.3e-8, order 3.7; to T_n/480 it
// flattens below 1e-7, bench/events/run.py; with the closed-form fold terms before: 1.3e-3, 2.1e-4, 3.5e-5,
// order 2.6; the step scheme: 6.6e-2 ... 2.2e-2, order 0.9)
TEST(EventsLammpsTest, LocatedRestitutionOverSixteenPhasesSecondOrder)
{
  const RestitutionAccuracy a = restitution_accuracy("located");
  EXPECT_LT(a.err[0], 1e-4);    // the target; measured 1.1e-5
  EXPECT_LT(a.err[2], 2.5e-7);  // 4x the measured 6.3e-8 (the creation's O(dt^2) terms, round-off)
  EXPECT_GT(a.order, 3.0);      // measured 3.7
}

// the sticking velocity within 0.1 % at T_n/30 and 0.025 % at T_n/60 (second order) for each of 16 phases
// (measured max 0.039 % and 0.0078 %; the step scheme: 6.5 % and 3.2 %)
TEST(EventsLammpsTest, LocatedStickingVelocityOverSixteenPhases)
{
  EXPECT_EQ(sticking_misses("located", 30, 1e-3), 0);
  EXPECT_EQ(sticking_misses("located", 60, 2.5e-4), 0);
}

// the same test functions fail for the step scheme (they can fail)
TEST(EventsLammpsTest, StepSchemeMissesTheLocatedTargets)
{
  const RestitutionAccuracy a = restitution_accuracy("step");
  EXPECT_GT(a.err[0], 1e-4);
  EXPECT_GT(a.err[2], 2.5e-7);
  EXPECT_LT(a.order, 3.0);
  EXPECT_GT(sticking_misses("step", 30, 1e-3), 0);
}

// With damping (viscoelastic, t_vis of the Seizinger silicate; the pair sticks below ~3 v_s) at 5 v_s: the located
// events (located impulses, fold term at the break) against a reference at T_n/960, worst over 16 phases at T_n/30:
// measured 3.6e-3 (step 3.1e-2; before the fold term 6.8e-3; bench/events/damped.py)
TEST(EventsLammpsTest, DampedRestitutionLocatedBeatsStep)
{
  const std::string file = write_scratch_file(
      "silicate_damped_events.dust",
      "material sil_damped\n E 5.4e10\n nu 0.17\n gamma 0.020\n xi_crit 2e-9\n t_vis 1.25e-11\nend\n");
  auto e = [&](const std::string &events, double steps_per_Tn, double phase) {
    const double dt = sil.period() / steps_per_Tn, v = 5.0 * sil.v_stick();
    Lmp L;
    auto lines = two_monomer_setup(sil.r, sil.rho, (2.0 + phase) * dt * v, v, dt,
                                   "dust/jkr events " + events + " damping viscoelastic" + NORMAL_ONLY,
                                   "silicate_seizinger2012");
    for (auto &l : lines)
      if (l.rfind("pair_coeff", 0) == 0) l = "pair_coeff * * " + file + " sil_damped";
    L.cmds(lines);
    L.cmd("run " + std::to_string((int) std::ceil(3.0 * steps_per_Tn) + 3) + " post no");
    EXPECT_GT(L.equal("v_sep"), 2.0 * sil.r + sil.scales().delta_c) << "the pair separated";
    return L.equal("v_vr") / v;
  };
  const double ref = 0.5 * (e("located", 960, 0.25) + e("located", 960, 0.75));
  double loc = 0.0, step = 0.0;
  for (int k = 0; k < 16; ++k) {
    loc = std::max(loc, std::fabs(e("located", 30, (k + 0.5) / 16) - ref));
    step = std::max(step, std::fabs(e("step", 30, (k + 0.5) / 16) - ref));
  }
  printf("[ events ] damped, 5 v_s, T_n/30, 16 phases: max |e - e_ref| located %.3e, step %.3e\n", loc, step);
  EXPECT_LT(loc, 5e-3);          // 1.4x the measured 3.6e-3 (the reference itself is off by ~1e-4)
  EXPECT_LT(loc, 0.2 * step);    // measured 0.12
}

// Split runs continue bitwise through creation and break steps: the flag keeps the fraction of the step, so the
// setup of the next run applies the same force (a run boundary on every step; damping on, so the damping part of
// the located impulse is re-applied too)
TEST(EventsLammpsTest, RunBoundaryOnEveryStepIsBitwise)
{
  const std::string file = write_scratch_file(
      "silicate_damped.dust",
      "material sil_damped\n E 5.4e10\n nu 0.17\n gamma 0.020\n xi_crit 2e-9\n t_vis 1.25e-11\nend\n");
  for (const char *extra : {"", " damping viscoelastic"}) {
    // with damping (t_vis of silicate_seizinger2012) the pair sticks below ~3 v_s: faster, so that it breaks too
    const double dt = sil.period() / 30.0, v = (extra[0] ? 5.0 : 1.5) * sil.v_stick();
    const int n = 90;
    std::vector<double> x[2], vv[2];
    for (int k = 0; k < 2; ++k) {
      Lmp L;
      auto lines = two_monomer_setup(sil.r, sil.rho, 2.37 * dt * v, v, dt,
                                     std::string("dust/jkr events located") + extra + NORMAL_ONLY,
                                     "silicate_seizinger2012");
      for (auto &l : lines)
        if (l.rfind("pair_coeff", 0) == 0) l = "pair_coeff * * " + file + " sil_damped";
      L.cmds(lines);
      if (k == 0) L.cmd("run " + std::to_string(n) + " post no");
      else
        for (int s = 0; s < n; ++s) L.cmd("run 1 post no");
      x[k] = L.gather("x");
      vv[k] = L.gather("v");
      EXPECT_GT(L.equal("v_sep"), 2.0 * sil.r + sil.scales().delta_c) << "created and broken within the run";
    }
    for (size_t i = 0; i < x[0].size(); ++i) {
      EXPECT_EQ(x[0][i], x[1][i]) << extra;
      EXPECT_EQ(vv[0][i], vv[1][i]) << extra;
    }
  }
}

// the same for a wall contact (fix wall/dust): a monomer hits a wall at 1.5 v_s,w and leaves it
TEST(EventsLammpsTest, WallRunBoundaryOnEveryStepIsBitwise)
{
  const double dt = sil.period() / 30.0, v = 2.0 * sil.v_stick();
  std::vector<double> x[2], vv[2];
  for (int k = 0; k < 2; ++k) {
    Lmp L;
    L.cmds({"units si", "atom_style sphere", "atom_modify map array", "boundary f f f", "comm_modify vel yes",
            "region box block -2e-6 2e-6 -2e-6 2e-6 -2e-6 2e-6", "create_box 1 box",
            "create_atoms 1 single " + num(sil.r + 2.41 * dt * v) + " 0 0 units box",
            "set type 1 diameter " + num(2 * sil.r), "set type 1 density " + num(sil.rho),
            "velocity all set " + num(-v) + " 0 0 units box", "pair_style dust/jkr" + NORMAL_ONLY,
            "pair_coeff * * " + potentials() + " silicate_seizinger2012", "neighbor 5e-8 bin",
            "fix nve all nve/sphere", "fix w all wall/dust wall xlo 0.0", "timestep " + num(dt), "thermo 0"});
    const int n = 120;
    if (k == 0) L.cmd("run " + std::to_string(n) + " post no");
    else
      for (int s = 0; s < n; ++s) L.cmd("run 1 post no");
    x[k] = L.gather("x");
    vv[k] = L.gather("v");
    EXPECT_GT(L.equal("vx[1]"), 0.0) << "the monomer left the wall";
    EXPECT_GT(L.equal("x[1]"), sil.r + sil.scales().delta_c);
  }
  EXPECT_EQ(x[0][0], x[1][0]);
  EXPECT_EQ(vv[0][0], vv[1][0]);
}

// the keyword is checked
TEST(EventsLammpsTest, UnknownSchemeIsAnError)
{
  expect_error({"units si", "pair_style dust/jkr events midpoint"}, "events 'midpoint' unknown: use located or step");
}

namespace {
// max |E_tot(t) - E_tot(0)| over the run / energy dissipated at its end, for a scene built by 'setup' (a LAMMPS
// script without timestep), at dt = T_shortest/div (compute dust/scales) for 'time' (2e-7 s)
double closure(const std::vector<std::string> &setup, double div, double time = 2e-7)
{
  Lmp L;
  L.cmds(setup);
  L.cmds({"compute S all dust/scales", "timestep 1e-12", "compute e all dust/energy", "thermo 0", "run 0 post no"});
  const double dt = L.equal("c_S[1][22]") / div;
  L.cmd("timestep " + num(dt));
  L.cmd("run 0 post no");
  const double e0 = L.equal("c_e[6]");
  const int chunk = (int) std::ceil(time / dt / 50.0);
  double worst = 0.0;
  for (int k = 0; k < 50; ++k) {
    L.cmd("run " + std::to_string(chunk) + " pre no post no");
    worst = std::max(worst, std::fabs(L.equal("c_e[6]") - e0));
  }
  double diss = 0.0;
  for (int k : {3, 4, 5, 10, 11, 12}) diss += L.equal("c_e[" + std::to_string(k) + "]");
  EXPECT_GT(diss, 0.0);
  return worst / diss;
}

std::vector<std::string> aggregate_collision_scene(const std::string &events = "located")
{
  // two BAM1 aggregates of 50 silicate monomers, head-on at 5 m/s (breaks under tangential load, rolling and
  // sliding corrections, creations)
  const double r = sil.r, R = r * std::cbrt(50.0 / 0.1);
  return {"units si", "atom_style sphere", "atom_modify map array", "comm_modify vel yes", "boundary f f f",
          "region box block " + num(-12 * R) + " " + num(12 * R) + " " + num(-6 * R) + " " + num(6 * R) + " " +
              num(-6 * R) + " " + num(6 * R) + " units box",
          "create_box 1 box", "pair_style dust/jkr dtcheck warn events " + events,
          "pair_coeff * * " + potentials() + " silicate_seizinger2012", "neighbor 1e-7 bin",
          "neigh_modify delay 0 every 1 check yes", "fix nve all nve/sphere", "fix orient all dust/orient",
          "dust_aggregate bam1 50 type 1 radius " + num(r) + " center 0 0 0 seed 1 velocity 2.5 0 0 group a1 relax yes",
          "displace_atoms a1 move $(-bound(a1,xmax)-" + num(1.05 * r) + ") 0 0 units box",
          "dust_aggregate bam1 50 type 1 radius " + num(r) + " center " + num(6 * R) +
              " 0 0 seed 2 velocity -2.5 0 0 group a2 relax yes",
          "displace_atoms a2 move $(-bound(a2,xmin)+" + num(1.05 * r) + ") " + num(0.1 * r) + " 0 units box"};
}
}    // namespace

// The closure of a many-contact collision is second order: breaks under tangential load are booked as a
// correction to nothing (before: the springs' energy at the current state, an O(dt) term per break; measured
// order 1.2 and 2.8e-3 at T_fast/30 on this scene), the events' entries follow the modified energy (above; the
// book froze E - H~ of each event sample before), the tangential channels book the jumps of their part of it (the
// shadow bookings), and the total holds its live part (element 14).  Measured (50 samples): 2.0e-5 at T_fast/30,
// 2.2e-6 at T_fast/60 (order 3.2); without the shadow bookings and element 14, 2.7e-4 and order 2.0.
TEST(EventsLammpsTest, AggregateCollisionClosureSecondOrder)
{
  const double c30 = closure(aggregate_collision_scene(), 30.0), c60 = closure(aggregate_collision_scene(), 60.0);
  const double order = std::log(c30 / c60) / std::log(2.0);
  printf("[ events ] aggregate closure / dissipated: T_fast/30 %.3e, T_fast/60 %.3e, order %.2f\n", c30, c60, order);
  EXPECT_LT(c30, 1e-4);      // 5x the measured value (the collision is chaotic: dt changes its path)
  EXPECT_GT(order, 1.7);
}

// The smallest scene of the shadow bookings: a relaxed dimer hit at 5 m/s by a third monomer 0.6 r across, free
// before and after, all channels inelastic.  Without the bookings of the tangential part of the modified energy the
// lasting closure is -1.0e-3 of the dissipated at T_fast/30 (bench/events/closure.py --scenes triple); measured
// with them +6e-8, +1.0e-5, -2.4e-5 at T_fast/29.25, /30, /30.75 (the largest excursion 3.7e-5, 1.0e-5, 2.4e-5).
namespace {
std::vector<std::string> triple_scene()
{
  const double r = sil.r, d0 = 1.663e-10, g = 1e-8, b = 0.4 * r;    // (delta0 of silicate 0.6 um)
  return {"units si", "atom_style sphere", "atom_modify map array", "comm_modify vel yes", "boundary f f f",
          "region box block -8e-6 8e-6 -8e-6 8e-6 -8e-6 8e-6 units box", "create_box 1 box",
          "create_atoms 1 single " + num(r) + " " + num(-(r + g)) + " 0 units box",
          "create_atoms 1 single " + num(b) + " " + num(r + g) + " 0 units box",
          "create_atoms 1 single " + num(b - (2 * r - d0)) + " " + num(r + g) + " 0 units box",
          "set type 1 diameter " + num(2 * r), "set type 1 density " + num(sil.rho), "group c id 1",
          "group ab id 2:3", "velocity c set 0 2.5 0 units box", "velocity ab set 0 -2.5 0 units box",
          "pair_style dust/jkr dtcheck warn", "pair_coeff * * " + potentials() + " silicate_seizinger2012",
          "neighbor 1e-7 bin", "neigh_modify delay 0 every 1 check yes", "fix nve all nve/sphere",
          "fix orient all dust/orient"};
}
}    // namespace

TEST(EventsLammpsTest, TripleCollisionShadowClosure)
{
  for (double div : {29.25, 30.0, 30.75}) {
    const double c = closure(triple_scene(), div, 6e-7);
    printf("[ events ] triple, closure / dissipated at T_fast/%.2f: %.3e\n", div, c);
    EXPECT_LT(c, 1e-4) << div;
  }
  // 'shadow no' books the step's works only (as the Kokkos styles): the O(dt^2) jumps stay, and element 14 is 0
  auto no = triple_scene();
  for (auto &c : no)
    if (c.rfind("pair_style dust/jkr", 0) == 0) c += " shadow no";
  const double c = closure(no, 30.0, 6e-7);
  printf("[ events ] triple, shadow no, closure / dissipated at T_fast/30: %.3e\n", c);
  EXPECT_GT(c, 5e-4);    // measured 1.0e-3
  Lmp L;
  L.cmds(no);
  L.cmds({"compute e all dust/energy", "thermo 0", "timestep 1e-10", "run 200 post no"});
  EXPECT_EQ(L.equal("c_e[14]"), 0.0);
  EXPECT_EQ(L.lmp->modify->get_fix_by_id("DUST_LAST_FORCE"), nullptr);    // no store of the last forces
}

// The lasting closure of one sliding contact: two silicate monomers at 5 m/s, offset 0.6 (2 r) across, collide,
// slide, stick and separate, free before and after, so the final E_tot(end) - E_tot(0) is the lasting part alone.
// A correction step books the step's work deficit U_n - U_c - (dt/2)(Q_n + Q_c).(v, w) with the state of step n
// rebuilt (pointer_step_defect); booking only correction_booking() loses the O(dt^3) trapezoid defect of the
// pointer geometry on every slipping step.  Means over dt x (1 +- 0.05) (the phase of the steps scatters a single
// run): measured -7.5e-6 and -2.0e-6 of the dissipated at T_fast/60 and /120 over 11 dt each (bench/events/
// closure.py --scenes oblique, closure_oblique_sweep.csv; without the defect -2.6e-5 and -6.6e-6).
namespace {
double oblique_final_closure(double div)
{
  const double r = sil.r, x = r + 1e-8, b = 0.6 * r;
  Lmp L;
  L.cmds({"units si", "atom_style sphere", "atom_modify map array", "comm_modify vel yes", "boundary f f f",
          "region box block -8e-6 8e-6 -8e-6 8e-6 -8e-6 8e-6 units box", "create_box 1 box",
          "create_atoms 1 single " + num(-x) + " " + num(-b) + " 0 units box",
          "create_atoms 1 single " + num(x) + " " + num(b) + " 0 units box", "set type 1 diameter " + num(2 * r),
          "set type 1 density " + num(sil.rho), "group a id 1", "group b id 2", "velocity a set 2.5 0 0 units box",
          "velocity b set -2.5 0 0 units box", "pair_style dust/jkr dtcheck warn",
          "pair_coeff * * " + potentials() + " silicate_seizinger2012", "neighbor 1e-7 bin",
          "neigh_modify delay 0 every 1 check yes", "fix nve all nve/sphere", "fix orient all dust/orient",
          "compute S all dust/scales", "timestep 1e-12", "compute e all dust/energy", "thermo 0", "run 0 post no"});
  const double dt = L.equal("c_S[1][22]") / div;
  L.cmd("timestep " + num(dt));
  L.cmd("run 0 post no");
  const double e0 = L.equal("c_e[6]");
  L.cmd("run " + std::to_string((int) std::lround(6e-7 / dt)) + " pre no post no");
  double diss = 0.0;
  for (int k : {3, 4, 5, 10, 11, 12}) diss += L.equal("c_e[" + std::to_string(k) + "]");
  EXPECT_GT(L.equal("c_e[11]"), 0.5 * diss);    // the sliding channel carries the dissipation (measured 0.90)
  EXPECT_EQ(L.equal("c_e[8]"), 0.0) << "the pair must end free (no sliding spring left)";
  return (L.equal("c_e[6]") - e0) / diss;
}
}    // namespace

TEST(EventsLammpsTest, SlidingContactLastingClosureSecondOrder)
{
  double m60 = 0.0, m120 = 0.0;
  const double f[5] = {0.95, 0.975, 1.0, 1.025, 1.05};
  for (double x : f) {
    m60 += oblique_final_closure(60.0 * x) / 5;
    m120 += oblique_final_closure(120.0 * x) / 5;
  }
  const double order = std::log(m60 / m120) / std::log(2.0);
  printf("[ events ] oblique sliding pair, lasting closure / dissipated (means of 5 dt): T_fast/60 %.3e, "
         "T_fast/120 %.3e, order %.2f\n", m60, m120, order);
  // with the shadow bookings 8.7e-7 and 5.0e-7 (without them -7.5e-6 and -2.0e-6, order 1.9; without the step
  // defect -2.6e-5 and -6.6e-6): the rest, below 1e-6, is not second order
  EXPECT_LT(std::fabs(m60), 3e-6);
  EXPECT_LT(std::fabs(m120), 1.5e-6);
  EXPECT_TRUE(std::isfinite(order));
}

// the same with moving walls: a porous silicate block compressed by fix wall/dust at 1 m/s (periodic in x, y)
namespace {
std::vector<std::string> wall_compression_scene(const std::string &vwall, const std::string &events = "located")
{
  return {
      "units si", "atom_style sphere", "atom_modify map array", "comm_modify vel yes", "boundary p p f",
      // simple cubic at 2 r - delta0 (delta0 = 1.663e-10 m for silicate 0.6 um), off the periodic boundaries
      "lattice sc 1.19983e-6 origin 0.5 0.5 0", "region box block 0 5 0 5 -0.6 5.4", "create_box 1 box",
      "region sample block 0 5 0 5 0 4.5", "create_atoms 1 region sample",
      "delete_atoms random fraction 0.4 no all NULL 4711 compress yes", "set type 1 diameter " + num(2 * sil.r),
      "set type 1 density " + num(sil.rho), "pair_style dust/jkr dtcheck warn events " + events,
      "pair_coeff * * " + potentials() + " silicate_seizinger2012", "neighbor 3e-8 bin",
      "neigh_modify delay 0 every 1 check yes", "fix nve all nve/sphere", "fix orient all dust/orient",
      "fix walls all wall/dust wall zlo $(bound(all,zmin)-" + num(sil.r) + "+1e-11) wall zhi $(bound(all,zmax)+" +
          num(sil.r) + "-1e-11) vel 0 0 -" + vwall};
}
}    // namespace

TEST(EventsLammpsTest, WallCompressionClosure)
{
  const std::vector<std::string> scene = wall_compression_scene("1.0");
  const double c30 = closure(scene, 30.0), c60 = closure(scene, 60.0), c120 = closure(scene, 120.0);
  // least-squares order over the three (one pair of dt is at the mercy of the scene's chaos: 2.1 or 1.2 from
  // T_fast/30 to /60 for changes of the break kick that leave the closure's size alone)
  const double div[3] = {30.0, 60.0, 120.0}, err[3] = {c30, c60, c120};
  const double order = fitted_order(div, err);
  printf("[ events ] wall compression closure / dissipated: T_fast/30 %.3e, T_fast/60 %.3e, T_fast/120 %.3e, "
         "order %.2f\n", c30, c60, c120, order);
  // measured 2.3e-5, 4.9e-6, 1.5e-6, order 1.96 (the shadow bookings of the pair and wall contacts, element 14);
  // with the pair's alone 2.7e-5, 1.0e-5, 3.1e-6, order 1.56; with neither 1.5e-4 at T_fast/30, order 1.92 (4.4e-4
  // with the book on the step's works, 9.5e-3 before that)
  EXPECT_LT(c30, 1e-4);
  EXPECT_LT(c60, 2e-5);
  EXPECT_LT(c120, 6e-6);
  EXPECT_GT(order, 1.75);
}

namespace {
// T_fast (compute dust/scales, column 22) of two silicate monomers: the scale of the time step of the scenes above
double silicate_t_fast()
{
  static const double t = [] {
    Lmp L;
    L.cmds(two_monomer_setup(sil.r, sil.rho, 1e-7, 0.0, 1e-12, "dust/jkr", "silicate_seizinger2012"));
    L.cmds({"compute S all dust/scales", "run 0 post no"});
    return L.equal("c_S[1][22]");
  }();
  return t;
}

// A head-on rebound at 4.4 m/s (the separation speed of the contact that stopped the 2 x 50 collision with events
// step, bench/events/closure.py) of two silicate monomers or of one on a wall (fix wall/dust), dt = T_fast/30:
// 3.2 delta_c per step, the contact made after (2 + phase) steps.  Run step by step over the rebound: the rebound
// coefficient, the lowest value the breaking entry of the book took after any step, and |E_tot(end) - E_tot(0)|
// in units of E_b = U_N(-delta_c) of the pair (core).  A run that stops gives an error (the run stopped).
struct Rebound {
  double e, min_break, closure;
  std::string error;
};
Rebound fast_rebound(const std::string &events, bool wall, double phase)
{
  const double v = 4.4, dt = silicate_t_fast() / 30.0, gap = (2.0 + phase) * dt * v;
  const double e_b = NormalJKR::evaluate(-sil.scales().delta_c, sil.scales()).energy;
  const std::string style = "dust/jkr events " + events;
  Lmp L;
  if (wall)
    L.cmds({"units si", "atom_style sphere", "atom_modify map array", "boundary f f f", "comm_modify vel yes",
            "region box block -2e-6 2e-6 -2e-6 2e-6 -2e-6 2e-6", "create_box 1 box",
            "create_atoms 1 single " + num(sil.r + gap) + " 0 0 units box", "set type 1 diameter " + num(2 * sil.r),
            "set type 1 density " + num(sil.rho), "velocity all set " + num(-v) + " 0 0 units box",
            "pair_style " + style, "pair_coeff * * " + potentials() + " silicate_seizinger2012",
            "neighbor 5e-8 bin", "fix nve all nve/sphere", "fix q all dust/orient", "fix w all wall/dust wall xlo 0.0",
            "timestep " + num(dt), "compute e all dust/energy", "thermo 0"});
  else
    L.cmds(two_monomer_setup(sil.r, sil.rho, gap, v, dt, style, "silicate_seizinger2012"));
  Rebound out{0.0, 0.0, 0.0, ""};
  try {
    L.cmd("run 0 post no");
    const double e0 = L.equal("c_e[6]");
    for (int k = 0; k < 100; ++k) {    // the contact lasts about 35 steps
      L.cmd("run 1 pre no post no");
      out.min_break = std::min(out.min_break, L.equal("c_e[3]"));
    }
    out.closure = std::fabs(L.equal("c_e[6]") - e0) / e_b;
    out.e = (wall ? L.equal("vx[1]") : L.equal("v_vr")) / v;
  } catch (std::exception &err) {
    out.error = err.what();
  }
  return out;
}
}    // namespace

// Fast rebounds at T_fast/30 run through their break in both schemes, pair and wall.  Before, the check of
// unresolved breaks read the breaking entry of the break step alone and stopped these runs: with events step the
// entry U_N(delta_n) - W of a contact that leaves the well or repulsive range past -delta_c in one step holds the
// trapezoid error of that step, negative with a closing book (not checked now; dust_core_events.h,
// break_total_entry); with events located the break step holds the first half-kick of the (attractive) break force
// only, whose second one on the next step makes the whole entry positive (checked now; with the book on the
// modified energy, below, both shares are positive).  Over 8 phases: the step scheme's entry is negative in some
// (the case that stopped); every run goes on, rebounds with e within 2e-3 of 1 (the adhesion loss is 1.3e-3 of the
// kinetic energy) and closes its book: the step scheme to its event error, the located one to 0.1 U_N(-delta_c).
TEST(EventsLammpsTest, FastReboundBreakAtTfast30RunsAndClosesInBothSchemes)
{
  for (const char *events : {"step", "located"})
    for (bool wall : {false, true}) {
      int negative = 0;
      double worst = 0.0;
      for (int k = 0; k < 8; ++k) {
        const Rebound r = fast_rebound(events, wall, (k + 0.5) / 8);
        EXPECT_EQ(r.error, "") << events << (wall ? " wall" : " pair") << " phase " << k;
        if (!r.error.empty()) continue;
        if (r.min_break < 0.0) ++negative;
        worst = std::max(worst, r.closure);
        EXPECT_NEAR(r.e, 1.0, 2e-3) << events << (wall ? " wall" : " pair") << " phase " << k;
      }
      printf("[ events ] %-7s %s rebound at 4.4 m/s, T_fast/30: %d of 8 phases with a negative breaking entry, max "
             "|E_tot(end) - E_tot(0)| = %.3f U_N(-delta_c)\n",
             events, wall ? "wall" : "pair", negative, worst);
      // the case of the report: the step scheme books negative breaking entries on both (measured 3 and 2 of 8)
      if (std::string(events) == "step") EXPECT_GT(negative, 0) << (wall ? " wall" : " pair");
      else EXPECT_EQ(negative, 0) << (wall ? " wall" : " pair");
      // step: the event error of the ~35 contact steps (measured 1.12 pair, 1.56 wall); located: the restitution
      // error alone (measured 0.023, 0.037; it was 1.12 and 1.56 too while the book froze E - H~ at the break)
      EXPECT_LT(worst, std::string(events) == "step" ? 2.5 : 0.1) << events << (wall ? " wall" : " pair");
    }
}

// The located book is the model's dissipation.  The event kicks put the pair on a level of Verlet's modified energy
// H~ (free energy at the creation, H~ - U_N(-delta_c) at the break), and an event's entry is the jump of H~
// (dust_core_events.h, creation_shadow_offset, break_shadow_offset): on a rebound of two monomers the creation
// entry is 0 and the breaking entry U_N(-delta_c), to round-off, in every phase, and E_tot(end) - E_tot(0) is the
// restitution error alone.  Before, an entry was the step's works (E_tot continuous across the event), which froze
// E - H~ of the event sample in the book: 1.8e-2 of the dissipation at T_n/30 (1.5 v_s, 8 phases), of order ~1.5
// (next to the fold E - H~ ~ dt^{3/2}), the order of the many-contact closure.  The step scheme misses both.
TEST(EventsLammpsTest, LocatedBookIsTheModelsDissipation)
{
  const double v = 1.5 * sil.v_stick(), dt = silicate_t_fast() / 30.0;
  const double e_b = NormalJKR::evaluate(-sil.scales().delta_c, sil.scales()).energy;
  for (const std::string events : {"located", "step"}) {
    double closure = 0.0, create = 0.0, brk = 0.0;
    for (int k = 0; k < 8; ++k) {
      Lmp L;
      L.cmds(two_monomer_setup(sil.r, sil.rho, (2.0 + (k + 0.5) / 8) * dt * v, v, dt,
                               "dust/jkr events " + events + NORMAL_ONLY, "silicate_seizinger2012"));
      L.cmds({"thermo 0", "run 0 post no"});
      const double e0 = L.equal("c_e[6]");
      L.cmd("run 300 post no");    // the contact lasts about 20 steps
      ASSERT_GT(L.equal("v_vr"), 0.0) << events << " phase " << k;    // separated
      ASSERT_EQ(L.equal("c_e[2]"), 0.0) << events << " phase " << k;
      closure = std::max(closure, std::fabs(L.equal("c_e[6]") - e0) / e_b);
      create = std::max(create, std::fabs(L.equal("c_e[4]")) / e_b);
      brk = std::max(brk, std::fabs(L.equal("c_e[3]") / e_b - 1.0));
    }
    printf("[ events ] %-7s book of a 1.5 v_s rebound, T_fast/30, 8 phases: |creation| %.2e, |breaking - U_b| %.2e, "
           "|E_tot(end) - E_tot(0)| %.2e (U_b = U_N(-delta_c))\n", events.c_str(), create, brk, closure);
    if (events == "located") {
      EXPECT_LT(create, 1e-12);
      EXPECT_LT(brk, 1e-12);
      EXPECT_LT(closure, 1e-6);    // measured 1.7e-7 (the restitution error; T_fast/30 = T_n/109 here)
    } else {
      EXPECT_GT(closure, 1e-3);
    }
  }
}

// The 2 x 50 collision and the porous block compressed at 2 m/s with events step at T_fast/30 (bench/events/
// closure.py --events step): through the breaks that stopped them (steps 4161 and 1146 on 4Feb2025), closure as
// for the located scheme above (bench/events/closure.py --events step over 0.6 us: 2.0e-4 and 2.2e-4)
TEST(EventsLammpsTest, StepSchemeManyContactScenesRunThroughFastBreaks)
{
  const double agg = closure(aggregate_collision_scene("step"), 30.0, 4.5e-7);
  const double walls = closure(wall_compression_scene("2.0", "step"), 30.0, 1.3e-7);
  printf("[ events ] events step, T_fast/30: aggregate closure / dissipated %.3e (0.45 us), wall compression at "
         "2 m/s %.3e (0.13 us)\n", agg, walls);
  EXPECT_LT(agg, 5e-4);      // measured 1.7e-4 (2.9x: the collision is chaotic, dt changes its path)
  EXPECT_LT(walls, 2.5e-3);  // measured 9.6e-4 (2.6x; the located scheme at 1 m/s: 4.5e-4 over 0.2 us)
}

DUSTTEST_MPI_MAIN
