// SPDX-License-Identifier: GPL-2.0-only
// Copyright (c) 2026 the DUSTAGG developers (LICENSE)
// LAMMPS-level scenarios of pair dust/jkr (docs/Howto_dust.rst, Validation: T2, T5, T12; newton, restart)
#include "report_rows.h"
#include "lammps_helpers.h"

#include "force.h"
#include "pair.h"

#include <algorithm>
#include <cstdio>

using namespace DustTest;

namespace {
const Ice ice;

// run until the pair has separated (gap > delta_c + 2 nm and receding) or max_steps; returns true if separated
bool run_until_separated(Lmp &L, int chunk, int max_steps)
{
  const double rsum = 2.0 * ice.r, dc = ice.scales().delta_c;
  for (int done = 0; done < max_steps; done += chunk) {
    L.cmd("run " + std::to_string(chunk) + " post no");
    if (L.equal("v_sep") > rsum + dc + 2e-9 && L.equal("v_vr") > 0.0) return true;
  }
  return false;
}
}    // namespace

// T2: quasi-static separation under displacement control.  Positions are imposed (run 0 evaluates the force at
// each); the contact survives to -delta_c, the force there is -5/9 F_c, it is gone just beyond, and the work from
// delta0 to the break is 1.542585 F_c delta_c.
TEST(JkrLammpsTest, QuasiStaticSeparationWorkT2)
{
  Lmp L;
  const auto sc = ice.scales();
  const double rsum = 2.0 * ice.r;
  L.cmds(two_monomer_setup(ice.r, ice.rho, -sc.delta0, 0.0, 1e-12, "dust/jkr", "ice_wada2007"));
  L.cmd("variable fx1 equal fx[1]");
  // delta = -delta_c + (delta0 + delta_c) u^2: nodes cluster at the square-root end of F(delta)
  const int n = 2000;
  double work = 0.0, prev_f = 0.0, prev_d = 0.0;
  for (int k = n; k >= 0; --k) {
    const double u = (double) k / n;
    const double delta = -sc.delta_c + (sc.delta0 + sc.delta_c) * u * u;
    const double half = 0.5 * (rsum - delta);
    L.cmd("set atom 1 x " + num(-half));
    L.cmd("set atom 2 x " + num(half));
    L.cmd("run 0 post no");
    // force on atom 2 along +x is the normal force F (positive repulsive)
    const double F = -L.equal("v_fx1");
    if (k == n) {
      EXPECT_NEAR(F / sc.Fc, 0.0, 1e-9);
    } else {
      work += 0.5 * (F + prev_f) * (prev_d - delta);    // work done against F by the pulling agent is -int F
    }
    prev_f = F;
    prev_d = delta;
  }
  // still in contact exactly at -delta_c; the rounding of positions ~1e-16 r shifts e = (delta+delta_c)/delta0
  // by ~1e-14, and at the double root a ~ sqrt(e): F/F_c moves by ~1e-7
  EXPECT_NEAR(prev_f / sc.Fc, -5.0 / 9.0, 1e-6);
  // trapezoid error with the u^2 grid is O(1/n^2) ~ 1e-7
  EXPECT_NEAR(-work / (sc.Fc * sc.delta_c), 1.542585, 2e-6);
  report_row("T2 F(-delta_c)/F_c at the break", prev_f / sc.Fc, -5.0 / 9.0, 1e-6,
             "JKR law at a = 6^(-2/3) a0 (Wada et al. 2007); pair dust/jkr in LAMMPS, ice r = 0.1 um");
  report_row("T2 work delta0 -> -delta_c [F_c delta_c]", -work / (sc.Fc * sc.delta_c), 1.542585, 2e-6,
             "E_break = U(-delta_c) - U(delta0) of the JKR law (Wada et al. 2007: 1.54 F_c delta_c)");
  // just beyond -delta_c the contact breaks and the force vanishes
  const double half = 0.5 * (rsum + sc.delta_c * (1.0 + 1e-6));
  L.cmd("set atom 1 x " + num(-half));
  L.cmd("set atom 2 x " + num(half));
  L.cmd("run 0 post no");
  EXPECT_EQ(L.equal("v_fx1"), 0.0);
  // and does not come back when moved inside -delta_c again (hysteresis: a new contact needs delta >= 0)
  L.cmd("set atom 1 x " + num(-0.5 * (rsum + 0.5 * sc.delta_c)));
  L.cmd("set atom 2 x " + num(0.5 * (rsum + 0.5 * sc.delta_c)));
  L.cmd("run 0 post no");
  EXPECT_EQ(L.equal("v_fx1"), 0.0);
  // the book: breaking at setup books U_N(-delta_c) = 0.935503 F_c delta_c (U_N(0) = 0)
  L.cmd("run 0 post no");
  EXPECT_NEAR(L.equal("c_e[3]") / (sc.Fc * sc.delta_c), 0.935503, 1e-6);
}

// T5: head-on sticking threshold with damping off; restitution at 2 v_s is sqrt(1 - 1/4) = 0.866
TEST(JkrLammpsTest, StickingThresholdT5)
{
  const double vs = ice.v_stick(), dt = ice.period() / 200.0, dc = ice.scales().delta_c;
  struct Run {
    double factor;
    bool separates;
  };
  for (const Run &c : {Run{0.97, false}, Run{1.03, true}, Run{2.0, true}}) {
    Lmp L;
    const double v = c.factor * vs;
    L.cmds(two_monomer_setup(ice.r, ice.rho, 2e-10, v, dt, "dust/jkr", "ice_wada2007"));
    const bool sep = run_until_separated(L, 500, 40000);
    EXPECT_EQ(sep, c.separates) << "v/v_s = " << c.factor;
    char q[64];
    std::snprintf(q, sizeof(q), "T5 separates at %.2f v_s (1 yes, 0 no; dt = T/200)", c.factor);
    report_row(q, sep ? 1.0 : 0.0, c.separates ? 1.0 : 0.0, 0.0,
               "sticks iff mu v^2/2 < E_hyst = 0.935503 F_c delta_c (v_s of compute dust/scales)");
    if (!c.separates) {
      // still bound: within the contact range
      EXPECT_LT(L.equal("v_sep"), 2.0 * ice.r + dc);
    }
    if (c.factor == 2.0) {
      // sample the outgoing speed once the pair is far apart (no force acts)
      EXPECT_NEAR(L.equal("v_vr") / v, std::sqrt(1.0 - 1.0 / 4.0), 0.01);
      report_row("T5 restitution e at 2 v_s (dt = T/200)", L.equal("v_vr") / v, std::sqrt(0.75), 0.01,
                 "e = sqrt(1 - v_s^2/v^2), energy balance with E_hyst = 0.935503 F_c delta_c (Thornton & Ning 1998)");
    }
  }
}

// threshold sharpness: the analytic v_s separates stick and bounce within +-0.5 %
TEST(JkrLammpsTest, StickingThresholdIsSharp)
{
  const double vs = ice.v_stick(), dt = ice.period() / 400.0;
  for (double f : {0.995, 1.005}) {
    Lmp L;
    L.cmds(two_monomer_setup(ice.r, ice.rho, 2e-10, f * vs, dt, "dust/jkr", "ice_wada2007"));
    const bool sep = run_until_separated(L, 1000, 200000);
    EXPECT_EQ(sep, f > 1.0) << f;
    char q[64];
    std::snprintf(q, sizeof(q), "T5 separates at %.3f v_s (1 yes, 0 no; dt = T/400)", f);
    report_row(q, sep ? 1.0 : 0.0, f > 1.0 ? 1.0 : 0.0, 0.0, "sharp threshold at v_s = sqrt(2 E_hyst/mu)");
  }
}

// T4: a small normal oscillation about delta0 has the period 2 pi sqrt(mu/k_n) with k_n = (6/5) E* a0
// (measured from velocity sign changes over 10 periods; 1e-3 covers the amplitude and dt effects)
TEST(JkrLammpsTest, SmallOscillationPeriodT4)
{
  Lmp L;
  const auto sc = ice.scales();
  const double T = ice.period(), dt = T / 1000.0;
  L.cmds(two_monomer_setup(ice.r, ice.rho, -1.002 * sc.delta0, 0.0, dt, "dust/jkr", "ice_wada2007"));
  L.cmd("fix fv all vector 1 v_vr");
  L.cmd("run 10500 post no");
  const auto s = L.fix_series("fv");
  std::vector<double> crossings;
  for (size_t k = 1; k < s.size(); ++k)
    if ((s[k - 1] < 0.0) != (s[k] < 0.0))    // linear interpolation of the zero
      crossings.push_back((k - 1 + s[k - 1] / (s[k - 1] - s[k])) * dt);
  ASSERT_GE(crossings.size(), 20u);
  const double measured = 2.0 * (crossings.back() - crossings.front()) / (crossings.size() - 1);
  EXPECT_NEAR(measured / T, 1.0, 1e-3);
  report_row("T4 normal oscillation period / 2 pi sqrt(mu/k_n) (dt = T/1000)", measured / T, 1.0, 1e-3,
             "small oscillation of the JKR law about delta0, k_n = (6/5) E* a0");
}

namespace {
double closure_error(Lmp &L, int steps, const std::string &expr)
{
  return closure_series(L, steps, expr).max;
}

// bound pair started 1 % of delta0 beyond equilibrium, at rest; the closure of EXPR (E: c_e[6]-c_e[14])
double bound_pair_closure(double dt_fraction, int periods, const std::string &expr = "c_e[6]-c_e[14]")
{
  Lmp L;
  const auto sc = ice.scales();
  const double dt = ice.period() * dt_fraction;
  L.cmds(two_monomer_setup(ice.r, ice.rho, -1.01 * sc.delta0, 0.0, dt, "dust/jkr", "ice_wada2007"));
  return closure_error(L, (int) std::lround(periods / dt_fraction), expr);
}

Closure collision_closure(double dt_fraction, const std::string &style, const std::string &file,
                          const std::string &material, double vfactor, double *book_sum = nullptr,
                          double *damped = nullptr, bool separates = true, const std::string &expr = "c_e[6]")
{
  Lmp L;
  const double dt = ice.period() * dt_fraction;
  auto setup = two_monomer_setup(ice.r, ice.rho, 2e-10, vfactor * ice.v_stick(), dt, style, material);
  setup[17] = "pair_coeff * * " + file + " " + material;
  L.cmds(setup);
  const Closure c = closure_series(L, (int) std::lround(8.0 / dt_fraction), expr);
  if (book_sum) *book_sum = L.equal("c_e[3]+c_e[4]");
  if (damped) *damped = L.equal("c_e[5]");
  if (separates) EXPECT_GT(L.equal("v_sep"), 2.0 * ice.r + ice.scales().delta_c) << "the pair must have separated";
  else EXPECT_LT(L.equal("v_sep"), 2.0 * ice.r + ice.scales().delta_c) << "the pair must have stuck";
  return c;
}
}    // namespace

// T12a: bound oscillation without events: second order in dt, and <= 1e-6 of the well depth
// U(0) - U(delta0) = 0.607 F_c delta_c at dt = T_n/200
TEST(JkrLammpsTest, EnergyClosureBoundPairSecondOrderT12)
{
  const auto sc = ice.scales();
  const double depth = 0.607083 * sc.Fc * sc.delta_c;
  const double e1 = bound_pair_closure(1.0 / 200.0, 5), e2 = bound_pair_closure(1.0 / 400.0, 5);
  EXPECT_LT(e1 / depth, 1e-6);
  EXPECT_GT(e1, 0.0);
  report_row("T12 bound pair: max energy error / well depth (dt = T/200)", e1 / depth, 0.0, 1e-6,
             "energy conservation of the undamped model (velocity Verlet, O(dt^2))");
  report_row("T12 bound pair: error ratio dt -> dt/2", e1 / e2, 4.0, 0.5, "second order of velocity Verlet");
  // velocity Verlet: error ratio 4 for dt -> dt/2 (3.5..4.5 allows the O(dt^4) term)
  EXPECT_GT(e1 / e2, 3.5);
  EXPECT_LT(e1 / e2, 4.5);
  // the total of compute dust/energy holds the modified energy's live part (element 14): it conserves H~, to
  // O(dt^4) (measured ratio 15.5; 0.02 of the E fluctuation at T/200)
  const double t1 = bound_pair_closure(1.0 / 200.0, 5, "c_e[6]"), t2 = bound_pair_closure(1.0 / 400.0, 5, "c_e[6]");
  printf("[ closure ] bound pair: E %.3e %.3e, total (H~) %.3e %.3e (dt = T/200, T/400)\n", e1, e2, t1, t2);
  EXPECT_LT(t1, 0.1 * e1);
  EXPECT_GT(t1 / t2, 10.0);
}

// T12b: collision with creation and breaking, damping off.  After the collision (the energy before vs after,
// events included) the closure error is <= 1e-6 E_hyst at dt = T_n/100 and T_n/200 (the restitution error of the
// located events; their book is the jump of Verlet's modified energy, dust_core_events.h); the largest excursion
// during the contact (Verlet's bounded O(dt^2) fluctuation) shrinks with dt.  The booked break + creation energies
// are E_hyst = 0.935503 F_c delta_c.
TEST(JkrLammpsTest, EnergyClosureCollisionT12)
{
  // Measured 2.7e-8 and 3.9e-8 E_hyst at 1.1 v_s (T_n/100, /200), 8.0e-8 and 3.2e-8 at 2 v_s (T_n/400, /800).
  // With the book on the step's works (E_tot continuous across the events) the closure held E - H~ of the event
  // samples: at 2 v_s 5e-3 at T_n/100, 4e-4 at T_n/400, converging like dt^{3/2} (dF/ddelta diverges at -delta_c).
  struct Case {
    double vf, frac;
  };
  for (const Case &k : {Case{1.1, 1.0 / 100.0}, Case{2.0, 1.0 / 400.0}}) {
    double b1 = 0, b2 = 0;
    const Closure c1 = collision_closure(k.frac, "dust/jkr", potentials(), "ice_wada2007", k.vf, &b1);
    const Closure c2 = collision_closure(0.5 * k.frac, "dust/jkr", potentials(), "ice_wada2007", k.vf, &b2);
    printf("[ closure ] v/v_s %.2f: final %.3e %.3e  max %.3e %.3e  (E_hyst units, dt = T/%.0f and half)\n", k.vf,
           c1.last / ice.e_hyst(), c2.last / ice.e_hyst(), c1.max / ice.e_hyst(), c2.max / ice.e_hyst(),
           1.0 / k.frac);
    const Closure e1 = collision_closure(k.frac, "dust/jkr", potentials(), "ice_wada2007", k.vf, nullptr, nullptr,
                                         true, "c_e[6]-c_e[14]");
    const Closure e2 = collision_closure(0.5 * k.frac, "dust/jkr", potentials(), "ice_wada2007", k.vf, nullptr,
                                         nullptr, true, "c_e[6]-c_e[14]");
    printf("[ closure ] v/v_s %.2f without element 14: final %.3e %.3e  max %.3e %.3e\n", k.vf,
           e1.last / ice.e_hyst(), e2.last / ice.e_hyst(), e1.max / ice.e_hyst(), e2.max / ice.e_hyst());
    EXPECT_LT(c1.last / ice.e_hyst(), 1e-6) << k.vf;
    EXPECT_LT(c2.last / ice.e_hyst(), 1e-6) << k.vf;
    // E fluctuates by O(dt^2) during the contact (element 14 removed); the total, which holds it, by far less
    // (measured 3.1e-6 and 7.9e-7 E_hyst at 1.1 v_s, T/100 and T/200, 3.2e-7 and 3.3e-8 at 2 v_s, T/400 and T/800:
    // 0.0024 ... 0.0002 of E's).  Two one-step dips set it before: the sample before the break, where the smooth
    // normal term of element 14 took k_n next to the fold (live_normal_shadow; 7.5e-6 at 1.1 v_s, T/100, 6.3e-6 and
    // 5.1e-6 at 2 v_s), and the creation sample, where the creation's H~ - E is not yet that of the steps after
    // (creation_live_offset; 5.2e-5 at 1.1 v_s, T/200, 3.3e-6 at 2 v_s, T/800)
    EXPECT_LT(e2.max, 0.5 * e1.max * 1.1) << k.vf;
    EXPECT_LT(c1.max, 0.25 * e1.max) << k.vf;
    EXPECT_LT(c2.max, 0.25 * e2.max) << k.vf;
    EXPECT_LT(c1.max / ice.e_hyst(), 1e-5) << k.vf;
    EXPECT_LT(c2.max / ice.e_hyst(), 1e-5) << k.vf;
    EXPECT_LT(c2.max, 0.5 * c1.max) << k.vf;    // the total's excursion falls with dt too
    EXPECT_NEAR(b2 / ice.e_hyst(), 1.0, 1e-6) << k.vf;    // E_hyst to its 6 digits
    char q[96];
    std::snprintf(q, sizeof(q), "T12 collision at %.1f v_s: energy error after / E_hyst (dt = T/%.0f)", k.vf,
                  2.0 / k.frac);
    report_row(q, c2.last / ice.e_hyst(), 0.0, 1e-6, "energy book of compute dust/energy closes (undamped)");
    std::snprintf(q, sizeof(q), "T12 collision at %.1f v_s: booked break + creation / E_hyst", k.vf);
    report_row(q, b2 / ice.e_hyst(), 1.0, 1e-6, "E_hyst = U(-delta_c) - U(0) = 0.935503 F_c delta_c of one cycle");
  }
}

// T12d: a bound pair pulled apart (0.9 delta0, receding at 1.5 and 3 v_s): one break, no creation.  The total of
// compute dust/energy keeps its level through the contact's last samples: in tension element 14 holds the normal
// spring's H~ - E as the break books it (live_normal_shadow: the path back past the fold), where the smooth
// (dt^2/12) k u^2, with k diverging at the fold, dipped at the sample before the break and came back with it.
// Measured over T/100 ... T/400: largest excursion 1.2e-7 ... 5.2e-6 E_hyst (the smooth term: 6.7e-6 ... 3.7e-4).
TEST(JkrLammpsTest, BreakKeepsTheTotalLevel)
{
  const auto sc = ice.scales();
  for (double vf : {1.5, 3.0}) {
    double worst = 0.0, first = 0.0, last = 0.0;
    for (double div : {100.0, 117.0, 141.0, 200.0, 233.0, 400.0}) {
      Lmp L;
      const double dt = ice.period() / div;
      L.cmds(two_monomer_setup(ice.r, ice.rho, -0.9 * sc.delta0, -vf * ice.v_stick(), dt, "dust/jkr", "ice_wada2007"));
      const Closure c = closure_series(L, (int) std::lround(4.0 * div), "c_e[6]");
      EXPECT_GT(L.equal("v_sep"), 2.0 * ice.r + sc.delta_c) << "the pair must have separated";
      EXPECT_GT(L.equal("c_e[3]"), 0.0) << "the break is booked";
      const double m = c.max / ice.e_hyst();
      printf("[ closure ] pulled apart at %.1f v_s, dt = T/%.0f: largest excursion %.3e E_hyst, final %.3e\n", vf, div, m,
             c.last / ice.e_hyst());
      worst = std::max(worst, m);
      if (div == 100.0) first = m;
      last = m;
    }
    EXPECT_LT(worst, 1e-5) << vf;
    EXPECT_LT(last, 0.25 * first) << vf;    // and it shrinks with dt (T/400 against T/100)
  }
}

// T12c: the same with damping on, the damping dissipation counted (viscoelastic and constant laws)
TEST(JkrLammpsTest, EnergyClosureWithDampingT12)
{
  // a test material file: ice with damping parameters (viscoelastic ~0.006 of critical, constant ~0.01 at r = 0.1 um)
  const std::string file = write_scratch_file(
      "ice_damped.dust", "material ice_damped\n E 7.0e9\n nu 0.25\n gamma 0.1\n xi_crit 8e-10\n t_vis 1e-13\n k_d 2e-10\nend\n");
  for (const char *law : {"viscoelastic", "constant"}) {
    double d1 = 0, d2 = 0;
    const std::string style = std::string("dust/jkr damping ") + law;
    // both collisions separate (creation, damping and breaking); near the threshold as in T12b
    const double vf = 1.2;
    const Closure c1 = collision_closure(1.0 / 100.0, style, file, "ice_damped", vf, nullptr, &d1);
    const Closure c2 = collision_closure(1.0 / 200.0, style, file, "ice_damped", vf, nullptr, &d2);
    printf("[ closure ] damping %s: damped %.3e E_hyst; final %.3e %.3e  max %.3e %.3e\n", law,
           d2 / ice.e_hyst(), c1.last / ice.e_hyst(), c2.last / ice.e_hyst(), c1.max / ice.e_hyst(),
           c2.max / ice.e_hyst());
    EXPECT_GT(d2, 1e-2 * ice.e_hyst()) << law;    // damping did dissipate
    EXPECT_LT(c1.last / ice.e_hyst(), 1e-3) << law;
    EXPECT_LT(c2.last, 0.5 * c1.last * 1.1 + 1e-9 * ice.e_hyst()) << law;
    EXPECT_LT(c2.max, 0.5 * c1.max * 1.1) << law;
  }
}

// newton on and off give the same trajectory (periodic cluster with ghost contacts)
TEST(JkrLammpsTest, NewtonOnEqualsOff)
{
  std::vector<double> x[2];
  const auto sc = ice.scales();
  for (int k = 0; k < 2; ++k) {
    Lmp L;
    const double a = 2.0 * ice.r - sc.delta0;
    L.cmds({"units si", "atom_style sphere", "atom_modify map array", "boundary p p p",
            std::string("newton ") + (k ? "off" : "on"), "comm_modify vel yes",
            "lattice sc " + num(a), "region box block 0 6 0 6 0 6", "create_box 1 box",
            "region cl block 0 3 0 3 0 3", "create_atoms 1 region cl",
            "displace_atoms all move -1.5 -1.5 -1.5",    // the cluster straddles the periodic boundaries
            "set type 1 diameter " + num(2.0 * ice.r), "set type 1 density " + num(ice.rho),
            "velocity all create 1.0 4928459 dist gaussian mom yes rot yes",
            "velocity all scale 1e-3",
            "pair_style dust/jkr", "pair_coeff * * " + potentials() + " ice_wada2007",
            "neighbor 2e-8 bin", "fix nve all nve/sphere", "fix q all dust/orient",
            "timestep " + num(ice.period() / 100.0), "thermo 0", "run 3000 post no"});
    x[k] = L.gather("x");
  }
  ASSERT_EQ(x[0].size(), x[1].size());
  for (size_t i = 0; i < x[0].size(); ++i) EXPECT_NEAR(x[0][i], x[1][i], 1e-12 * ice.r) << i;
}

// restart in the middle of a contact continues the uninterrupted trajectory bitwise (the damping force uses
// the stored delta history, not the half-step velocities, so this holds with damping on too)
TEST(JkrLammpsTest, RestartMidContactContinues)
{
  const std::string file = write_scratch_file(
      "ice_damped_r.dust", "material ice_damped\n E 7.0e9\n nu 0.25\n gamma 0.1\n xi_crit 8e-10\n t_vis 2e-12\nend\n");
  for (const char *style : {"dust/jkr", "dust/jkr damping viscoelastic"}) {
    const std::string restart = std::string(DUSTAGG_SCRATCH) + "/mid.restart";
    auto setup = two_monomer_setup(ice.r, ice.rho, 2e-10, 0.9 * ice.v_stick(), ice.period() / 200.0, style,
                                   "ice_damped");
    setup[17] = "pair_coeff * * " + file + " ice_damped";
    std::vector<double> xa, va;
    double booka = 0;
    {
      Lmp L;
      L.cmds(setup);
      L.cmd("run 3000 post no");
      L.cmd("write_restart " + restart);
      L.cmd("run 3000 post no");
      xa = L.gather("x");
      va = L.gather("v");
      booka = L.equal("c_e[6]");
    }
    Lmp L;
    L.cmds({"read_restart " + restart, "comm_modify vel yes", "neighbor 2e-8 bin",
            "neigh_modify delay 0 every 1 check yes", "fix nve all nve/sphere", "fix q all dust/orient",
            "compute e all dust/energy",
            "thermo 0", "run 3000 post no"});
    const auto xb = L.gather("x"), vb = L.gather("v");
    for (size_t i = 0; i < xa.size(); ++i) {
      EXPECT_EQ(xa[i], xb[i]) << style << " x " << i;
      EXPECT_EQ(va[i], vb[i]) << style << " v " << i;
    }
    EXPECT_NEAR(L.equal("c_e[6]"), booka, 1e-12 * std::fabs(booka)) << style;
    // still in contact after the restart
    EXPECT_LT(L.equal("x[2]-x[1]"), 2.0 * ice.r + ice.scales().delta_c);
  }
}

// two 'run' commands continue as one (setup does not update history or book damping twice)
TEST(JkrLammpsTest, SplitRunEqualsOneRun)
{
  std::vector<double> x[2];
  for (int k = 0; k < 2; ++k) {
    Lmp L;
    L.cmds(two_monomer_setup(ice.r, ice.rho, 2e-10, 1.5 * ice.v_stick(), ice.period() / 200.0, "dust/jkr",
                             "ice_wada2007"));
    if (k == 0) L.cmd("run 4000 post no");
    else {
      L.cmd("run 1234 post no");
      L.cmd("run 2766 post no");
    }
    x[k] = L.gather("x");
  }
  for (size_t i = 0; i < x[0].size(); ++i) EXPECT_EQ(x[0][i], x[1][i]);
}

// contact history survives neighbor-list rebuilds (here every step) for both normal laws: a bound pair is
// created once, so the creation book does not change while it oscillates
TEST(JkrLammpsTest, HistorySurvivesReneighboring)
{
  for (const char *law : {"jkr", "dmt"}) {
    Lmp L;
    const auto sc = ice.scales();
    auto setup = two_monomer_setup(ice.r, ice.rho, -1.05 * sc.delta0, 0.0, ice.period() / 200.0,
                                   std::string("dust/jkr normal ") + law, "ice_wada2007");
    setup[19] = "neigh_modify delay 0 every 1 check no";
    L.cmds(setup);
    L.cmd("run 0 post no");
    const double created = L.equal("c_e[4]");
    L.cmd("run 2000 post no");
    EXPECT_EQ(L.equal("c_e[4]"), created) << law;
    EXPECT_EQ(L.equal("c_e[3]"), 0.0) << law;    // never broken
    EXPECT_LT(L.equal("v_sep"), 2.0 * ice.r) << law;
  }
}

// single() as used by compute pair/local: contact flag, overlap, contact radius and normal force
TEST(JkrLammpsTest, SingleMatchesCompute)
{
  Lmp L;
  const auto sc = ice.scales();
  L.cmds(two_monomer_setup(ice.r, ice.rho, -0.5 * sc.delta0, 0.0, 1e-12, "dust/jkr", "ice_wada2007"));
  L.cmds({"compute pl all pair/local dist eng force p1 p2 p3 p4", "compute pf all reduce sum c_pl[3] inputs local",
          "compute pa all reduce sum c_pl[6] inputs local", "compute pc all reduce sum c_pl[4] inputs local", "variable fx1 equal fx[1]",
          "thermo_style custom step c_pf c_pa c_pc pe", "run 0 post no"});
  const auto ns = DustAgg::NormalJKR::evaluate(0.5 * sc.delta0, sc);
  EXPECT_NEAR(L.equal("c_pa") / sc.a0, ns.a / sc.a0, 1e-12);
  EXPECT_NEAR(L.equal("c_pc"), 1.0, 0.0);
  // pair/local 'force' is fforce*r = F_n; compare with the force on atom 2 from compute
  EXPECT_NEAR(L.equal("c_pf") / sc.Fc, -L.equal("v_fx1") / sc.Fc, 1e-12);
  EXPECT_NEAR(L.equal("pe") / (sc.Fc * sc.delta_c), ns.energy / (sc.Fc * sc.delta_c), 1e-12);
}

// units cgs, micro and nano give the same physics as si (material files are SI and converted)
TEST(JkrLammpsTest, UnitStylesAgree)
{
  struct U {
    const char *style;
    double L, M, T;    // SI size of the length, mass and time units
  };
  double ref = 0.0;
  for (const U &u : {U{"si", 1, 1, 1}, U{"cgs", 1e-2, 1e-3, 1}, U{"micro", 1e-6, 1e-15, 1e-6}, U{"nano", 1e-9, 1e-21, 1e-9}}) {
    Lmp L;
    auto setup = two_monomer_setup(ice.r / u.L, ice.rho * u.L * u.L * u.L / u.M, 2e-10 / u.L,
                                   1.5 * ice.v_stick() * u.T / u.L, ice.period() / 200.0 / u.T, "dust/jkr",
                                   "ice_wada2007");
    setup[0] = std::string("units ") + u.style;
    setup[6] = "region box block " + num(-2e-6 / u.L) + " " + num(2e-6 / u.L) + " " + num(-2e-6 / u.L) + " " +
        num(2e-6 / u.L) + " " + num(-2e-6 / u.L) + " " + num(2e-6 / u.L);
    setup[18] = "neighbor " + num(2e-8 / u.L) + " bin";
    L.cmds(setup);
    L.cmd("run 3000 post no");
    const double vr = L.equal("v_vr") * u.L / u.T;    // back to m/s
    if (ref == 0.0) ref = vr;
    EXPECT_NEAR(vr / ref, 1.0, 1e-9) << u.style;
    EXPECT_GT(vr, 0.0) << u.style;    // separated (1.5 v_s)
  }
}

DUSTTEST_MPI_MAIN
