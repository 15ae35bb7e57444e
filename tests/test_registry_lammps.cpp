// SPDX-License-Identifier: GPL-2.0-only
// Copyright (c) 2026 the DUSTAGG developers (LICENSE)
// The registry of contact laws (dust_core_registry.h) as the styles read it: every registered normal, damping and
// rolling law is accepted by pair_style dust/jkr and used by fix wall/dust, gets the history block the registry
// names and a kernel of its own, is documented in docs/pair_dust_jkr.rst, and an unknown name gives the error
// listing the registered ones.  A law added to the registry is covered here without editing this file.
#include "lammps_helpers.h"

#include "force.h"
#include "pair.h"

#include <fstream>
#include <set>
#include <sstream>

using namespace DustTest;
using namespace DustAgg;

namespace {
constexpr double r = 0.6e-6;    // silicate_seizinger2012 monomers (the material has t_vis and k_d)

/* Two monomers in contact (delta = 0.2 nm, about delta0) resting on a zlo wall (delta_w = 0.2 nm), pushed
   together and into the wall at 0.02 m/s, one spinning: the pair contact and both wall contacts exist from the
   setup on and stay bound (kinetic energy 1.5e-18 J, a tenth of the JKR breaking energy), the normal force,
   damping and all three tangential channels act. */
std::vector<std::string> scene(const std::string &laws)
{
  const double z = r - 0.2e-9, x = r - 0.1e-9;
  return {"units si", "atom_style sphere", "atom_modify map array", "boundary f f f", "comm_modify vel yes",
          "region box block -4e-6 4e-6 -4e-6 4e-6 0 4e-6", "create_box 1 box",
          "create_atoms 1 single " + num(-x) + " 0 " + num(z) + " units box",
          "create_atoms 1 single " + num(x) + " 0 " + num(z) + " units box", "set type 1 diameter " + num(2 * r),
          "set type 1 density 2000", "pair_style dust/jkr " + laws,
          "pair_coeff * * " + potentials() + " silicate_seizinger2012", "neighbor 1e-7 bin",
          "fix nve all nve/sphere", "fix q all dust/orient", "fix w all wall/dust wall zlo 0.0",
          "velocity all set 0 0 -0.02 units box", "set atom 1 vx 0.02", "set atom 2 vx -0.02",
          "set atom 1 omega 0 2e4 0", "timestep 5e-11", "compute e all dust/energy", "compute agg all dust/aggregate",
          "thermo 0"};
}

std::string read_doc(const std::string &name)
{
  std::ifstream in(std::string(DUSTAGG_DOCS) + "/" + name);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}    // namespace

// every law triple runs in the pair and the wall fix; the history has the registry's blocks; damping books energy
// exactly when the law has a damping block; each law has its own kernel (distinct trajectories)
TEST(RegistryLammpsTest, EveryLawRunsInPairAndWall)
{
  using namespace Registry;
  std::set<std::string> traj_normal[NDAMPING], traj_damping[NNORMAL];
  for (int n = 0; n < NNORMAL; ++n)
    for (int d = 0; d < NDAMPING; ++d)
      for (int rl = 0; rl < NROLLING; ++rl) {
        const std::string laws = std::string("normal ") + normal_laws[n].name + " damping " + damping_laws[d].name +
            " rolling_law " + rolling_laws[rl].name;
        SCOPED_TRACE(laws);
        Lmp L;
        L.cmds(scene(laws));
        L.cmd("run 400 post no");
        int dim;
        const int hsize = *(int *) L.lmp->force->pair->extract("size_history", dim);
        // flag, the laws' blocks, pointers n_a, n_b (6), twist angle (1): all channels are on
        EXPECT_EQ(hsize, 1 + normal_laws[n].history + damping_laws[d].history + rolling_laws[rl].history + 6 + 1);
        EXPECT_DOUBLE_EQ(L.equal("c_agg[4]"), 1.0);    // the pair contact held: mean coordination 2 N_c/N = 1
        EXPECT_DOUBLE_EQ(L.equal("f_w[1][4]"), 2.0);   // both atoms on the wall
        const double e_damp = L.equal("c_e[5]");
        if (damping_laws[d].history > 0) EXPECT_GT(e_damp, 0.0);
        else EXPECT_EQ(e_damp, 0.0);
        EXPECT_TRUE(std::isfinite(L.equal("c_e[6]")));
        const std::string pos = num(L.atom_value("x", 1, 0)) + " " + num(L.atom_value("x", 1, 2)) + " " +
            num(L.atom_value("omega", 1, 1));
        traj_normal[d].insert(pos);
        traj_damping[n].insert(pos);
      }
  // with the same damping (rolling) law, each normal law moves the atoms differently, and vice versa: no index
  // falls through to another law's kernel
  for (int d = 0; d < NDAMPING; ++d) EXPECT_EQ((int) traj_normal[d].size(), NNORMAL * NROLLING) << damping_laws[d].name;
  for (int n = 0; n < NNORMAL; ++n) EXPECT_EQ((int) traj_damping[n].size(), NDAMPING * NROLLING) << normal_laws[n].name;
}

// an unknown name stops with an error that lists every registered name of that kind
TEST(RegistryLammpsTest, UnknownLawListsRegisteredNames)
{
  using namespace Registry;
  struct Kind {
    const char *keyword;
    const LawEntry *laws;
    int n;
  };
  const Kind kinds[] = {{"normal", normal_laws, NNORMAL}, {"damping", damping_laws, NDAMPING},
                        {"rolling_law", rolling_laws, NROLLING}};
  for (const Kind &k : kinds) {
    Lmp L;
    std::string msg;
    try {
      L.cmds({"units si", "atom_style sphere", std::string("pair_style dust/jkr ") + k.keyword + " nosuchlaw"});
    } catch (std::exception &e) {
      msg = e.what();
    }
    EXPECT_NE(msg.find("'nosuchlaw' unknown"), std::string::npos) << msg;
    for (int j = 0; j < k.n; ++j) EXPECT_NE(msg.find(k.laws[j].name), std::string::npos) << k.keyword << ": " << msg;
  }
}

// every registered law is documented on the pair_style page: a value in the Syntax block ("*name* = ...") and a
// section label ".. _pair_dust_jkr_<kind>_<name>:" in the Description
TEST(RegistryLammpsTest, EveryLawHasItsDocSection)
{
  using namespace Registry;
  const std::string doc = read_doc("pair_dust_jkr.rst");
  ASSERT_FALSE(doc.empty()) << DUSTAGG_DOCS;
  auto check = [&](const char *kind, const LawEntry *laws, int n) {
    for (int j = 0; j < n; ++j) {
      const std::string name = laws[j].name;
      EXPECT_NE(doc.find("*" + name + "* = "), std::string::npos) << kind << " " << name << ": no Syntax entry";
      EXPECT_NE(doc.find(".. _pair_dust_jkr_" + std::string(kind) + "_" + name + ":"), std::string::npos)
          << kind << " " << name << ": no section label";
    }
  };
  check("normal", normal_laws, NNORMAL);
  check("damping", damping_laws, NDAMPING);
  check("rolling", rolling_laws, NROLLING);
}

DUSTTEST_MPI_MAIN
