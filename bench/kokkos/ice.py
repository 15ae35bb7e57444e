# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
"""The ice monomers of the tests (ice_wada2007 of dustagg.materials, Wada et al. 2007: r = 0.1 um,
rho = 1000 kg/m^3) and their contact scales for the Kokkos check and benchmark inputs, read from compute
dust/scales of pair dust/jkr (no contact formula is re-derived here): F_c, delta_0, v_stick, k_n and the normal
period T_n of two such monomers; dt = T_n/100 and the equilibrium spacing a = 2r - delta_0.

Runs $LMP (one process, CPU styles) with the plugin $PLUGIN once, on import."""
import os
import shlex
import subprocess
import tempfile

r, rho = 1.0e-7, 1000.0
MATERIAL = "ice_wada2007"
material_file = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))),
                             "potentials", "dustagg.materials")

# columns of compute dust/scales (docs/compute_dust_scales.rst) for the type pair (1,1)
COLUMNS = {"Fc": 5, "delta0": 7, "delta_c": 8, "v_stick": 10, "k_n": 11, "period": 18}


def read_scales(lmp, plugin):
    """the COLUMNS of compute dust/scales for two ice monomers of radius r and density rho"""
    deck = "\n".join([
        f"plugin load {plugin}", "units si", "atom_style sphere", "atom_modify map array", "boundary f f f",
        "comm_modify vel yes", "region box block -1e-6 1e-6 -1e-6 1e-6 -1e-6 1e-6 units box", "create_box 1 box",
        f"create_atoms 1 single {-2 * r!r} 0 0 units box", f"create_atoms 1 single {2 * r!r} 0 0 units box",
        f"set type 1 diameter {2 * r!r}", f"set type 1 density {rho!r}",
        "pair_style dust/jkr rolling no sliding no twisting no", f"pair_coeff * * {material_file} {MATERIAL}",
        "neighbor 2e-8 bin", "timestep 1e-15", "compute S all dust/scales", "run 0 post no",
        'print "ICE_SCALES ' + " ".join(f"$(c_S[1][{c}]:%.17g)" for c in COLUMNS.values()) + '"']) + "\n"
    with tempfile.TemporaryDirectory() as tmp:
        with open(os.path.join(tmp, "in.ice"), "w") as f:
            f.write(deck)
        p = subprocess.run(shlex.split(lmp) + ["-in", "in.ice", "-log", "none", "-nocite"], cwd=tmp,
                           capture_output=True, text=True)
    got = [l.split()[1:] for l in p.stdout.splitlines() if l.startswith("ICE_SCALES ")]
    if p.returncode != 0 or not got or len(got[-1]) != len(COLUMNS):
        raise SystemExit(f"ice.py: compute dust/scales of {MATERIAL} failed with LMP={lmp} PLUGIN={plugin}:\n"
                         f"{p.stdout[-2000:]}\n{p.stderr[-1000:]}")
    return dict(zip(COLUMNS, (float(x) for x in got[-1])))


_s = read_scales(os.environ["LMP"], os.environ["PLUGIN"])
Fc, delta0, delta_c, v_stick, k_n, period = (_s[k] for k in COLUMNS)
dt = period / 100.0
a = 2.0 * r - delta0
