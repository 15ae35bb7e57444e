// SPDX-License-Identifier: GPL-2.0-only
// Copyright (c) 2026 the DUSTAGG developers (LICENSE)
// Unit tests of the device-agnostic contact core (no LAMMPS): JKR (Johnson et al. 1971; Wada et al. 2007) and the
// small-oscillation stiffness (docs/Howto_dust.rst).
#include "report_rows.h"
#include "dust_contact_core.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace DustAgg;

namespace {
// a few (R, E*, gamma) sets: Wada ice and quartz monomers, Seizinger SiO2, an unequal-radius pair
struct Case {
  double R, Estar, gamma;
};
std::vector<Case> cases()
{
  const double Eice = 7.0e9 / (2.0 * (1.0 - 0.25 * 0.25)), Eq = 5.4e10 / (2.0 * (1.0 - 0.17 * 0.17));
  return {{0.5e-7, Eice, 0.1}, {0.5e-7, Eq, 0.025}, {0.3e-6, Eq, 0.02}, {reduced_radius(15e-9, 30e-9), Eq, 0.07}};
}

// reference a/a0 in extended precision: Newton on 3 y^4 - 2 y = d (y = sqrt(a/a0)) from above
long double reference_ratio(long double d)
{
  long double y = 2.0L + sqrtl(sqrtl(fabsl(d)));
  for (int k = 0; k < 200; ++k) {
    const long double g = 3.0L * y * y * y * y - 2.0L * y - d, dg = 12.0L * y * y * y - 2.0L;
    const long double step = g / dg;
    y -= step;
    if (fabsl(step) < 1e-21L * y) break;
  }
  return y * y;
}
}    // namespace

// T1: F/F_c at the landmarks of the JKR curve (docs/Howto_dust.rst, Normal contact); tolerance 1e-12 (solver
// accuracy)
TEST(JkrTest, LandmarksT1)
{
  for (const auto &c : cases()) {
    const ContactScales sc = jkr_scales(c.R, c.Estar, c.gamma);
    auto F = [&](double delta) { return NormalJKR::evaluate(delta, sc).force / sc.Fc; };
    auto s = [&](double delta) { return jkr_contact_radius(delta, sc) / sc.a0; };
    EXPECT_NEAR(F(sc.delta0), 0.0, 1e-12);
    EXPECT_NEAR(s(sc.delta0), 1.0, 1e-12);
    EXPECT_NEAR(F(0.0), -8.0 / 9.0, 1e-12);
    EXPECT_NEAR(s(0.0), 0.763142828368888, 1e-12);
    EXPECT_NEAR(F(-sc.delta_c), -5.0 / 9.0, 1e-12);
    EXPECT_NEAR(s(-sc.delta_c), 0.302853432138690, 1e-12);
    // load-controlled maximum of attraction: F = -F_c at delta = -0.480750 delta_c (a/a0 = 2^{-2/3})
    const double s_max = std::pow(2.0, -2.0 / 3.0);
    const double delta_max = jkr_delta_ratio(s_max) * sc.delta0;
    EXPECT_NEAR(delta_max / sc.delta_c, -0.480750, 1e-6);    // table gives 6 digits
    EXPECT_NEAR(F(delta_max), -1.0, 1e-12);
    EXPECT_NEAR(s(delta_max), s_max, 1e-12);
    EXPECT_GT(F(delta_max * 1.01), -1.0);
    EXPECT_GT(F(delta_max * 0.99), -1.0);
    // delta_c/delta0 = (9/16)^{1/3}
    EXPECT_NEAR(sc.delta_c / sc.delta0, std::cbrt(9.0 / 16.0), 1e-15);
    if (c.R == cases().front().R && c.Estar == cases().front().Estar) {    // one row: the first case
      const std::string src = "JKR (Johnson, Kendall & Roberts 1971), reduced form of Wada et al. 2007 eq. 5-6";
      report_row("T1 F(delta0)/F_c", F(sc.delta0), 0.0, 1e-12, src);
      report_row("T1 F(0)/F_c", F(0.0), -8.0 / 9.0, 1e-12, src);
      report_row("T1 F(-delta_c)/F_c", F(-sc.delta_c), -5.0 / 9.0, 1e-12, src);
      report_row("T1 a(-delta_c)/a0", s(-sc.delta_c), 0.302853432138690, 1e-12, src + ": 6^(-2/3)");
      report_row("T1 delta(F = -F_c)/delta_c", delta_max / sc.delta_c, -0.480750, 1e-6, src);
      report_row("T1 min F/F_c", F(delta_max), -1.0, 1e-12, src + ": pull-off force 3 pi gamma R");
    }
  }
}

// the dimensional forms of Wada et al. 2007 (eq. 4) agree with the reduced ones the core evaluates
TEST(JkrTest, DimensionalFormsAgree)
{
  const double pi = JkrConst::pi;
  for (const auto &c : cases()) {
    const ContactScales sc = jkr_scales(c.R, c.Estar, c.gamma);
    for (double x : {0.31, 0.5, 0.763, 1.0, 1.7, 3.0}) {
      const double a = x * sc.a0;
      const double F_dim = 4.0 / 3.0 * c.Estar * a * a * a / c.R - 4.0 * std::sqrt(pi * c.gamma * c.Estar) * std::pow(a, 1.5);
      const double d_dim = a * a / c.R - 2.0 * std::sqrt(pi * c.gamma * a / c.Estar);
      EXPECT_NEAR(sc.Fc * jkr_force_ratio(x), F_dim, 1e-12 * sc.Fc);
      EXPECT_NEAR(sc.delta0 * jkr_delta_ratio(x), d_dim, 1e-12 * sc.delta0);
    }
  }
}

// a(delta): relative error <= 1e-12 against an extended-precision root over [-delta_c, 50 delta0].  Within
// 1e-6 delta0 of -delta_c the root is a double root of the quartic (da/ddelta ~ 1/sqrt), so there we check the
// residual instead: any method's error there is set by the rounding of delta.
TEST(JkrTest, ContactRadiusAccuracy)
{
  const double br = JkrConst::break_ratio;
  int n = 0;
  for (int k = 0; k <= 20000; ++k) {
    // points clustered towards the breaking point
    const double u = k / 20000.0;
    const double e = (50.0 + br) * u * u * u;
    const double s = jkr_contact_radius_ratio(e);
    const long double d = (long double) e - (long double) br;
    if (e >= 1e-6) {
      const long double ref = reference_ratio((long double) e - 1.5L * cbrtl(1.0L / 6.0L));
      ASSERT_NEAR(s / (double) ref, 1.0, 1e-12) << "e = " << e;
      ++n;
    }
    // residual of delta(s) in units of delta0
    EXPECT_NEAR((double) (3.0L * s * s - 2.0L * sqrtl((long double) s) - d), 0.0, 2e-14 * (1.0 + e));
  }
  EXPECT_GT(n, 19000);
  // exactly at the breaking point
  EXPECT_NEAR(jkr_contact_radius_ratio(0.0), std::pow(6.0, -2.0 / 3.0), 1e-15);
}

// a(delta) to round-off away from the breaking point, on both starts of the solve (the polynomial for e < 9, the
// one-term bounds above): its stopping rule leaves an error < 2e-16 in t; 1e-15 allows the rounding of y = y_b + t
// and s = y^2 (e >= 0.1: below, the rounding of y_b in the quartic's coefficients is amplified by 1/t)
TEST(JkrTest, ContactRadiusToRoundOffOnBothStarts)
{
  const double br = JkrConst::break_ratio;
  for (int k = 0; k <= 20000; ++k) {
    const double e = 0.1 + (50.0 - 0.1) * k / 20000.0;
    const long double ref = reference_ratio((long double) e - 1.5L * cbrtl(1.0L / 6.0L));
    ASSERT_NEAR(jkr_contact_radius_ratio(e) / (double) ref, 1.0, 1e-15) << "e = " << e << " (d = " << e - br << ")";
  }
}

// round trip a -> delta(a) -> a over the stable branch
TEST(JkrTest, ContactRadiusRoundTrip)
{
  const double s_lo = JkrConst::s_break;
  for (int k = 0; k <= 5000; ++k) {
    const double s = s_lo * (1.0 + 1e-3) + (4.0 - s_lo) * k / 5000.0;    // up to about 50 delta0
    const double e = jkr_delta_ratio(s) + JkrConst::break_ratio;
    ASSERT_NEAR(jkr_contact_radius_ratio(e) / s, 1.0, 1e-12) << "s = " << s;
  }
}

// dU/d(delta) = F (i.e. U' = -F with respect to the centre distance), by central differences
TEST(JkrTest, EnergyDerivativeIsForce)
{
  for (const auto &c : cases()) {
    const ContactScales sc = jkr_scales(c.R, c.Estar, c.gamma);
    for (double x : {-0.95, -0.5, -0.2, 0.0, 0.4, 1.0, 1.21, 3.0, 20.0}) {
      const double delta = x * sc.delta_c, h = 1e-5 * sc.delta_c;
      const double dU = (NormalJKR::evaluate(delta + h, sc).energy - NormalJKR::evaluate(delta - h, sc).energy) / (2 * h);
      // truncation O(h^2 F''') and round-off O(eps U/h): 1e-7 of F_c covers both
      EXPECT_NEAR(dU, NormalJKR::evaluate(delta, sc).force, 1e-7 * sc.Fc) << "delta/delta_c = " << x;
    }
  }
}

// JKR energies (Wada et al. 2007, appendix): U(delta=0) = 0 (creation), E_break = U(-delta_c) - U(delta0) = 1.542585 F_c delta_c,
// E_hyst = U(-delta_c) - U(0) = 0.935503 F_c delta_c (6-digit table values)
TEST(JkrTest, BreakingAndHysteresisEnergy)
{
  for (const auto &c : cases()) {
    const ContactScales sc = jkr_scales(c.R, c.Estar, c.gamma);
    const double unit = sc.Fc * sc.delta_c;
    auto U = [&](double delta) { return NormalJKR::evaluate(delta, sc).energy / unit; };
    EXPECT_NEAR(U(0.0), 0.0, 1e-14);
    EXPECT_NEAR(U(-sc.delta_c) - U(sc.delta0), 1.542585, 1e-6);
    EXPECT_NEAR(U(-sc.delta_c), 0.935503, 1e-6);
    EXPECT_NEAR(U(0.0) - U(sc.delta0), 0.607083, 1e-6);
  }
}

// T4: linear stiffness at equilibrium.  From the JKR F(a) and delta(a) (checked above):
// dF/da = 2E* a0^2/R and ddelta/da = 5a0/(3R) at a0, so k_n = (6/5) E* a0 = 1.2 F_c/delta0 = 0.990578 F_c/delta_c.
// (1.45370 F_c/delta_c = 1.7610 E* a0 would be (16/9)^{2/3} larger, i.e. delta0/delta_c inverted; the
// LAMMPS-level oscillation test measures which one the dynamics follows.)
TEST(JkrTest, SmallOscillationStiffnessT4)
{
  for (const auto &c : cases()) {
    const ContactScales sc = jkr_scales(c.R, c.Estar, c.gamma);
    const double k = jkr_stiffness(1.0, sc);
    EXPECT_NEAR(k / (c.Estar * sc.a0), 1.2, 1e-12);
    EXPECT_NEAR(k / (sc.Fc / sc.delta_c), 1.2 * std::cbrt(9.0 / 16.0), 1e-12);
    const double h = 1e-6 * sc.delta0;
    const double kfd = (NormalJKR::evaluate(sc.delta0 + h, sc).force - NormalJKR::evaluate(sc.delta0 - h, sc).force) / (2 * h);
    EXPECT_NEAR(kfd / k, 1.0, 1e-7);
    if (c.R == cases().front().R && c.Estar == cases().front().Estar) {    // one row: the first case
      report_row("T4 k_n/(E* a0)", k / (c.Estar * sc.a0), 1.2, 1e-12, "dF/ddelta of the JKR law at a0: (6/5) E* a0");
      report_row("T4 k_n (finite difference)/k_n", kfd / k, 1.0, 1e-7, "central difference of F(delta), h = 1e-6 delta0");
    }
  }
}

// DMT: F(0) = -F_c = -4 pi gamma R, F(delta0) = 0, dU/ddelta = F, contact ends at delta = 0
TEST(DmtTest, ForceEnergyAndRange)
{
  for (const auto &c : cases()) {
    const ContactScales sc = dmt_scales(c.R, c.Estar, c.gamma);
    EXPECT_NEAR(sc.Fc, 4.0 * JkrConst::pi * c.gamma * c.R, 1e-15 * sc.Fc);
    EXPECT_NEAR(NormalDMT::evaluate(0.0, sc).force / sc.Fc, -1.0, 1e-14);
    EXPECT_NEAR(NormalDMT::evaluate(sc.delta0, sc).force / sc.Fc, 0.0, 1e-12);
    // the Hertz part: (4/3) E* R^{1/2} delta^{3/2}
    const double d = 2.5 * sc.delta0;
    EXPECT_NEAR(NormalDMT::evaluate(d, sc).force + sc.Fc, 4.0 / 3.0 * c.Estar * std::sqrt(c.R) * std::pow(d, 1.5), 1e-12 * sc.Fc);
    const double h = 1e-6 * sc.delta0;
    const double dU = (NormalDMT::evaluate(d + h, sc).energy - NormalDMT::evaluate(d - h, sc).energy) / (2 * h);
    EXPECT_NEAR(dU / sc.Fc, NormalDMT::evaluate(d, sc).force / sc.Fc, 1e-7);
    EXPECT_TRUE(NormalDMT::keeps_contact(0.0, sc));
    EXPECT_FALSE(NormalDMT::keeps_contact(-1e-3 * sc.delta0, sc));
    EXPECT_EQ(NormalDMT::evaluate(-sc.delta0, sc).energy, 0.0);
  }
}

// JKR keeps a contact down to -delta_c exactly, not to the pull-off point
TEST(JkrTest, BreaksAtMinusDeltaC)
{
  const auto c = cases()[0];
  const ContactScales sc = jkr_scales(c.R, c.Estar, c.gamma);
  EXPECT_TRUE(NormalJKR::keeps_contact(-sc.delta_c, sc));
  EXPECT_TRUE(NormalJKR::keeps_contact(-0.9 * sc.delta_c, sc));
  EXPECT_FALSE(NormalJKR::keeps_contact(-sc.delta_c * (1.0 + 1e-12), sc));
}

// mixing rules reduce to the one-material forms and are symmetric
TEST(MixingTest, OneMaterialAndSymmetry)
{
  const double E = 5.4e10, nu = 0.17, g = 0.02, tv = 1.25e-11, kd = 1e-9;
  const ContactMaterial m = mix_materials(E, nu, g, tv, kd, E, nu, g, tv, kd);
  const double G = E / (2 * (1 + nu));
  EXPECT_NEAR(m.Estar, E / (2 * (1 - nu * nu)), 1e-15 * E);
  EXPECT_NEAR(m.Gstar, G / (2 * (2 - nu)), 1e-15 * G);
  EXPECT_NEAR(m.gamma, g, 1e-16);
  EXPECT_NEAR(m.visc_coeff, 2 * tv * m.Estar / (nu * nu), 1e-12 * m.visc_coeff);
  EXPECT_DOUBLE_EQ(m.k_d, kd);
  const ContactMaterial ab = mix_materials(7e9, 0.25, 0.1, 0, 0, E, nu, g, tv, kd);
  const ContactMaterial ba = mix_materials(E, nu, g, tv, kd, 7e9, 0.25, 0.1, 0, 0);
  EXPECT_DOUBLE_EQ(ab.Estar, ba.Estar);
  EXPECT_DOUBLE_EQ(ab.Gstar, ba.Gstar);
  EXPECT_DOUBLE_EQ(ab.gamma, ba.gamma);
  EXPECT_DOUBLE_EQ(ab.visc_coeff, ba.visc_coeff);
  // the mixed surface energy lies between the two
  EXPECT_GT(ab.gamma, g);
  EXPECT_LT(ab.gamma, 0.1);
  EXPECT_DOUBLE_EQ(reduced_radius(15e-9, 30e-9), reduced_radius(30e-9, 15e-9));
  EXPECT_NEAR(reduced_radius(20e-9, 20e-9), 10e-9, 1e-24);
}

// damping laws: force and dissipated power sign
TEST(DampingTest, LawsAndDissipationSign)
{
  const ContactMaterial m = mix_materials(5.4e10, 0.17, 0.02, 1.25e-11, 1e-9, 5.4e10, 0.17, 0.02, 1.25e-11, 1e-9);
  const double a = 1.2e-8;
  for (double dd : {-3.0, -0.1, 0.2, 5.0}) {
    EXPECT_DOUBLE_EQ(DampingNone::force(a, dd, m), 0.0);
    EXPECT_DOUBLE_EQ(DampingConstant::force(a, dd, m), 1e-9 * dd);
    EXPECT_NEAR(DampingViscoelastic::force(a, dd, m), 2 * 1.25e-11 * m.Estar / (0.17 * 0.17) * a * dd, 1e-24);
    EXPECT_GE(DampingViscoelastic::force(a, dd, m) * dd, 0.0);
    EXPECT_GE(DampingConstant::force(a, dd, m) * dd, 0.0);
  }
}

// contact periods (time-step check of pair dust/jkr) against the tables of docs/Howto_dust.rst: normal period
// T_n and T_fast, the sliding period with free rotations, for two equal monomers of the radius of the source; the
// rolling and twisting periods are 8.9 to 83 times T_fast (docs, "Time step")
TEST(PeriodsTest, ContactPeriodsMatchDocTables)
{
  struct Row {
    double E, nu, gamma, rho, r, rolling_mod, sliding_mod, Tn, Tfast;
  };
  const Row rows[] = {{7.0e9, 0.25, 0.100, 1000.0, 1.0e-7, 1.0, 1.0, 1.22e-9, 5.46e-10},       // ice_wada2007
                      {5.4e10, 0.17, 0.025, 2650.0, 1.0e-7, 1.0, 1.0, 1.28e-9, 5.58e-10},      // quartz_wada2007
                      {5.4e10, 0.17, 0.020, 2650.0, 6.0e-7, 8.0, 2.5, 1.08e-8, 2.96e-9}};     // silicate_seizinger2012
  for (const Row &w : rows) {
    const ContactMaterial m = mix_materials(w.E, w.nu, w.gamma, 0, 0, w.E, w.nu, w.gamma, 0, 0);
    const double R = reduced_radius(w.r, w.r);
    const ContactScales sc = NormalJKR::scales(R, m);
    const TangentialParams tp = tangential_params(sc, m, 8e-10, w.rolling_mod, w.sliding_mod, 1.0, 1.0, TWIST_SERIES);
    const double mass = 4.0 / 3.0 * JkrConst::pi * w.r * w.r * w.r * w.rho, I = 0.4 * mass * w.r * w.r;
    const ContactPeriods T = contact_periods(NormalJKR::stiffness_eq(sc), tp, R, 2.0 / mass, 2.0 / I,
                                             2.0 * w.r * w.r / I);
    EXPECT_NEAR(T.normal / w.Tn, 1.0, 5e-3) << w.E;       // the tables' 3 digits
    EXPECT_NEAR(T.sliding / w.Tfast, 1.0, 5e-3) << w.E;
    for (double t : {T.rolling, T.twisting}) {
      EXPECT_GT(t / T.sliding, 8.8) << w.E;    // the docs' 8.9 and 83, rounded
      EXPECT_LT(t / T.sliding, 84.0) << w.E;
    }
  }
  // DMT: the equilibrium stiffness is dF/ddelta at delta0, checked by a central difference
  const ContactMaterial m = mix_materials(7e9, 0.25, 0.1, 0, 0, 7e9, 0.25, 0.1, 0, 0);
  const ContactScales sc = NormalDMT::scales(5e-8, m);
  const double h = 1e-6 * sc.delta0;
  const double k = (NormalDMT::evaluate(sc.delta0 + h, sc).force - NormalDMT::evaluate(sc.delta0 - h, sc).force) / (2 * h);
  EXPECT_NEAR(NormalDMT::stiffness_eq(sc) / k, 1.0, 1e-8);
}

namespace {
// two silicate monomers (r = 0.6 um, silicate_seizinger2012) head-on at u, velocity Verlet with pair_contact (normal
// only, undamped) at dt, the contact made after (2 + phase) steps: the breaking entries of the break step and of the
// step after it, and the check value break_total of the break step
struct BreakBook {
  double share, next, total;
  int breaks;
};
template <class N> BreakBook head_on_break(double u, double dt, double phase)
{
  const double r = 0.6e-6, m = 4.0 / 3.0 * JkrConst::pi * r * r * r * 2650.0;
  const ContactMaterial cm = mix_materials(5.4e10, 0.17, 0.020, 0, 0, 5.4e10, 0.17, 0.020, 0, 0);
  const ContactScales sc = NormalJKR::scales(0.5 * r, cm);
  const TangentialParams tp{};
  const ContactLayout L = contact_layout(0, 0);    // flag and event slot only (no damping, no tangential channels)
  const double R[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, w0[3] = {0, 0, 0};
  double h[2] = {0.0, 0.0}, gap = (2.0 + phase) * dt * u;
  double x1 = -(r + 0.5 * gap), x2 = r + 0.5 * gap, v1 = 0.5 * u, v2 = -0.5 * u, f = 0.0;
  BreakBook b{0.0, 0.0, 0.0, 0};
  for (int n = 0; n < 200; ++n) {
    v1 += 0.5 * dt * f / m, v2 -= 0.5 * dt * f / m;
    x1 += dt * v1, x2 += dt * v2;
    PairContactInput in{};
    in.dx[0] = x1 - x2, in.vij[0] = v1 - v2;
    in.Ra = in.Rb = R, in.wa = in.wb = w0;
    in.ra = in.rb = r, in.inv_mu = 2.0 / m, in.s = 1.0, in.dt = dt, in.weight = 1.0, in.history_update = true;
    const bool pending = flag_is_broken(h[0]);    // the step after a located break: its second half-kick
    PairContactResult res;
    pair_contact<N, DampingNone, 0>(in, sc, cm, tp, L, h, res);
    if (pending) b.next = res.book[Book::BREAK];
    else if (res.book[Book::BREAK] != 0.0) b.share = res.book[Book::BREAK], b.total = res.break_total, ++b.breaks;
    f = res.f_i[0];
    v1 += 0.5 * dt * f / m, v2 -= 0.5 * dt * f / m;
  }
  return b;
}
}    // namespace

// The check of unresolved breaks reads a break's whole entry (break_total_entry): for the located scheme the break
// step's entry plus the second half-kick of the break force on the next step, predicted for the pair alone (for an
// isolated pair it is the entry the next step books, to round-off: 1e-12 of F_c delta_c); for the step scheme none
// (0: its entry holds the event error of the step, of either sign).  At 4.4 m/s and dt = T_fast/30 (3.2 delta_c per
// step) the located whole entry is U_N(-delta_c) = E_hyst in every phase (the jump of the modified energy,
// break_shadow_offset; the step's works alone gave 1.11 to 1.50 F_c delta_c with a negative share in 2 of 8); the
// step scheme's entry is negative in some phases (the runs these stopped: bench/events/closure.py --events step)
TEST(EventsCoreTest, BreakCheckReadsTheWholeEntry)
{
  const double dt = 2.960743012556282e-09 / 30.0;    // T_fast of the pair: compute dust/scales, column 22
  const ContactScales sc =
      NormalJKR::scales(0.3e-6, mix_materials(5.4e10, 0.17, 0.020, 0, 0, 5.4e10, 0.17, 0.020, 0, 0));
  const double unit = sc.Fc * sc.delta_c;
  const double e_b = NormalJKR::evaluate(-sc.delta_c, sc).energy;
  int step_negative = 0;
  for (int k = 0; k < 8; ++k) {
    const BreakBook a = head_on_break<NormalJKR>(4.4, dt, (k + 0.5) / 8);
    ASSERT_EQ(a.breaks, 1);
    EXPECT_NEAR(a.total, a.share + a.next, 1e-12 * unit) << "phase " << k;
    EXPECT_NEAR(a.total, e_b, 1e-12 * unit) << "phase " << k;
    EXPECT_GT(a.share, 0.0) << "phase " << k;
    const BreakBook s = head_on_break<EventsStep<NormalJKR>>(4.4, dt, (k + 0.5) / 8);
    ASSERT_EQ(s.breaks, 1);
    EXPECT_EQ(s.total, 0.0);
    if (s.share < 0.0) ++step_negative;
  }
  EXPECT_GT(step_negative, 0);    // measured 3 of 8
}
