#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
"""Built aggregates stay at rest: each dust_aggregate method (about 300 Wada ice monomers, r = 0.1 um) run for
--steps steps (default 1e5, dt = 1e-11 s, below T_fast/50 of these monomers) with pair dust/jkr, all channels
inelastic (its defaults), no damping.  Pass: the aggregate is one connected part at the start (pairs within
r_i + r_j, counted here from a dump; every such pair forms a JKR contact on the first step), no contact breaks
(book entry 'breaking' of compute dust/energy stays 0) and compute dust/aggregate counts one fragment (the parts
counted here) at every sample.  rbd
cakes are many trees on their floor: there only "no contact broken" is required.  Reported too: the largest
kinetic energy over |U_N| and the largest displacement.  Contacts placed at r_i + r_j - delta0 start at rest (round-off
kinetic energy); a pair that came within r_i + r_j by accident (not placed against each other) starts below delta0
and pulls in, which is what the kinetic energy of bpca, bam1 and bam2 shows.  The rows with relax yes show the same
aggregates relaxed by the command (every pair within r_i + r_j moved to r_i + r_j - delta0 where the contact network
allows it; the relaxation's sweeps and residual, from the command's summary, are in the CSV).

Writes validation/aggregates_at_rest.csv and .png.
Usage: LMP=/path/to/lmp PLUGIN=/path/to/dustaggplugin.so /usr/bin/python3 validation/aggregates_at_rest.py
       [--steps N] [--out DIR]
"""
import argparse
import csv
import os
import shlex
import subprocess
import sys
import tempfile

import numpy as np

from unionfind import labels

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(HERE)
MATFILE = os.path.join(TOP, "potentials", "dustagg.materials")
R0 = 1.0e-7
CASES = [("bpca", 300, ""), ("bcca", 256, ""), ("bam1", 300, ""), ("bam2", 300, ""), ("cpe", 300, "phi 0.5"),
         ("hex", 300, ""), ("rbd", 300, "cake 2e-6 2e-6 4e-6"),
         # relax yes: the accidental pairs put at r_i + r_j - delta0 too (bam2: over-constrained, relax warns)
         ("bpca", 300, "relax yes"), ("bam1", 300, "relax yes"), ("bam2", 300, "relax yes")]


def components(r, x, period=None, tol=1e-10):
    """Connected parts of the graph of pairs with |x_i - x_j| <= (r_i + r_j)(1 + tol) (union-find, brute force);
    period: the box lengths of the periodic directions (None or inf where not periodic), minimum image."""
    dx = x[:, None, :] - x[None, :, :]
    if period is not None:
        L = np.asarray(period, float)
        per = np.isfinite(L)
        dx[..., per] -= L[per] * np.round(dx[..., per] / L[per])
    d2 = (dx ** 2).sum(-1)
    touch = d2 <= ((r[:, None] + r[None, :]) * (1 + tol)) ** 2
    return len(set(labels(len(r), zip(*np.nonzero(np.triu(touch, 1))))))


def run(lmp, plugin, method, n, extra, steps, tmp):
    every = max(1, steps // 100)
    rbd = method == "rbd"
    box = "region box block -1e-6 1e-6 -1e-6 1e-6 -2e-6 2e-6 units box" if rbd else \
        "region box block -1e-5 1e-5 -1e-5 1e-5 -1e-5 1e-5 units box"
    deck = f"""plugin load {plugin}
units si
atom_style sphere
atom_modify map array
boundary {'p p f' if rbd else 'f f f'}
comm_modify vel yes
{box}
create_box 1 box
pair_style dust/jkr
pair_coeff * * {MATFILE} ice_wada2007
dust_aggregate {method} {n} type 1 radius {R0!r} center 0 0 0 seed 3 {extra}
write_dump all custom start.dump id radius x y z modify sort id format float %.17g
neighbor 2e-8 bin
fix nve all nve/sphere
fix q all dust/orient
compute e all dust/energy
compute d all displace/atom
compute dmax all reduce max c_d[4]
compute agg all dust/aggregate
timestep 1e-11
fix ts all ave/time {every} 1 {every} c_e[1] c_e[2] c_e[3] c_dmax c_agg[5] file ts.dat
thermo {steps}
run {steps}
"""
    with open(os.path.join(tmp, "in.rest"), "w") as f:
        f.write(deck)
    p = subprocess.run(shlex.split(lmp) + ["-in", "in.rest", "-log", "log.lammps", "-screen", "none", "-nocite"],
                       cwd=tmp, capture_output=True, text=True)
    log = open(os.path.join(tmp, "log.lammps")).read()
    if p.returncode != 0:
        sys.exit(f"aggregates_at_rest.py: LAMMPS failed for {method}:\n{log[-2000:]}\n{p.stderr[-1000:]}")
    # the command's summary line on relax: "relax yes: S Gauss-Seidel sweeps, ... = R0 before, R after (...)"
    # or "relax no: K of P pairs within r_i + r_j are off ... = R0)"
    relax = next((ln.strip() for ln in log.splitlines() if ln.strip().startswith("relax ")), "")
    start = np.loadtxt(os.path.join(tmp, "start.dump"), skiprows=9)
    ts = np.loadtxt(os.path.join(tmp, "ts.dat"), comments="#")
    return start[:, 1], start[:, 2:5], ts, relax


def relax_numbers(line):
    """(sweeps, pairs off d_eq before, residual before, residual after) from the command's relax line."""
    import re
    num = r"([0-9.eE+-]+)"
    m = re.match(rf"relax yes: {num} Gauss-Seidel sweeps, {num} of {num} pairs .*= {num} before, {num} after", line)
    if m:
        return int(m.group(1)), int(m.group(2)), m.group(4), m.group(5)
    m = re.match(rf"relax no: {num} of {num} pairs .*= {num}\)", line)
    if m:
        return 0, int(m.group(1)), m.group(3), m.group(3)
    return "-", "-", "-", "-"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--steps", type=int, default=100000)
    ap.add_argument("--out", default=HERE)
    a = ap.parse_args()
    lmp, plugin = os.environ.get("LMP"), os.environ.get("PLUGIN")
    if not lmp or not plugin:
        sys.exit("aggregates_at_rest.py: set LMP (lmp executable) and PLUGIN (dustaggplugin.so)")
    rows, series = [], {}
    for method, n, extra in CASES:
        with tempfile.TemporaryDirectory() as tmp:
            r, x, ts, relax = run(lmp, plugin, method, n, extra, a.steps, tmp)
        sweeps, off, res0, res1 = relax_numbers(relax)
        ncomp = components(r, x, (2e-6, 2e-6, np.inf) if method == "rbd" else None)    # rbd: p p f box
        ke, un, broken, dmax, frag = ts[:, 1], ts[:, 2], ts[:, 3], ts[:, 4], ts[:, 5]
        ke_ratio = float(np.max(ke / np.abs(un)))
        # compute dust/aggregate's fragment count (live contacts) must equal the parts counted here at every sample
        ok = broken.max() == 0.0 and (ncomp == 1 or method == "rbd") and frag.min() == frag.max() == ncomp
        label = method + (" relax" if "relax yes" in extra else "")
        rows.append(dict(method=method, relax="yes" if "relax yes" in extra else "no", N=len(r), steps=a.steps,
                         near_pairs_off_deq=off, relax_sweeps=sweeps, residual_before=res0, residual_after=res1,
                         parts_at_start=ncomp,
                         fragments_min=int(frag.min()), fragments_max=int(frag.max()),
                         energy_broken=f"{broken.max():.3g}", max_ke_over_UN=f"{ke_ratio:.3g}",
                         max_displacement_over_r=f"{dmax.max() / R0:.3g}", passed="pass" if ok else "FAIL"))
        series[label] = (ts[:, 0], ke / np.abs(un))
        print(" ".join(f"{k}={v}" for k, v in rows[-1].items()), flush=True)
    os.makedirs(a.out, exist_ok=True)
    csv_path = os.path.join(a.out, "aggregates_at_rest.csv")
    with open(csv_path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for m, (t, k) in series.items():
        ax.semilogy(t, np.maximum(k, 1e-30), label=m, ls="--" if m.endswith(" relax") else "-")
    ax.set_xlabel("step (dt = 1e-11 s)")
    ax.set_ylabel("kinetic energy / |U_N|")
    ax.legend(fontsize=8)
    ax.set_title("built aggregates at rest (pair dust/jkr, all channels inelastic)")
    fig.tight_layout()
    png = os.path.join(a.out, "aggregates_at_rest.png")
    fig.savefig(png, dpi=110)
    print(f"{sum(r['passed'] == 'pass' for r in rows)} of {len(rows)} pass; wrote {csv_path} and {png}")
    print(f"reproduce: LMP={lmp} PLUGIN={plugin} /usr/bin/python3 {os.path.relpath(__file__, TOP)} --steps {a.steps}")


if __name__ == "__main__":
    main()
