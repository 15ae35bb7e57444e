#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
"""The contact events with damping (issue 15 item 1, the damped check): two silicate monomers (r = 0.6 um, the
parameters of silicate_seizinger2012 with t_vis = 1.25e-11 s, damping viscoelastic), head-on at 5 v_s (they stick
below about 3 v_s), restitution over NPHASE contact phases at dt = T_n/30 ... T_n/240 against the value at T_n/1920
(mean of 4 phases; no analytic value with damping), for events located and step.  Writes damped.csv (one row per
scheme and dt: worst and mean error over the phases).

  LMP_LIB=/path/to/liblammps.so PLUGIN=build/dustaggplugin.so python3 bench/events/damped.py [--phases 16]"""
import argparse, csv, math, os, sys, tempfile

here = os.path.dirname(os.path.abspath(__file__))
ap = argparse.ArgumentParser()
ap.add_argument("--phases", type=int, default=16)
ap.add_argument("--divs", default="30,60,120,240")
ap.add_argument("--vf", type=float, default=5.0)
ap.add_argument("--out", default=os.path.join(here, "results"))
ap.add_argument("--schemes", default="step,located")
ap.add_argument("--tag", default="", help="suffix of the CSV name")
args = ap.parse_args()
sys.path.insert(0, here)
from lmpc import Lmp, head_on    # noqa: E402
os.makedirs(args.out, exist_ok=True)
r, rho = 0.6e-6, 2650.0
matfile = os.path.join(tempfile.mkdtemp(), "silicate_damped.dust")
with open(matfile, "w") as f:
    f.write("material sil_damped\n E 5.4e10\n nu 0.17\n gamma 0.020\n xi_crit 2e-9\n t_vis 1.25e-11\nend\n")


def scene(L, events, gap, v, dt):
    head_on(L, r, rho, gap, v, dt,
            f"pair_style dust/jkr events {events} damping viscoelastic rolling no sliding no twisting no",
            f"pair_coeff * * {matfile} sil_damped")


L = Lmp()
scene(L, "located", 1e-8, 0.0, 1e-12)
L.cmd("compute S all dust/scales")
L.cmd("run 0 post no")
vs, Tn = L.eq("c_S[1][10]"), L.eq("c_S[1][18]")
L.close()


def restitution(events, div, phase):
    dt = Tn / div
    v = args.vf * vs
    L = Lmp()
    scene(L, events, (2.0 + phase) * dt * v, v, dt)
    L.cmd(f"run {int(math.ceil(3.0 * Tn / dt)) + 3} post no")
    e = L.eq("vx[2]-vx[1]") / v
    L.close()
    return e


ref = sum(restitution("located", 1920, (k + 0.5) / 4) for k in range(4)) / 4
print(f"damped silicate at {args.vf} v_s: reference restitution (T_n/1920) {ref:.8f}")
rows = []
for events in args.schemes.split(","):
    for div in [int(d) for d in args.divs.split(",")]:
        err = [restitution(events, div, (k + 0.5) / args.phases) - ref for k in range(args.phases)]
        rows.append({"events": events, "Tn_over_dt": div, "restitution_err_max": max(map(abs, err)),
                     "restitution_err_mean": sum(err) / len(err), "reference": ref})
        print(f"{events:8s} T_n/{div:<4d} |e - e_ref| max {rows[-1]['restitution_err_max']:.3e}", flush=True)
with open(os.path.join(args.out, f"damped{args.tag}.csv"), "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
    w.writeheader()
    w.writerows(rows)
