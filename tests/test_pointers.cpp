// SPDX-License-Identifier: GPL-2.0-only
// Copyright (c) 2026 the DUSTAGG developers (LICENSE)
// Unit tests of the orientation and contact-pointer part of the core (Wada et al. 2007; docs/Howto_dust.rst,
// Contact pointers; T13, T14).
#include "report_rows.h"
#include "dust_contact_core.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace DustAgg;

namespace {
using V3 = Eigen::Vector3d;
V3 ev(const double *a) { return V3(a[0], a[1], a[2]); }
void put(const V3 &v, double *a)
{
  a[0] = v.x();
  a[1] = v.y();
  a[2] = v.z();
}
std::mt19937 &rng()
{
  static std::mt19937 g(20071);
  return g;
}
double uni(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng()); }
// three (four) draws in a fixed order: the order of evaluation of function arguments is unspecified, so
// V3(uni(), uni(), uni()) would give other vectors with another compiler
V3 uni3()
{
  const double x = uni(-1, 1), y = uni(-1, 1), z = uni(-1, 1);
  return V3(x, y, z);
}
Eigen::Quaterniond random_quat()
{
  const double w = uni(-1, 1);
  const V3 v = uni3();
  Eigen::Quaterniond q(w, v.x(), v.y(), v.z());
  q.normalize();
  return q;
}

// Seizinger SiO2-like parameters for a pair of radii (r1, r2) and modifiers
TangentialParams params(double r1, double r2, double mod)
{
  const ContactMaterial m = mix_materials(5.4e10, 0.17, 0.02, 0, 0, 5.4e10, 0.17, 0.02, 0, 0);
  const ContactScales sc = jkr_scales(reduced_radius(r1, r2), m.Estar, m.gamma);
  return tangential_params(sc, m, 2e-10, mod, mod, mod, 1.0, TWIST_SERIES);
}

// pointers tilted from -nc/+nc by small random tangential offsets of size ~amp
void make_pointers(const V3 &nc, double amp, V3 &n1, V3 &n2)
{
  V3 t1 = uni3(), t2 = uni3();
  t1 -= t1.dot(nc) * nc;
  t2 -= t2.dot(nc) * nc;
  n1 = (-nc + amp * t1).normalized();
  n2 = (nc + amp * t2).normalized();
}
}    // namespace

// A(q) equals the Goldstein matrix, which the Kley & Seizinger slides print as A/2 (diagonal e0^2 + e_k^2 - 1/2),
// and Eigen's quaternion rotation, to round-off
TEST(QuaternionTest, MatrixIsGoldsteinAndMatchesEigen)
{
  for (int n = 0; n < 200; ++n) {
    const Eigen::Quaterniond e = random_quat();
    const double q[4] = {e.w(), e.x(), e.y(), e.z()};
    double A[3][3];
    quat_to_matrix(q, A);
    const double e0 = q[0], e1 = q[1], e2 = q[2], e3 = q[3];
    // the slides' half matrix
    const double H[3][3] = {{e0 * e0 + e1 * e1 - 0.5, e1 * e2 - e0 * e3, e1 * e3 + e0 * e2},
                            {e1 * e2 + e0 * e3, e0 * e0 + e2 * e2 - 0.5, e2 * e3 - e0 * e1},
                            {e1 * e3 - e0 * e2, e2 * e3 + e0 * e1, e0 * e0 + e3 * e3 - 0.5}};
    const Eigen::Matrix3d R = e.toRotationMatrix();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        EXPECT_NEAR(A[i][j], 2.0 * H[i][j], 1e-15);
        EXPECT_NEAR(A[i][j], R(i, j), 1e-15);
      }
    const double vb[3] = {uni(-1, 1), uni(-1, 1), uni(-1, 1)};
    double vs[3], back[3];
    body_to_space(q, vb, vs);
    const V3 ref = e * ev(vb);
    EXPECT_NEAR((ev(vs) - ref).norm(), 0.0, 1e-15);
    space_to_body(q, vs, back);
    EXPECT_NEAR((ev(back) - ev(vb)).norm(), 0.0, 1e-15);
  }
}

// integrating a constant omega for one full turn returns the identity rotation (q -> -q) to <= 1e-10, keeps
// |q| = 1, and each step equals Eigen's angle-axis rotation
TEST(QuaternionTest, OneTurnReturnsIdentity)
{
  const V3 w = V3(0.3, -1.1, 0.7).normalized() * 2.5e8;    // rad/s
  const int nsteps = 1000;
  const double dt = 2.0 * JkrConst::pi / (w.norm() * nsteps);
  const Eigen::Quaterniond e0 = random_quat();
  double q[4] = {e0.w(), e0.x(), e0.y(), e0.z()};
  Eigen::Quaterniond e = e0;
  const Eigen::Quaterniond step(Eigen::AngleAxisd(w.norm() * dt, w.normalized()));
  double wv[3];
  put(w, wv);
  for (int k = 0; k < nsteps; ++k) {
    quat_rotate_step(q, wv, dt);
    e = step * e;
    ASSERT_NEAR(std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]), 1.0, 1e-15);
  }
  EXPECT_NEAR(q[0], -e0.w(), 1e-10);
  EXPECT_NEAR(q[1], -e0.x(), 1e-10);
  EXPECT_NEAR(q[2], -e0.y(), 1e-10);
  EXPECT_NEAR(q[3], -e0.z(), 1e-10);
  EXPECT_NEAR(std::fabs(q[0] * e.w() + q[1] * e.x() + q[2] * e.y() + q[3] * e.z()), 1.0, 1e-12);
  double A[3][3];
  quat_to_matrix(q, A);
  const double qi[4] = {e0.w(), e0.x(), e0.y(), e0.z()};
  double A0[3][3];
  quat_to_matrix(qi, A0);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(A[i][j], A0[i][j], 1e-10);
  // zero omega leaves q unchanged
  const double zero[3] = {0, 0, 0};
  double qz[4] = {q[0], q[1], q[2], q[3]};
  quat_rotate_step(qz, zero, dt);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(qz[k], q[k], 1e-16);
}

// the rotation step is the exact rotation by |w| dt on both sides of its branch between the series (|w| dt/2 < 1/4)
// and cos/sin: against Eigen's angle-axis rotation to 1e-15 per component (a few roundings of unit-size numbers)
TEST(QuaternionTest, RotationStepExactOnBothSidesOfTheSeriesBranch)
{
  const V3 axis = V3(0.4, -0.2, 0.9).normalized();
  for (const double half : {1e-12, 1e-5, 0.01, 0.1, 0.2499999, 0.25, 0.2500001, 0.7, 1.5, 3.0}) {
    const double dt = 1.0e-9, wn = 2.0 * half / dt;
    const Eigen::Quaterniond e0 = Eigen::Quaterniond(0.3, -0.5, 0.7, 0.4).normalized();    // (the shared rng untouched)
    double q[4] = {e0.w(), e0.x(), e0.y(), e0.z()}, wv[3];
    put(axis * wn, wv);
    quat_rotate_step(q, wv, dt);
    const Eigen::Quaterniond e = Eigen::Quaterniond(Eigen::AngleAxisd(2.0 * half, axis)) * e0;
    EXPECT_NEAR(q[0], e.w(), 1e-15) << "half angle " << half;
    EXPECT_NEAR(q[1], e.x(), 1e-15) << "half angle " << half;
    EXPECT_NEAR(q[2], e.y(), 1e-15) << "half angle " << half;
    EXPECT_NEAR(q[3], e.z(), 1e-15) << "half angle " << half;
  }
}

// second order: halving dt divides the error of a time-varying omega by ~4
TEST(QuaternionTest, SecondOrderForVaryingOmega)
{
  auto run = [](int n) {
    // omega(t) = (cos t, sin t, 1/2) over t in [0, 1]: midpoint values as velocity Verlet supplies them
    double q[4] = {1, 0, 0, 0};
    const double dt = 1.0 / n;
    for (int k = 0; k < n; ++k) {
      const double t = (k + 0.5) * dt;
      const double w[3] = {std::cos(t), std::sin(t), 0.5};
      quat_rotate_step(q, w, dt);
    }
    return Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
  };
  const Eigen::Quaterniond ref = run(200000);
  const double e1 = run(100).angularDistance(ref), e2 = run(200).angularDistance(ref);
  EXPECT_NEAR(e1 / e2, 4.0, 0.2);
}

// T13: pointer corrections put the displacement at its critical value (1e-10 of critical) with its direction kept,
// leave the other displacement unchanged, keep pointers unit (1e-14), do nothing below critical, for radius pairs
// (15,30), (30,15), (20,20) nm and modifiers 0.5..10, and commute with a common rotation of all vectors (0.7 rad)
TEST(PointerTest, CorrectionsT13)
{
  const double radii[3][2] = {{15e-9, 30e-9}, {30e-9, 15e-9}, {20e-9, 20e-9}};
  double worst_zeta = 0.0, worst_xi = 0.0;    // largest |displacement/critical - 1| after a correction
  for (const auto &rr : radii)
    for (double mod : {0.5, 1.5, 2.0, 10.0})
      for (int trial = 0; trial < 20; ++trial) {
        const double r1 = rr[0], r2 = rr[1], R = reduced_radius(r1, r2);
        const TangentialParams tp = params(r1, r2, mod);
        // a random state beyond both limits (redrawn where a draw falls inside one; a few draws at most)
        double n1[3], n2[3], ncv[3], xi0[3], zeta0[3];
        V3 nc, a, b;
        int draws = 0;
        do {
          nc = uni3().normalized();
          make_pointers(nc, 0.2, a, b);
          put(a, n1);
          put(b, n2);
          put(nc, ncv);
          rolling_displacement(n1, n2, ncv, R, xi0);
          sliding_displacement(n1, n2, ncv, r1, r2, zeta0);
        } while ((ev(xi0).norm() <= tp.xi_crit || ev(zeta0).norm() <= tp.zeta_crit) && ++draws < 100);
        ASSERT_GT(ev(xi0).norm(), tp.xi_crit);
        ASSERT_GT(ev(zeta0).norm(), tp.zeta_crit);

        // sliding first (the order of docs/Howto_dust.rst, Inelastic corrections)
        const double es = correct_sliding(n1, n2, ncv, r1, r2, tp);
        double xi1[3], zeta1[3];
        rolling_displacement(n1, n2, ncv, R, xi1);
        sliding_displacement(n1, n2, ncv, r1, r2, zeta1);
        EXPECT_NEAR(ev(zeta1).norm() / tp.zeta_crit, 1.0, 1e-10);
        worst_zeta = std::max(worst_zeta, std::fabs(ev(zeta1).norm() / tp.zeta_crit - 1.0));
        EXPECT_NEAR(ev(zeta1).normalized().dot(ev(zeta0).normalized()), 1.0, 1e-12);
        EXPECT_NEAR((ev(xi1) - ev(xi0)).norm() / ev(xi0).norm(), 0.0, 1e-12);
        EXPECT_NEAR(es, tp.k_s * tp.zeta_crit * (ev(zeta0).norm() - tp.zeta_crit), 1e-12 * es);
        // then rolling
        const double er = correct_rolling(n1, n2, ncv, r1, r2, tp);
        double xi2[3], zeta2[3];
        rolling_displacement(n1, n2, ncv, R, xi2);
        sliding_displacement(n1, n2, ncv, r1, r2, zeta2);
        EXPECT_NEAR(ev(xi2).norm() / tp.xi_crit, 1.0, 1e-10);
        worst_xi = std::max(worst_xi, std::fabs(ev(xi2).norm() / tp.xi_crit - 1.0));
        EXPECT_NEAR(ev(xi2).normalized().dot(ev(xi1).normalized()), 1.0, 1e-12);
        EXPECT_NEAR((ev(zeta2) - ev(zeta1)).norm() / tp.zeta_crit, 0.0, 1e-10);
        EXPECT_NEAR(er, tp.k_r * tp.xi_crit * (ev(xi1).norm() - tp.xi_crit), 1e-12 * er);
        EXPECT_NEAR(ev(n1).norm(), 1.0, 1e-14);
        EXPECT_NEAR(ev(n2).norm(), 1.0, 1e-14);
        // pointers keep pointing towards the partner
        EXPECT_LT(ev(n1).dot(nc), 0.0);
        EXPECT_GT(ev(n2).dot(nc), 0.0);

        // below critical: a second pass changes nothing (bitwise) and removes no energy
        double m1[3] = {n1[0], n1[1], n1[2]}, m2[3] = {n2[0], n2[1], n2[2]};
        TangentialParams loose = tp;
        loose.xi_crit *= 1.0 + 1e-9;
        loose.zeta_crit *= 1.0 + 1e-9;
        EXPECT_EQ(correct_sliding(m1, m2, ncv, r1, r2, loose), 0.0);
        EXPECT_EQ(correct_rolling(m1, m2, ncv, r1, r2, loose), 0.0);
        for (int k = 0; k < 3; ++k) {
          EXPECT_EQ(m1[k], n1[k]);
          EXPECT_EQ(m2[k], n2[k]);
        }

        // objectivity: correcting co-rotated pointers gives the co-rotated result
        const Eigen::Matrix3d Q = Eigen::AngleAxisd(0.7, uni3().normalized()).toRotationMatrix();
        double p1[3], p2[3], pc[3];
        put(Q * a, p1);
        put(Q * b, p2);
        put(Q * nc, pc);
        correct_sliding(p1, p2, pc, r1, r2, tp);
        correct_rolling(p1, p2, pc, r1, r2, tp);
        EXPECT_NEAR((ev(p1) - Q * ev(n1)).norm(), 0.0, 1e-13);
        EXPECT_NEAR((ev(p2) - Q * ev(n2)).norm(), 0.0, 1e-13);
      }
  report_row("T13 sliding correction: max |zeta/zeta_crit - 1| (240 cases)", worst_zeta, 0.0, 1e-10,
             "inelastic pointer correction puts zeta at zeta_crit (Wada et al. 2007, appendix)");
  report_row("T13 rolling correction: max |xi/xi_crit - 1| (240 cases)", worst_xi, 0.0, 1e-10,
             "inelastic pointer correction puts xi at xi_crit (Wada et al. 2007, appendix)");
}

// twisting clamp keeps the sign and books the plastic work k_t phi_c (|phi| - phi_c); both signs (the Seizinger code clamps phi > 0 only)
TEST(PointerTest, TwistingClampBothSigns)
{
  const TangentialParams tp = params(20e-9, 20e-9, 1.0);
  for (double sign : {1.0, -1.0}) {
    double phi = sign * 1.7 * tp.phi_crit;
    const double e = correct_twisting(phi, tp);
    EXPECT_DOUBLE_EQ(phi, sign * tp.phi_crit);
    EXPECT_NEAR(e, tp.k_t * tp.phi_crit * 0.7 * tp.phi_crit, 1e-14 * e);
    double small = sign * 0.5 * tp.phi_crit;
    EXPECT_EQ(correct_twisting(small, tp), 0.0);
    EXPECT_DOUBLE_EQ(small, sign * 0.5 * tp.phi_crit);
  }
}

namespace {
double tangential_energy(const V3 &x1, const V3 &x2, const V3 &n1, const V3 &n2, double r1, double r2,
                         const TangentialParams &tp)
{
  const V3 d = x1 - x2;
  double a[3], b[3], c[3];
  put(n1, a);
  put(n2, b);
  put(d.normalized(), c);
  TangentialOut o;
  tangential_zero(o);
  rolling_forces(a, b, c, reduced_radius(r1, r2), 1.0 / d.norm(), tp, o);
  sliding_forces(a, b, c, r1, r2, 1.0 / d.norm(), tp, o);
  return o.U_r + o.U_s;
}
}    // namespace

// forces and torques are the exact gradients of U_r + U_s (central differences), and the pair conserves angular
// momentum: M1 + M2 + (x1 - x2) x F1 = 0
TEST(PointerTest, ForcesAndTorquesAreGradients)
{
  for (const auto &rr : {std::pair<double, double>{15e-9, 30e-9}, {30e-9, 15e-9}, {20e-9, 20e-9}}) {
    const double r1 = rr.first, r2 = rr.second;
    const TangentialParams tp = params(r1, r2, 2.0);
    const V3 nc = V3(0.3, -0.5, 0.8).normalized();
    const V3 x2(0, 0, 0), x1 = x2 + (r1 + r2 - 1e-10) * nc;
    V3 n1, n2;
    make_pointers(nc, 0.05, n1, n2);
    double a[3], b[3], c[3];
    put(n1, a);
    put(n2, b);
    put(nc, c);
    TangentialOut o;
    tangential_zero(o);
    rolling_forces(a, b, c, reduced_radius(r1, r2), 1.0 / (x1 - x2).norm(), tp, o);
    sliding_forces(a, b, c, r1, r2, 1.0 / (x1 - x2).norm(), tp, o);
    const double U = o.U_r + o.U_s;
    const double hx = 1e-6 * r1, ha = 1e-6;
    for (int k = 0; k < 3; ++k) {
      V3 e = V3::Zero();
      e[k] = 1.0;
      const double dUdx = (tangential_energy(x1 + hx * e, x2, n1, n2, r1, r2, tp) -
                           tangential_energy(x1 - hx * e, x2, n1, n2, r1, r2, tp)) / (2 * hx);
      EXPECT_NEAR(-dUdx, o.F1[k], 1e-6 * (std::fabs(o.F1[k]) + U / r1)) << k;
      // torque on 1: -dU/dtheta for a rotation of n1 about e
      const V3 p = Eigen::AngleAxisd(ha, e) * n1, m = Eigen::AngleAxisd(-ha, e) * n1;
      const double dUdt = (tangential_energy(x1, x2, p, n2, r1, r2, tp) - tangential_energy(x1, x2, m, n2, r1, r2, tp)) / (2 * ha);
      EXPECT_NEAR(-dUdt, o.M1[k], 1e-6 * U) << k;
      const V3 p2 = Eigen::AngleAxisd(ha, e) * n2, m2 = Eigen::AngleAxisd(-ha, e) * n2;
      const double dUdt2 = (tangential_energy(x1, x2, n1, p2, r1, r2, tp) - tangential_energy(x1, x2, n1, m2, r1, r2, tp)) / (2 * ha);
      EXPECT_NEAR(-dUdt2, o.M2[k], 1e-6 * U) << k;
    }
    const V3 L = ev(o.M1) + ev(o.M2) + (x1 - x2).cross(ev(o.F1));
    EXPECT_NEAR(L.norm(), 0.0, 1e-12 * (ev(o.M1).norm() + ev(o.M2).norm()));
    // rolling alone: torques equal and opposite up to the projection term O(|xi|^2/R^2)
    TangentialOut rl;
    tangential_zero(rl);
    rolling_forces(a, b, c, reduced_radius(r1, r2), 1.0 / (x1 - x2).norm(), tp, rl);
    EXPECT_LT((ev(rl.M1) + ev(rl.M2)).norm(), 1e-2 * ev(rl.M1).norm());
  }
}

// T14: swapping the roles of the particles (1 <-> 2, nc -> -nc) gives the same physics: force on each particle
// and torque on each particle unchanged
TEST(PointerTest, SwapSymmetryT14)
{
  const double r1 = 15e-9, r2 = 30e-9;
  const TangentialParams tp = params(r1, r2, 1.5);
  const V3 nc = V3(-0.2, 0.9, 0.1).normalized();
  V3 n1, n2;
  make_pointers(nc, 0.08, n1, n2);
  double a[3], b[3], c[3], mc[3];
  put(n1, a);
  put(n2, b);
  put(nc, c);
  put(-nc, mc);
  const double d = r1 + r2 - 2e-10, phi = 0.3 * tp.phi_crit;
  TangentialOut o, s;
  tangential_zero(o);
  tangential_zero(s);
  rolling_forces(a, b, c, reduced_radius(r1, r2), 1.0 / d, tp, o);
  sliding_forces(a, b, c, r1, r2, 1.0 / d, tp, o);
  twisting_forces(phi, c, tp, o);
  rolling_forces(b, a, mc, reduced_radius(r2, r1), 1.0 / d, tp, s);
  sliding_forces(b, a, mc, r2, r1, 1.0 / d, tp, s);
  twisting_forces(phi, mc, tp, s);    // phi = int (w1 - w2).nc dt is symmetric under the swap
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(s.F1[k], -o.F1[k], 1e-12 * ev(o.F1).norm());
    EXPECT_NEAR(s.M1[k], o.M2[k], 1e-12 * ev(o.M2).norm());
    EXPECT_NEAR(s.M2[k], o.M1[k], 1e-12 * ev(o.M1).norm());
  }
  EXPECT_NEAR(s.U_r, o.U_r, 1e-14 * o.U_r);
  EXPECT_NEAR(s.U_s, o.U_s, 1e-14 * o.U_s);
  EXPECT_NEAR(s.U_t, o.U_t, 1e-14 * o.U_t);
  double worst = 0.0;
  for (int k = 0; k < 3; ++k) worst = std::max(worst, std::fabs(s.F1[k] + o.F1[k]) / ev(o.F1).norm());
  report_row("T14 unequal radii (15, 30 nm): max |F1 swapped + F1| / |F1|", worst, 0.0, 1e-12,
             "swap symmetry i <-> j of the contact forces (Newton's third law)");
}

// stiffness conventions (docs/Howto_dust.rst, Rolling, sliding and twisting)
TEST(PointerTest, StiffnessConventions)
{
  const double E = 5.4e10, nu = 0.17, g = 0.02, r = 0.6e-6;
  const ContactMaterial m = mix_materials(E, nu, g, 0, 0, E, nu, g, 0, 0);
  const ContactScales sc = jkr_scales(0.5 * r, m.Estar, g);
  const double G = E / (2 * (1 + nu));
  const TangentialParams a = tangential_params(sc, m, 2e-9, 8.0, 2.5, 1.0, 1.0, TWIST_SERIES);
  const TangentialParams b = tangential_params(sc, m, 2e-9, 1.0, 1.0, 1.0, 1.0, TWIST_MINDLIN);
  EXPECT_NEAR(a.k_r, 8.0 * 4.0 * sc.Fc / sc.R, 1e-12 * a.k_r);
  EXPECT_NEAR(b.k_r, 0.754, 1e-3);    // 0.754 N/m: Seizinger et al. 2012 SiO2 (docs/Howto_dust.rst, Shipped materials)
  EXPECT_NEAR(a.k_s, 2.5 * 8.0 * sc.a0 * G / (2 * (2 - nu)), 1e-12 * a.k_s);
  EXPECT_NEAR(b.k_s / 617.0, 1.0, 2e-3);    // 617 N/m: the same table
  EXPECT_NEAR(a.k_t, 16.0 / 3.0 * 0.5 * G * std::pow(sc.a0, 3), 1e-12 * a.k_t);
  EXPECT_NEAR(b.k_t, 16.0 / 3.0 * G / (2 * (2 - nu)) * std::pow(sc.a0, 3), 1e-12 * b.k_t);
  EXPECT_NEAR(a.k_t / 1.13e-13, 1.0, 5e-3);    // the same table (G/2 variant)
  EXPECT_NEAR(a.zeta_crit / 4.45e-10, 1.0, 5e-3);
  EXPECT_NEAR(a.phi_crit, 1.0 / (16.0 * JkrConst::pi), 1e-16);
}

// rotate_step_back undoes one quat_rotate_step exactly: a body-fixed vector at t (from q(t)) is recovered from the
// vector at t + dt (from q(t + dt)), on both sides of the series branch (1e-15)
TEST(PointerTest, RotateStepBackInvertsTheRotationStep)
{
  for (const double half : {1e-9, 0.01, 0.2, 0.2499999, 0.2500001, 0.9, 2.5}) {
    const double dt = 2e-10;
    const V3 axis = uni3().normalized(), vb = uni3().normalized();
    const Eigen::Quaterniond e0 = random_quat();
    double q[4] = {e0.w(), e0.x(), e0.y(), e0.z()}, w[3], A0[9], A1[9], b[3], v0[3], v1[3], back[3];
    put(axis * (2.0 * half / dt), w);
    put(vb, b);
    quat_to_rotation(q, A0);
    rotation_body_to_space(A0, b, v0);
    quat_rotate_step(q, w, dt);
    quat_to_rotation(q, A1);
    rotation_body_to_space(A1, b, v1);
    rotate_step_back(v1, w, dt, back);
    EXPECT_GT((ev(v1) - ev(v0)).norm(), 1e-10 * half) << "the step must turn the vector";
    EXPECT_LT((ev(back) - ev(v0)).norm(), 1e-15) << "half angle " << half;
  }
}

// pointer_step_defect is the trapezoid defect of the pointer springs over one step: it equals
// U_{n+1} - U_n + (dt/2)(Q_n + Q_{n+1}).(v_ab, w_a, w_b) with state n evaluated independently (positions and
// orientations of step n), and it is third order in dt (halving dt divides it by ~8)
TEST(PointerTest, StepDefectIsTheTrapezoidDefectAndThirdOrder)
{
  const double r1 = 20e-9, r2 = 30e-9;
  const TangentialParams tp = params(r1, r2, 2.0);
  const double R = reduced_radius(r1, r2);
  const V3 nc = V3(0.3, -0.5, 0.8).normalized();
  V3 n1, n2;
  make_pointers(nc, 0.08, n1, n2);
  const Eigen::Quaterniond qa = random_quat(), qb = random_quat();
  // body-frame pointers from the space-frame ones at step n
  const V3 b1 = qa.conjugate() * n1, b2 = qb.conjugate() * n2;
  const V3 xa0 = (r1 + r2 - 1e-10) * nc, xb0(0, 0, 0);
  const V3 va(2.0, -1.0, 0.5), vb(-1.5, 0.7, 0.2), wa = 3e7 * uni3(), wb = 3e7 * uni3();
  auto defect = [&](double dt, double &independent, double &scale) {
    // state n
    TangentialOut on;
    tangential_zero(on);
    double a[3], b[3], c[3];
    put(n1, a);
    put(n2, b);
    put(nc, c);
    pointer_forces<CH_ROLL | CH_SLIDE>(a, b, c, r1, r2, R, 1.0 / (xa0 - xb0).norm(), tp, on);
    // state n+1: positions advanced by dt v, orientations by one rotation step
    const V3 xa1 = xa0 + dt * va, xb1 = xb0 + dt * vb, d1 = xa1 - xb1;
    double qa1[4] = {qa.w(), qa.x(), qa.y(), qa.z()}, qb1[4] = {qb.w(), qb.x(), qb.y(), qb.z()}, w1[3], w2[3];
    put(wa, w1);
    put(wb, w2);
    quat_rotate_step(qa1, w1, dt);
    quat_rotate_step(qb1, w2, dt);
    double Ra[9], Rb[9], bb1[3], bb2[3], m1[3], m2[3], nab[3];
    quat_to_rotation(qa1, Ra);
    quat_to_rotation(qb1, Rb);
    put(b1, bb1);
    put(b2, bb2);
    rotation_body_to_space(Ra, bb1, m1);
    rotation_body_to_space(Rb, bb2, m2);
    put(d1.normalized(), nab);
    TangentialOut o1;
    tangential_zero(o1);
    pointer_forces<CH_ROLL | CH_SLIDE>(m1, m2, nab, r1, r2, R, 1.0 / d1.norm(), tp, o1);
    PairContactInput in;
    put(d1, in.dx);
    put(va - vb, in.vij);
    in.wa = w1;
    in.wb = w2;
    in.ra = r1;
    in.rb = r2;
    in.s = 1.0;
    in.dt = dt;
    double vab[3];
    put(va - vb, vab);
    const V3 Wn = ev(on.F1), W1 = ev(o1.F1);
    independent = (o1.U_r + o1.U_s) - (on.U_r + on.U_s) +
                  0.5 * dt * ((Wn + W1).dot(va - vb) + (ev(on.M1) + ev(o1.M1)).dot(wa) + (ev(on.M2) + ev(o1.M2)).dot(wb));
    // the size of the terms the defect is the difference of (round-off: 1e-16 of it)
    scale = (o1.U_r + o1.U_s) + (on.U_r + on.U_s);
    return pointer_step_defect<CH_ROLL | CH_SLIDE>(m1, m2, in, R, tp, vab, o1);
  };
  double i1 = 0.0, i2 = 0.0, s1 = 0.0, s2 = 0.0;
  const double e1 = defect(4e-11, i1, s1), e2 = defect(2e-11, i2, s2);
  printf("[ defect ] dt 4e-11: %.4e (independent %.4e, terms %.1e), dt 2e-11: %.4e, ratio %.2f\n", e1, i1, s1, e2,
         e1 / e2);
  EXPECT_NEAR(e1, i1, 1e-13 * s1);
  EXPECT_NEAR(e2, i2, 1e-13 * s2);
  EXPECT_GT(std::fabs(i2), 1e-12 * s2);    // the defect is far above the round-off of its terms
  EXPECT_GT(std::fabs(e1), 0.0);
  EXPECT_NEAR(e1 / e2, 8.0, 1.0);
}
