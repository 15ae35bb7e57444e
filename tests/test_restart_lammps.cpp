// SPDX-License-Identifier: GPL-2.0-only
// Copyright (c) 2026 the DUSTAGG developers (LICENSE)
// Restart state that cannot be restored is an error, never a silent misread: a contact history written with
// other pair_style damping/channel keywords, and fix dust/orient or fix wall/dust state left without its fix;
// 'pair_modify restart_mismatch discard' accepts the loss explicitly.
#include "lammps_helpers.h"

using namespace DustTest;

namespace {
const Ice ice;

std::string scratch(const std::string &name)
{
  return std::string(DUSTAGG_SCRATCH) + "/" + name;
}

// ice with a viscoelastic time, so that damping may be switched on when reading
std::string damped_ice()
{
  return write_scratch_file("ice_restart.dust",
                            "material ice_damped\n E 7.0e9\n nu 0.25\n gamma 0.1\n xi_crit 8e-10\n t_vis 2e-12\nend\n");
}

// two monomers that stuck (0.9 v_s) and oscillate in contact, written with the given pair_style arguments;
// optionally with a far-away fix wall/dust w
std::string write_bound_pair(const std::string &name, const std::string &style, bool wall = false)
{
  const std::string file = scratch(name);
  Lmp L;
  auto setup = two_monomer_setup(ice.r, ice.rho, 2e-10, 0.9 * ice.v_stick(), ice.period() / 200.0, style,
                                 "ice_damped");
  setup[17] = "pair_coeff * * " + damped_ice() + " ice_damped";
  L.cmds(setup);
  if (wall) L.cmd("fix w all wall/dust wall zlo -1.5e-6");
  L.cmd("run 3000 post no");
  EXPECT_LT(L.equal("x[2]-x[1]"), 2.0 * ice.r);    // in contact when written
  L.cmd("write_restart " + file);
  return file;
}

// what a restart does not store
std::vector<std::string> resume(const std::string &file, const std::vector<std::string> &more)
{
  std::vector<std::string> l = {"read_restart " + file, "comm_modify vel yes", "neighbor 2e-8 bin",
                                "neigh_modify delay 0 every 1 check yes", "fix nve all nve/sphere",
                                "compute e all dust/energy", "thermo 0"};
  l.insert(l.end(), more.begin(), more.end());
  return l;
}

const std::string normal_only = "dust/jkr rolling no sliding no twisting no";
const std::string layout_error = "the damping or channel keywords changed the contact history layout";
}    // namespace

// written normal-only (2 doubles per contact); read with the default channels (9) or with damping added (6): the
// same error as a changed pair_style without a restart, also after 'pair_style none'
TEST(RestartLammpsTest, ChangedHistoryLayoutIsAnError)
{
  const std::string file = write_bound_pair("normal_only.restart", normal_only);
  auto lines = resume(file, {"pair_style dust/jkr", "fix q all dust/orient", "run 0 post no"});
  expect_error(lines, layout_error);
  expect_error(lines, "file: 2 doubles per contact: flag, event force (damping none rolling no sliding no twisting no)");
  lines = resume(file, {"pair_style " + normal_only + " damping viscoelastic", "fix q all dust/orient",
                        "run 0 post no"});
  expect_error(lines, layout_error);
  lines = resume(file, {"pair_style none", "pair_style " + normal_only + " damping viscoelastic",
                        "pair_coeff * * " + damped_ice() + " ice_damped", "fix q all dust/orient", "run 0 post no"});
  expect_error(lines, layout_error);
  // and the other way round: written with damping and the default channels, read normal-only
  const std::string full = write_bound_pair("damped_full.restart", "dust/jkr damping viscoelastic");
  expect_error(resume(full, {"pair_style " + normal_only, "fix q all dust/orient", "run 0 post no"}), layout_error);
}

// the per-atom wall history follows the same keywords: two monomers resting on a wall (no pair contact), written
// normal-only (2 doubles per wall: flag, event force), read with the default channels (9)
TEST(RestartLammpsTest, ChangedWallHistoryLayoutIsAnError)
{
  const std::string file = scratch("wall_normal_only.restart");
  {
    Lmp L;
    auto setup = two_monomer_setup(ice.r, ice.rho, 1e-7, 0.0, ice.period() / 200.0, normal_only, "ice_wada2007");
    L.cmds(setup);
    L.cmd("fix w all wall/dust wall zlo " + num(-ice.r + 1e-9));    // 1 nm overlap: both touch the wall
    L.cmd("run 200 post no");
    EXPECT_EQ(L.equal("f_w[1][4]"), 2.0);    // two wall contacts when written
    L.cmd("write_restart " + file);
  }
  const std::string wall = "fix w all wall/dust wall zlo " + num(-ice.r + 1e-9);
  expect_error(resume(file, {"pair_style dust/jkr", "fix q all dust/orient", wall, "run 0 post no"}),
               "the restart file's wall history has 2 doubles per wall, the pair style's damping and channel "
               "keywords now need 9");    // flag + event force, + pointer, anchor, twist
  Lmp L;
  L.cmds(resume(file, {"pair_style dust/jkr", "pair_modify restart_mismatch discard", "fix q all dust/orient", wall,
                       "run 0 post no"}));
  EXPECT_EQ(L.equal("f_w[1][4]"), 2.0);    // re-formed as new contacts
}

// the same keywords read the history: the run continues as the uninterrupted one (two monomers: bitwise)
TEST(RestartLammpsTest, SameKeywordsContinue)
{
  const std::string file = write_bound_pair("normal_only_same.restart", normal_only);
  double x_ref = 0.0;
  {
    Lmp L;
    L.cmds(resume(file, {"fix q all dust/orient", "run 1000 post no"}));
    x_ref = L.equal("x[2]-x[1]");
  }
  Lmp L;
  L.cmds(resume(file, {"pair_style " + normal_only, "fix q all dust/orient", "run 1000 post no"}));
  EXPECT_EQ(L.equal("x[2]-x[1]"), x_ref);
  EXPECT_LT(x_ref, 2.0 * ice.r + ice.scales().delta_c);    // still bound
}

// the shadow keyword is stored: 'shadow no' stays off after read_restart (no store of the last forces, element 14
// of compute dust/energy 0), the default stays on
TEST(RestartLammpsTest, ShadowKeywordIsStored)
{
  for (const bool off : {true, false}) {
    const std::string file = write_bound_pair(off ? "shadow_no.restart" : "shadow_yes.restart",
                                              off ? "dust/jkr shadow no" : "dust/jkr");
    Lmp L;
    L.cmds(resume(file, {"fix q all dust/orient", "run 10 post no"}));
    EXPECT_EQ(L.lmp->modify->get_fix_by_id("DUST_LAST_FORCE") == nullptr, off);
    if (off) EXPECT_EQ(L.equal("c_e[14]"), 0.0);
    else EXPECT_NE(L.equal("c_e[14]"), 0.0);    // the bound pair's live H~ - E
  }
}

// pair_modify restart_mismatch discard: the history is dropped with a warning; the contact re-forms as a new one
// (its creation booked), so the energies stay those of a two-monomer system, not the misread ones
TEST(RestartLammpsTest, DiscardDropsTheHistory)
{
  const std::string file = write_bound_pair("normal_only_discard.restart", normal_only);
  {
    Lmp L;
    L.cmds(resume(file, {"pair_style dust/jkr", "pair_modify restart_mismatch discard", "fix q all dust/orient",
                         "run 100 post no"}));
    // |elastic + booked| stays within a few hysteresis energies of a monomer pair (a misread is 1e6 times more)
    const double e = L.equal("c_e[2]+c_e[3]+c_e[4]+c_e[7]+c_e[8]+c_e[9]");
    EXPECT_TRUE(std::isfinite(e));
    EXPECT_LT(std::fabs(e), 10.0 * ice.e_hyst());
  }
  // (a second instance cannot load the plugin while the first is alive)
  expect_error(resume(file, {"pair_modify restart_mismatch keep"}), "restart_mismatch 'keep' unknown");
}

// fix dust/orient with another ID than in the restart file, and a forgotten fix wall/dust: errors naming the fix
// of the restart file; accepted with 'pair_modify restart_mismatch discard'
TEST(RestartLammpsTest, UnmatchedFixStateIsAnError)
{
  const std::string file = write_bound_pair("with_wall.restart", "dust/jkr", true);
  expect_error(resume(file, {"fix q2 all dust/orient", "fix w all wall/dust wall zlo -1.5e-6", "run 0 post no"}),
               "the restart file holds the state of fix q (style dust/orient)");
  expect_error(resume(file, {"fix q all dust/orient", "run 0 post no"}),
               "the restart file holds the state of fix w (style wall/dust)");
  // every command that initializes the system drops unclaimed restart state: write_restart too
  expect_error(resume(file, {"fix q all dust/orient", "write_restart " + scratch("lost_wall.restart")}),
               "fix w (style wall/dust)");
  {    // the right IDs: no error
    Lmp L;
    EXPECT_NO_THROW(L.cmds(resume(file, {"fix q all dust/orient", "fix w all wall/dust wall zlo -1.5e-6",
                                         "run 10 post no"})));
  }
  Lmp L;
  EXPECT_NO_THROW(L.cmds(resume(file, {"pair_modify restart_mismatch discard", "fix q2 all dust/orient",
                                       "run 10 post no"})));
}

DUSTTEST_MPI_MAIN
