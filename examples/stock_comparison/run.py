#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
"""The same aggregate collision with pair dust/jkr and with stock pair granular (jkr + mindlin + rolling sds +
twisting marshall), over impact speeds: growth efficiency and outcome class, restructuring (coordination number),
and the energy dissipated (per channel for dust/jkr).

  LMP=/path/to/lmp python3 run.py [--out DIR] [--method bam1] [--N 100] [--speeds "1.5 3 6 12"] [--b 0]
                                  [--jobs 2] [--np 1] [--full]

The plugin is found through LAMMPS_PLUGIN_PATH and the material file through LAMMPS_POTENTIALS (set from this
checkout when unset). Writes comparison.csv and comparison.png (plot.py). --full: N = 1000, 8 speeds.

Both styles are analysed the same way, from the dumps: two monomers are connected when their centres are closer
than r_i + r_j + delta_c (delta_c of compute dust/scales, the break distance of pair dust/jkr; pair granular breaks
closer, at the pull-off force), and the outcome comes from classify() of examples/aggregate_collision/plot.py.
"""
import os
import subprocess
import sys
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import dustagg_examples as dx  # noqa: E402
sys.path.insert(0, os.path.join(dx.TOP, "validation"))
from unionfind import UnionFind    # noqa: E402  (validation/unionfind.py: the one union-find of the scripts)

HERE = os.path.dirname(os.path.abspath(__file__))
DECK = os.path.join(HERE, "in.stock_comparison")


def material(path, name):
    """E, nu, gamma of a material block of dustagg.materials (SI), as the file gives them."""
    vals, inside = {}, False
    for line in open(path):
        tok = line.split("#")[0].split()
        if not tok:
            continue
        if tok[0] == "material":
            inside = tok[1] == name
        elif tok[0] == "end":
            if inside:
                break
        elif inside:
            vals[tok[0]] = tok[1]
    if not {"E", "nu", "gamma"} <= set(vals):
        sys.exit(f"run.py: material {name} not found (with E, nu, gamma) in {path}")
    return vals["E"], vals["nu"], vals["gamma"]


def labels(x, y, z, rad, reach):
    """Connected components of the pairs with centre distance < r_i + r_j + reach (union-find)."""
    n = len(x)
    p = np.stack([x, y, z], axis=1)
    uf = UnionFind(n)
    coord = 0
    for i in range(n):
        d = np.linalg.norm(p[i + 1:] - p[i], axis=1)
        js = np.nonzero(d < rad[i] + rad[i + 1:] + reach)[0] + i + 1
        coord += len(js)
        for j in js:
            uf.union(i, int(j))
    return np.array(uf.labels()), 2.0 * coord / n


def lammps(args, env, cwd, log, np_=1):
    return dx.lammps(DECK, args, env, cwd, log, np_)


kv = dx.tagged


def main():
    ap = dx.collision_args(__doc__, "1.5 3 6 12", "0", "N = 1000, 8 speeds")
    ap.add_argument("--method", default="bam1")
    ap.add_argument("--tmin", default="0.0")
    a = ap.parse_args()
    if a.full:
        a.N, a.speeds = 1000, "0.75 1.5 3 4.5 6 9 12 18"
    env = dx.lammps_env()
    E, nu, gamma = material(os.path.join(env["LAMMPS_POTENTIALS"], "dustagg.materials"), a.material)
    mod = dx.aggregate_collision_plot()    # classify(), read_dump(): one definition of the outcome classes
    os.makedirs(a.out, exist_ok=True)
    out = os.path.abspath(a.out)
    jobs = [(s, float(v)) for v in a.speeds.split() for s in ("dust", "granular")]
    t0 = time.time()

    def one(job):
        style, v = job
        p = f"{style}_{a.method}_N{a.N}_v{v:g}_b{a.b}"
        text, wall = lammps(dict(style=style, E=E, nu=nu, gamma=gamma, method=a.method, N=a.N, seed=a.seed,
                                 material=a.material, r=a.r, vimp=v, b=a.b, tcross=a.tcross, tmin=a.tmin, out=p), env, out, f"log.{p}.lammps", a.np)
        res, bd = kv(text, "RESULT"), kv(text, "BUILD")
        before = mod.read_dump(os.path.join(out, p + "_before.dump"))
        after = mod.read_dump(os.path.join(out, p + "_after.dump"))
        dc = float(kv(text, "SCALES")["delta_c"])
        lab0, c0 = labels(before["x"], before["y"], before["z"], before["radius"], dc)
        lab, c1 = labels(after["x"], after["y"], after["z"], after["radius"], dc)
        before["c_frag[1]"], after["c_frag[1]"] = lab0.astype(float), lab.astype(float)
        cls, nfrag, f1, f2, fgr = mod.classify(before, after)
        ts = np.loadtxt(os.path.join(out, p + ".dat"), comments="#", ndmin=2)
        ek0, ek = float(res["E_kin0"]), float(res["E_kin"])
        row = dict(style=style, method=a.method, N=a.N, vimp=v, b=a.b, outcome=cls, n_fragments=nfrag,
                   largest_mass_fraction=f1, growth_efficiency=fgr, coordination_before=c0, coordination_after=c1,
                   E_kin0=ek0, E_kin_end_fraction=ek / ek0, vrel_end=float(res["vrel"]),
                   dissipated_fraction=(ts[-1, 4] - ts[0, 4]) / ek0 if style == "dust" else float("nan"),
                   roll_fraction=(ts[-1, 5] - ts[0, 5]) / ek0 if style == "dust" else float("nan"),
                   slide_fraction=(ts[-1, 6] - ts[0, 6]) / ek0 if style == "dust" else float("nan"),
                   twist_fraction=(ts[-1, 7] - ts[0, 7]) / ek0 if style == "dust" else float("nan"),
                   break_fraction=(ts[-1, 8] - ts[0, 8]) / ek0 if style == "dust" else float("nan"),
                   closure=(ts[-1, 9] - ts[0, 9]) / ek0 if style == "dust" else float("nan"),
                   phi=0.5 * (float(bd["phi1"]) + float(bd["phi2"])), wall_s=round(wall, 1))
        for f in (p + "_before.dump", p + "_after.dump", p + ".data"):
            os.remove(os.path.join(out, f))
        print(f"run.py: {p}: {cls}, f_gr {fgr:+.3f}, coordination {c0:.2f} -> {c1:.2f}, E_kin left "
              f"{ek / ek0:.3f} ({wall:.0f} s, {time.time() - t0:.0f} s so far)", flush=True)
        return row

    rows = dx.run_jobs(one, jobs, a.jobs)
    dx.write_table(os.path.join(out, "comparison.csv"), rows)
    subprocess.run([sys.executable, os.path.join(HERE, "plot.py"), out], check=True)
    print(f"run.py: results in {out} (comparison.csv, comparison.png, *.dat, log.*.lammps); {time.time() - t0:.0f} s")


if __name__ == "__main__":
    main()
