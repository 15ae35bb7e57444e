# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
"""The two-ice-monomer deck shared by check_builtin_lammps.py and check_install_route.py, and how they run it.

Two Wada et al. 2007 ice monomers (r = 0.1 um) at 0.1 nm overlap (below delta0 = 1 nm, so the contact pulls them
together), pair dust/jkr with fix dust/orient, dt = 1e-11 s; the caller adds its run and a tagged print line."""
import argparse
import os
import subprocess
import sys

DECK = """{load}
units si
atom_style sphere
atom_modify map array
boundary f f f
comm_modify vel yes
region box block -1e-6 1e-6 -1e-6 1e-6 -1e-6 1e-6
create_box 1 box
create_atoms 1 single -0.9995e-7 0 0 units box
create_atoms 1 single  0.9995e-7 {y2} 0 units box
set type 1 diameter 2e-7
set type 1 density 1000
pair_style dust/jkr
pair_coeff * * {matfile} ice_wada2007
neighbor 2e-8 bin
timestep 1e-11
fix q all dust/orient
"""


def required_args(*keys):
    """the command line of the checks: every option of KEYS required"""
    ap = argparse.ArgumentParser()
    for k in keys:
        ap.add_argument(k, required=True)
    return ap.parse_args()


def deck(load, matfile, tail, y2="0"):
    """the deck with LOAD as its first line ('' or 'plugin load ...'), the material file MATFILE, the second
    monomer displaced by Y2 [m] sideways, and TAIL (LAMMPS commands) appended"""
    return DECK.format(load=load, matfile=matfile, y2=y2) + tail


def run_tagged(who, lmp, cwd, text, tag, env=None):
    """runs LMP on TEXT in CWD (created) and returns (the floats after TAG on the last line starting with 'TAG ',
    the screen output); exits with WHO: ... when LAMMPS fails or prints no such line"""
    os.makedirs(cwd, exist_ok=True)
    with open(os.path.join(cwd, "in.deck"), "w") as f:
        f.write(text)
    p = subprocess.run([lmp, "-in", "in.deck", "-log", "log.deck", "-nocite"], cwd=cwd, env=env,
                       capture_output=True, text=True)
    res = [l.split()[1:] for l in p.stdout.splitlines() if l.startswith(tag + " ")]
    if p.returncode != 0 or not res:
        sys.exit(f"{who}: {lmp} failed in {cwd}:\n{p.stdout[-3000:]}\n{p.stderr[-2000:]}")
    return [float(x) for x in res[-1]], p.stdout
