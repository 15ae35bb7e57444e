// SPDX-License-Identifier: GPL-2.0-only
// Copyright (c) 2026 the DUSTAGG developers (LICENSE)
// Helpers for LAMMPS-level tests: a LAMMPS instance driven through its C++ interface (as LAMMPS's unittest does)
// with the DUSTAGG plugin loaded, and the Wada et al. 2007 ice monomer scene.
#ifndef DUSTAGG_TESTS_LAMMPS_HELPERS_H
#define DUSTAGG_TESTS_LAMMPS_HELPERS_H

#include "dust_contact_core.h"

#include "atom.h"
#include "fix.h"
#include "input.h"
#include "lammps.h"
#include "library.h"
#include "modify.h"
#include "variable.h"

#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <cstdio>
#include <string>
#include <vector>

namespace DustTest {

// full-precision number for input lines (std::to_string keeps only 6 decimals)
// the communicator of rank 0 alone (MPI_COMM_NULL on the other ranks), for a serial reference run inside an MPI
// test; freed at scope exit
struct SerialComm {
  int rank = 0, size = 1;
  MPI_Comm comm = MPI_COMM_NULL;
  SerialComm()
  {
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    MPI_Comm_split(MPI_COMM_WORLD, rank == 0 ? 0 : MPI_UNDEFINED, 0, &comm);
  }
  ~SerialComm()
  {
    if (comm != MPI_COMM_NULL) MPI_Comm_free(&comm);
  }
  SerialComm(const SerialComm &) = delete;
  SerialComm &operator=(const SerialComm &) = delete;
};

inline std::string num(double x)
{
  char buf[40];
  snprintf(buf, sizeof(buf), "%.17g", x);
  return buf;
}

struct Lmp {
  LAMMPS_NS::LAMMPS *lmp = nullptr;
  explicit Lmp(MPI_Comm comm = MPI_COMM_WORLD, bool verbose = false, const std::vector<const char *> &extra = {})
  {
    std::vector<const char *> args = {"dusttest", "-log", "none", "-nocite"};
    args.insert(args.end(), extra.begin(), extra.end());
    if (!verbose) {
      args.push_back("-screen");
      args.push_back("none");
    }
    lmp = new LAMMPS_NS::LAMMPS((int) args.size(), (char **) args.data(), comm);
    cmd(std::string("plugin load ") + DUSTAGG_PLUGIN);
  }
  ~Lmp() { delete lmp; }
  Lmp(const Lmp &) = delete;
  Lmp &operator=(const Lmp &) = delete;
  void cmd(const std::string &line) { lmp->input->one(line); }
  void cmds(const std::vector<std::string> &lines)
  {
    for (const auto &l : lines) cmd(l);
  }
  double equal(const std::string &expr)
  {
    cmd("variable dusttest_tmp equal " + expr);
    return lmp->input->variable->compute_equal("v_dusttest_tmp");
  }
  // per-atom double quantity ("x", "v", ...) of atom with this tag, component k (any rank layout)
  double atom_value(const char *name, int tag, int k)
  {
    const int natoms = (int) lmp->atom->natoms;
    std::vector<double> buf(3 * natoms);
    lammps_gather_atoms(lmp, (char *) name, 1, 3, buf.data());
    return buf[3 * (tag - 1) + k];
  }
  std::vector<double> gather(const char *name)
  {
    std::vector<double> buf(3 * (size_t) lmp->atom->natoms);
    lammps_gather_atoms(lmp, (char *) name, 1, 3, buf.data());
    return buf;
  }
  // the series stored by 'fix ID all vector 1 ...' (one value per step)
  std::vector<double> fix_series(const std::string &id)
  {
    auto *fix = lmp->modify->get_fix_by_id(id);
    std::vector<double> out;
    if (!fix) return out;
    for (int k = 0; k < fix->size_vector; ++k) out.push_back(fix->compute_vector(k));
    return out;
  }
};

// Wada 2007 ice monomers, r = 0.1 um, SI units (Wada et al. 2007, Table 1)
struct Ice {
  double r = 1.0e-7, E = 7.0e9, nu = 0.25, gamma = 0.1, rho = 1000.0;
  double mass() const { return 4.0 / 3.0 * DustAgg::JkrConst::pi * r * r * r * rho; }
  DustAgg::ContactScales scales() const
  {
    const auto m = DustAgg::mix_materials(E, nu, gamma, 0, 0, E, nu, gamma, 0, 0);
    return DustAgg::jkr_scales(0.5 * r, m.Estar, gamma);
  }
  double mu() const { return 0.5 * mass(); }
  // T5: v_s = sqrt(2 * 0.935503 F_c delta_c / mu)
  double v_stick() const
  {
    const auto sc = scales();
    return std::sqrt(2.0 * 0.935503 * sc.Fc * sc.delta_c / mu());
  }
  // T4: normal period 2 pi sqrt(mu/k_n), k_n = (6/5) E* a0 (test_core SmallOscillationStiffnessT4)
  double k_n() const
  {
    const auto sc = scales();
    return 1.2 * sc.Fc / sc.delta0;
  }
  double period() const { return 2.0 * DustAgg::JkrConst::pi * std::sqrt(mu() / k_n()); }
  double e_hyst() const
  {
    const auto sc = scales();
    return 0.935503 * sc.Fc * sc.delta_c;
  }
};

inline std::string potentials(const std::string &file = "dustagg.materials")
{
  return std::string(DUSTAGG_POTENTIALS) + "/" + file;
}

// atoms of a simple cubic block created one by one, so that atom IDs do not depend on the number of ranks
// (create_atoms on a region numbers atoms rank by rank)
inline std::vector<std::string> cubic_block(int nx, int ny, int nz, double a, double x0, double y0, double z0)
{
  std::vector<std::string> out;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        out.push_back("create_atoms 1 single " + num(x0 + i * a) + " " + num(y0 + j * a) + " " + num(z0 + k * a) +
                      " units box");
  return out;
}

// two 27-monomer ice clusters (simple cubic at the JKR equilibrium spacing) approaching at 2 v_s, slightly offset so
// that rolling, sliding and twisting events fire; atom IDs do not depend on the number of ranks
inline std::vector<std::string> two_cluster_scene(const std::string &newton, double v_stick, double period,
                                                  double r, double rho, double spacing, const std::string &vy1 = "0",
                                                  const std::string &vz2 = "0")
{
  const double a = spacing;
  std::vector<std::string> l = {"units si", "atom_style sphere", "atom_modify map array", "boundary f f f",
                                "newton " + newton, "comm_modify vel yes",
                                "region box block " + num(-8 * a) + " " + num(8 * a) + " " + num(-4 * a) + " " +
                                    num(4 * a) + " " + num(-4 * a) + " " + num(4 * a) + " units box",
                                "create_box 1 box"};
  for (auto &c : cubic_block(3, 3, 3, a, (-4.0 + 0.49) * a, (-1.0 + 0.07) * a, -1.0 * a)) l.push_back(c);
  for (auto &c : cubic_block(3, 3, 3, a, (2.0 - 0.49) * a, (-1.0 - 0.07) * a, (-1.0 + 0.03) * a)) l.push_back(c);
  for (const std::string &c :
       {std::string("group g1 id 1:27"), std::string("group g2 id 28:54"), "set type 1 diameter " + num(2.0 * r),
        "set type 1 density " + num(rho), "velocity g1 set " + num(2.0 * v_stick) + " " + vy1 + " 0 units box",
        "velocity g2 set " + num(-2.0 * v_stick) + " 0 " + vz2 + " units box", std::string("pair_style dust/jkr"),
        "pair_coeff * * " + potentials() + " ice_wada2007", std::string("neighbor 2e-8 bin"),
        std::string("neigh_modify delay 0 every 1 check yes"), std::string("fix nve all nve/sphere"),
        std::string("fix q all dust/orient"), "timestep " + num(period / 100.0),
        std::string("compute e all dust/energy"), std::string("thermo 0")})
    l.push_back(c);
  return l;
}

// write a material file into the test scratch folder and return its path
inline std::string write_scratch_file(const std::string &name, const std::string &text)
{
  const std::string path = std::string(DUSTAGG_SCRATCH) + "/" + name;
  FILE *fp = fopen(path.c_str(), "w");
  EXPECT_NE(fp, nullptr) << path;
  if (fp) {
    fputs(text.c_str(), fp);
    fclose(fp);
  }
  return path;
}

// the message of the error that the command raises ("" if none)
inline std::string error_of(Lmp &L, const std::string &cmd)
{
  try {
    L.cmd(cmd);
  } catch (std::exception &e) {
    return e.what();
  }
  return "";
}

// run the lines; the last must raise an error whose message contains 'expect' (never a crash or a hang)
inline void expect_error(const std::vector<std::string> &lines, const std::string &expect)
{
  Lmp L;
  std::string msg;
  try {
    L.cmds(lines);
  } catch (std::exception &e) {
    msg = e.what();
  }
  EXPECT_NE(msg.find(expect), std::string::npos) << "expected '" << expect << "', got '" << msg << "'";
}

// energy closure over a run, from a per-step series of c_e[6] (compute dust/energy named e): the largest
// excursion |E_tot(t) - E_tot(0)| and the final one
struct Closure {
  double max, last;
};
// the closure series of compute dust/energy's total (element 6), or of another equal-style expression: e.g.
// "c_e[6]-c_e[14]", the closure of E without the modified energy's live part
inline Closure closure_series(Lmp &L, int steps, const std::string &expr = "c_e[6]")
{
  L.cmd("variable dusttest_e equal " + expr);
  L.cmd("fix dusttest_fv all vector 1 v_dusttest_e");
  L.cmd("run " + std::to_string(steps) + " post no");
  const auto s = L.fix_series("dusttest_fv");
  Closure c{0.0, std::fabs(s.back() - s.front())};
  for (double x : s) c.max = std::max(c.max, std::fabs(x - s.front()));
  L.cmd("unfix dusttest_fv");
  L.cmd("variable dusttest_e delete");
  return c;
}

// two monomers on the x axis, gap 'gap' between surfaces, approaching with relative speed vrel
inline std::vector<std::string> two_monomer_setup(double r, double rho, double gap, double vrel, double dt,
                                                  const std::string &pair_style, const std::string &material,
                                                  const std::string &newton = "on")
{
  const double half = r + 0.5 * gap;
  return {"units si",
          "atom_style sphere",
          "atom_modify map array",
          "boundary f f f",
          "newton " + newton,
          "comm_modify vel yes",
          "region box block -2e-6 2e-6 -2e-6 2e-6 -2e-6 2e-6",
          "create_box 1 box",
          "create_atoms 1 single " + num(-half) + " 0.0 0.0 units box",
          "create_atoms 1 single " + num(half) + " 0.0 0.0 units box",
          "set type 1 diameter " + num(2.0 * r),
          "set type 1 density " + num(rho),
          "group a id 1",
          "group b id 2",
          "velocity a set " + num(0.5 * vrel) + " 0 0 units box",
          "velocity b set " + num(-0.5 * vrel) + " 0 0 units box",
          "pair_style " + pair_style,
          "pair_coeff * * " + potentials() + " " + material,
          "neighbor 2e-8 bin",
          "neigh_modify delay 0 every 1 check yes",
          "fix nve all nve/sphere",
          "fix q all dust/orient",
          "timestep " + num(dt),
          "compute e all dust/energy",
          "variable sep equal (x[2]-x[1])",
          "variable vr equal vx[2]-vx[1]",
          "thermo 0"};
}

// the scenes of the non-finite and radius checks (test_checks_lammps, test_kokkos): two ice monomers 2e-9 m apart
// at 1 m/s on which fix addforce puts an infinite force from step 4 on (no re-neighboring within the run, which
// would stop on the coordinates first) ...
inline std::vector<std::string> infinite_force_setup(const std::string &nancheck, const std::string &newton = "on")
{
  const Ice ice;
  auto l = two_monomer_setup(ice.r, ice.rho, 2e-9, 1.0, 1e-11, "dust/jkr nancheck " + nancheck, "ice_wada2007", newton);
  l.push_back("neigh_modify delay 0 every 1000 check no");
  l.push_back("variable big equal (step>3)*1e308*(1+(step>3)*9)");
  l.push_back("fix inf a addforce v_big 0 0");
  return l;
}

// ... and one ice monomer of type 1 with an empty type 2, into which fix deposit inserts an atom of LAMMPS's default
// radius 0.5 during the run (larger than the cutoff of type 2 assumed)
inline std::vector<std::string> two_types_setup(const std::string &newton = "on")
{
  const Ice ice;
  return {"units si", "atom_style sphere", "atom_modify map array", "boundary f f f", "newton " + newton,
          "comm_modify vel yes", "region box block -2e-6 2e-6 -2e-6 2e-6 -2e-6 2e-6", "create_box 2 box",
          "create_atoms 1 single 0 0 0 units box", "set type 1 diameter " + num(2 * ice.r), "set type 1 density 1000"};
}
inline std::vector<std::string> oversize_deposit_setup(const std::string &newton = "on")
{
  auto l = two_types_setup(newton);
  const std::vector<std::string> more = {"pair_style dust/jkr",
                                         "pair_coeff * * " + potentials() + " ice_wada2007 ice_wada2007",
                                         "neighbor 2e-8 bin",
                                         "fix nve all nve/sphere",
                                         "fix q all dust/orient",
                                         "timestep 1e-11",
                                         "region ins block 1e-6 1.5e-6 -5e-7 5e-7 -5e-7 5e-7 units box",
                                         "fix dep all deposit 1 2 5 12345 region ins units box"};
  l.insert(l.end(), more.begin(), more.end());
  return l;
}

// gtest main with MPI
#define DUSTTEST_MPI_MAIN                                       \
  int main(int argc, char **argv)                               \
  {                                                             \
    MPI_Init(&argc, &argv);                                     \
    ::testing::InitGoogleTest(&argc, argv);                     \
    int rank = 0;                                               \
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);                       \
    if (rank != 0) {                                            \
      auto &listeners = ::testing::UnitTest::GetInstance()->listeners(); \
      delete listeners.Release(listeners.default_result_printer());      \
    }                                                           \
    const int rc = RUN_ALL_TESTS();                             \
    int all = 0;                                                \
    MPI_Allreduce(&rc, &all, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD); \
    MPI_Finalize();                                             \
    return all;                                                 \
  }

}    // namespace DustTest

#endif
