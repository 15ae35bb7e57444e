# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
"""ctypes driver of the LAMMPS library for the bench scripts of this folder (one instance per run): the driver of
bench/workprec (lmp_lib) with the library and the plugin from the environment (LMP_LIB, PLUGIN)."""
import os, sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "workprec"))
import lmp_lib    # noqa: E402

libpath, plugin = os.environ.get("LMP_LIB"), os.environ.get("PLUGIN")
if not libpath or not plugin:
    sys.exit("set LMP_LIB (liblammps.so of the LAMMPS the plugin was built for) and PLUGIN")
_lib = lmp_lib.Lib(libpath, plugin)


class Lmp(lmp_lib.Lmp):
    def __init__(self):
        super().__init__(_lib)


def head_on(L, r, rho, gap, v, dt, pair_style, pair_coeff, extra=()):
    """two equal monomers (radius r, density rho) GAP apart approaching head-on at relative speed v, with the
    PAIR_STYLE and PAIR_COEFF lines, nve/sphere at dt, then the EXTRA commands and 'thermo 0'"""
    half = r + 0.5 * gap
    for c in ["units si", "atom_style sphere", "atom_modify map array", "boundary f f f", "comm_modify vel yes",
              "region box block -4e-6 4e-6 -2e-6 2e-6 -2e-6 2e-6", "create_box 1 box",
              f"create_atoms 1 single {-half!r} 0 0 units box", f"create_atoms 1 single {half!r} 0 0 units box",
              f"set type 1 diameter {2 * r!r}", f"set type 1 density {rho!r}", "group a id 1", "group b id 2",
              f"velocity a set {0.5 * v!r} 0 0 units box", f"velocity b set {-0.5 * v!r} 0 0 units box",
              pair_style, pair_coeff, "neighbor 5e-8 bin", "neigh_modify delay 0 every 1 check yes",
              "fix nve all nve/sphere", f"timestep {dt!r}", *extra, "thermo 0"]:
        L.cmd(c)
