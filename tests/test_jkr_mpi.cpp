// SPDX-License-Identifier: GPL-2.0-only
// Copyright (c) 2026 the DUSTAGG developers (LICENSE)
// 1 vs 2 vs 4 MPI ranks: a colliding pair of small clusters (contacts made and broken) agrees with a serial run
// made inside the same job on rank 0, to <= 1e-10 relative, in newton on and off.
#include "lammps_helpers.h"

using namespace DustTest;

namespace {
const Ice ice;

std::vector<std::string> scene(const std::string &newton)
{
  return two_cluster_scene(newton, ice.v_stick(), ice.period(), ice.r, ice.rho, 2.0 * ice.r - ice.scales().delta0);
}

struct Result {
  std::vector<double> x, v;
  double book;
  std::vector<double> entries;    // the other book entries and element 14 (the shadow bookings' cross terms read
                                  // the last forces of ghost atoms)
};

Result run(MPI_Comm comm, const std::string &newton)
{
  Lmp L(comm);
  L.cmds(scene(newton));
  L.cmd("run 2500 post no");
  Result r{L.gather("x"), L.gather("v"), L.equal("c_e[3]"), {}};
  for (int k : {4, 10, 11, 12, 14, 6}) r.entries.push_back(L.equal("c_e[" + std::to_string(k) + "]"));
  return r;
}
}    // namespace

TEST(JkrMpiTest, RanksAgreeWithSerial)
{
  SerialComm serial;
  const int rank = serial.rank, size = serial.size;
  const MPI_Comm solo = serial.comm;
  for (const char *newton : {"on", "off"}) {
    Result ref;
    if (rank == 0) ref = run(solo, newton);
    Result par = run(MPI_COMM_WORLD, newton);
    if (rank != 0) continue;
    ASSERT_EQ(ref.x.size(), par.x.size());
    double vmax = 0.0;
    for (double v : ref.v) vmax = std::max(vmax, std::fabs(v));
    for (size_t i = 0; i < ref.x.size(); ++i) {
      EXPECT_NEAR(par.x[i], ref.x[i], 1e-10 * ice.r) << newton << " np " << size << " x " << i;
      EXPECT_NEAR(par.v[i], ref.v[i], 1e-10 * vmax) << newton << " np " << size << " v " << i;
    }
    // contacts did break in this scene, and the book agrees
    EXPECT_GT(ref.book, 0.0);
    EXPECT_NEAR(par.book, ref.book, 1e-10 * std::fabs(ref.book)) << newton;
    // so do the creation, rolling, sliding and twisting entries, element 14 and the total, to the order of sums
    for (size_t k = 0; k < ref.entries.size(); ++k)
      EXPECT_NEAR(par.entries[k], ref.entries[k], 1e-9 * std::fabs(ref.book)) << newton << " entry " << k;
    EXPECT_NE(ref.entries[4], 0.0);    // element 14: the live H~ - E of the bound clusters
  }
}

// walls under MPI: a cluster thrown at a fixed bottom wall while a top wall moves down (wall contacts made, broken
// and migrating between ranks); agrees with the serial run, and so do the wall forces
TEST(JkrMpiTest, WallsAgreeWithSerial)
{
  SerialComm serial;
  const int rank = serial.rank, size = serial.size;
  const MPI_Comm solo = serial.comm;
  const auto sc = ice.scales();
  const double a = 2.0 * ice.r - sc.delta0;
  auto lines = [&](const std::string &newton) {
    std::vector<std::string> l = {"units si", "atom_style sphere", "atom_modify map array", "boundary f f f",
                                  "newton " + newton, "comm_modify vel yes",
                                  "region box block " + num(-4 * a) + " " + num(4 * a) + " " + num(-4 * a) + " " +
                                      num(4 * a) + " 0 " + num(8 * a) + " units box",
                                  "create_box 1 box"};
    for (auto &c : cubic_block(3, 3, 3, a, -a, -a, a)) l.push_back(c);
    const std::vector<std::string> rest = {
        "set type 1 diameter " + num(2.0 * ice.r), "set type 1 density " + num(ice.rho),
        "velocity all set 1.0 0.5 " + num(-2.5 * ice.v_stick()) + " units box", "pair_style dust/jkr",
        "pair_coeff * * " + potentials() + " ice_wada2007", "neighbor 2e-8 bin", "neigh_modify delay 0 every 1 check yes",
        "fix nve all nve/sphere", "fix q all dust/orient",
        // walls 1 nm from the cluster's faces: contacts form at once (a short run keeps event timing identical)
        "fix w all wall/dust wall zlo " + num(a - ice.r - 1e-9) + " wall zhi " + num(3.0 * a + ice.r + 1e-9) +
            " vel 0 0 -3.0",
        "timestep " + num(ice.period() / 100.0), "compute e all dust/energy", "thermo 0"};
    l.insert(l.end(), rest.begin(), rest.end());
    return l;
  };
  for (const char *newton : {"on", "off"}) {
    Result ref;
    double fref[2] = {0, 0};
    if (rank == 0) {
      Lmp L(solo);
      L.cmds(lines(newton));
      L.cmd("run 800 post no");
      ref = {L.gather("x"), L.gather("v"), L.equal("c_e[3]")};
      fref[0] = L.equal("f_w[1][3]");
      fref[1] = L.equal("c_e[13]");
    }
    Lmp L(MPI_COMM_WORLD);
    L.cmds(lines(newton));
    L.cmd("run 800 post no");
    Result par{L.gather("x"), L.gather("v"), L.equal("c_e[3]")};
    const double fpar[2] = {L.equal("f_w[1][3]"), L.equal("c_e[13]")};
    if (rank != 0) continue;
    double vmax = 0.0;
    for (double v : ref.v) vmax = std::max(vmax, std::fabs(v));
    for (size_t i = 0; i < ref.x.size(); ++i) {
      EXPECT_NEAR(par.x[i], ref.x[i], 1e-10 * ice.r) << newton << " np " << size << " x " << i;
      EXPECT_NEAR(par.v[i], ref.v[i], 1e-10 * vmax) << newton << " np " << size << " v " << i;
    }
    EXPECT_NEAR(fpar[0], fref[0], 1e-9 * sc.Fc) << newton;
    EXPECT_NE(fref[1], 0.0);    // the moving wall did work
    EXPECT_NEAR(fpar[1], fref[1], 1e-10 * std::fabs(fref[1])) << newton;
  }
}

DUSTTEST_MPI_MAIN
