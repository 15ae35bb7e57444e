#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
"""DUSTAGG compiled into LAMMPS (ctest builtin_lammps), the lmp of scripts/build_into_lammps.sh: 'lmp -h' lists the
DUSTAGG package and its styles, and a deck without 'plugin load' (two ice monomers released at 0.1 nm overlap,
oscillating about the JKR equilibrium for about 4 normal periods) gives the trajectory of the same deck run with the
plugin in the plugin-enabled LAMMPS, to 1e-9 relative (the built-in build is compiled at another optimization level,
so the two agree to rounding, not bitwise; over 500 steps rounding stays below 1e-12 relative, measured).

usage: check_builtin_lammps.py --builtin BUILD_DIR --lmp PLUGIN_LMP --plugin PLUGIN --potentials DIR --scratch DIR
Prints "skipped:" and exits 77 when no built-in build is configured (DUSTAGG_BUILTIN_DIR).
"""
import os
import subprocess
import sys

from ice_pair_deck import deck, required_args, run_tagged

# after the shared deck (ice_pair_deck.py): at rest, second monomer 0.2 nm sideways, 500 steps
TAIL = """velocity all set 0 0 0
fix nve all nve/sphere
variable sep equal x[2]-x[1]
run 500 post no
print "RESULT ${sep} $(fx[1]) $(fy[1]) $(vy[2])"
"""


def run(lmp, cwd, load, matfile):
    return run_tagged("check_builtin_lammps", lmp, cwd, deck(load, matfile, TAIL, y2="2e-10"), "RESULT")[0]


def main():
    a = required_args("--builtin", "--lmp", "--plugin", "--potentials", "--scratch")
    blmp = os.path.join(a.builtin, "lmp")
    if not a.builtin or not os.access(blmp, os.X_OK):
        print(f"skipped: no LAMMPS with DUSTAGG built in (DUSTAGG_BUILTIN_DIR='{a.builtin}'; "
              "scripts/build_into_lammps.sh builds one)")
        sys.exit(77)
    h = subprocess.run([blmp, "-h"], capture_output=True, text=True).stdout
    pk = h.split("Installed packages:")[-1].split("List of individual style options")[0]
    for word, where in (("DUSTAGG", pk), ("dust/jkr", h), ("dust/orient", h), ("wall/dust", h),
                        ("dust/scales", h), ("dust_aggregate", h)):
        if word not in where:
            sys.exit(f"check_builtin_lammps: '{word}' missing from 'lmp -h' of {blmp}")
    mat = os.path.join(a.potentials, "dustagg.materials")
    out = os.path.join(a.scratch, "builtin_lammps")
    got = run(blmp, os.path.join(out, "builtin"), "", mat)
    ref = run(a.lmp, os.path.join(out, "plugin"), f"plugin load {a.plugin}", mat)
    scale = [max(abs(r), 1e-300) for r in ref]
    if not all(abs(g - r) <= 1e-9 * s for g, r, s in zip(got, ref, scale)) or got[1] == 0.0:
        sys.exit(f"check_builtin_lammps: built-in {got} vs plugin {ref}")
    print(f"check_builtin_lammps: pass (separation {got[0]:.9e} m, fx {got[1]:.6e} N after 500 steps, "
          f"built-in and plugin agree)")


if __name__ == "__main__":
    main()
