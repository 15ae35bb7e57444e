#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
"""Work-precision of the contact events (pair_style dust/jkr events located|step; issue 15 items 1 and 4):
two silicate monomers (silicate_seizinger2012, r = 0.6 um, damping none), head-on, for dt = T_n/30 ... T_n/480 and
NPHASE contact phases (the initial gap varies by one step of approach, so creation and break fall at every fraction
of a step).  Per scheme, dt and phase:
  - restitution at 1.5 v_s, against the analytic sqrt(1 - (v_s/v)^2) (exact without damping: the pair loses
    E_hyst = U_N(-delta_c));
  - sticking velocity by bisection (the pair broke within the run or not), against the analytic v_s;
  - CPU seconds of the collision run (the work).
v_s, T_n and delta_c come from compute dust/scales (no formula re-derived here).
Writes events_wp.csv (one row per scheme, dt, phase), events_summary.csv and events_wp.png (error against
steps per T_n and against CPU time).  --before PLUGIN adds the located scheme of another build (e.g. the main
branch before a change) as the scheme 'located-before', run in a separate process on the same machine.

  LMP_LIB=/path/to/liblammps.so PLUGIN=build/dustaggplugin.so python3 bench/events/run.py [--phases 16]
      [--before OTHER/dustaggplugin.so]"""
import argparse, csv, ctypes, math, os, subprocess, sys, tempfile, time

here = os.path.dirname(os.path.abspath(__file__))
top = os.path.dirname(os.path.dirname(here))
ap = argparse.ArgumentParser()
ap.add_argument("--phases", type=int, default=16)
ap.add_argument("--divs", default="30,60,120,240,480")
ap.add_argument("--bisect", type=int, default=14, help="bisection steps for v_s (0: skip)")
ap.add_argument("--out", default=os.path.join(here, "results"))
ap.add_argument("--schemes", default="step,located", help="the events keyword values to run")
ap.add_argument("--name", default="", help="the scheme name in the output for a single scheme")
ap.add_argument("--before", default="", help="a plugin whose located scheme is added as 'located-before'")
ap.add_argument("--no-plot", action="store_true")
args = ap.parse_args()
sys.path.insert(0, here)
from lmpc import Lmp, head_on    # noqa: E402
os.makedirs(args.out, exist_ok=True)
mat = os.path.join(top, "potentials", "dustagg.materials")
r, rho, material = 0.6e-6, 2650.0, "silicate_seizinger2012"


def scene(L, events, gap, v, dt):
    head_on(L, r, rho, gap, v, dt, f"pair_style dust/jkr events {events} rolling no sliding no twisting no",
            f"pair_coeff * * {mat} {material}", ["compute e all dust/energy"])


def scales():
    L = Lmp()
    scene(L, "located", 1e-8, 0.0, 1e-12)
    L.cmd("compute S all dust/scales")
    L.cmd("run 0 post no")
    s = {k: L.eq(f"c_S[1][{c}]") for k, c in (("dc", 8), ("ehyst", 9), ("vs", 10), ("Tn", 18))}
    L.close()
    return s


S = scales()
vs, Tn, dc = S["vs"], S["Tn"], S["dc"]
print(f"silicate r = 0.6 um: v_s = {vs:.6g} m/s, T_n = {Tn:.6g} s, delta_c = {dc:.4g} m")


def collide(events, div, k, vf):
    """one collision at vf v_s, phase k: returns (v_out/v_in, broke, cpu seconds)"""
    dt = Tn / div
    v = vf * vs
    gap = (2.0 + (k + 0.5) / args.phases) * dt * v    # contact after 2 + phase steps
    L = Lmp()
    scene(L, events, gap, v, dt)
    n = int(math.ceil(3.0 * Tn / dt)) + 3    # creation, a half period in contact, the break and beyond
    L.cmd("run 0 post no")
    t0 = time.process_time()
    L.cmd(f"run {n} post no")
    cpu = time.process_time() - t0
    vr = L.eq("vx[2]-vx[1]")
    broke = L.eq("x[2]-x[1]") > 2 * r + dc and vr > 0    # separated beyond the contact range
    L.close()
    return vr / v, broke, cpu


rows = []
e_exact = math.sqrt(1 - 1 / 1.5 ** 2)
schemes = args.schemes.split(",")
for events in schemes:
    name = args.name or events
    for div in [int(d) for d in args.divs.split(",")]:
        for k in range(args.phases):
            e, broke, cpu = collide(events, div, k, 1.5)
            row = {"events": name, "Tn_over_dt": div, "phase": k, "restitution": e,
                   "restitution_error": e - e_exact, "cpu_s": cpu}
            if args.bisect:
                lo, hi = 0.9, 1.1
                for _ in range(args.bisect):
                    mid = 0.5 * (lo + hi)
                    if collide(events, div, k, mid)[1]: hi = mid
                    else: lo = mid
                row["v_stick_error"] = 0.5 * (lo + hi) - 1.0
                row["v_stick_resolution"] = 0.5 * (hi - lo)
            rows.append(row)
        sel = [x for x in rows if x["events"] == name and x["Tn_over_dt"] == div]
        msg = f"{name:15s} T_n/{div:<4d} restitution |err| max {max(abs(x['restitution_error']) for x in sel):.3e}"
        if args.bisect:
            msg += f"  v_s err min {min(x['v_stick_error'] for x in sel):+.3e} max {max(x['v_stick_error'] for x in sel):+.3e}"
        print(msg, flush=True)

if args.before:
    # the located scheme of the other build, in its own process (two builds of the plugin in one process would share
    # their symbols)
    tmp = tempfile.mkdtemp()
    env = dict(os.environ, PLUGIN=args.before)
    subprocess.run([sys.executable, os.path.abspath(__file__), "--phases", str(args.phases), "--divs", args.divs,
                    "--bisect", str(args.bisect), "--out", tmp, "--schemes", "located", "--name", "located-before",
                    "--no-plot"], env=env, check=True)
    with open(os.path.join(tmp, "events_wp.csv")) as f:
        for x in csv.DictReader(f):
            rows.append({k: (v if k == "events" else (int(v) if k in ("Tn_over_dt", "phase") else float(v)))
                         for k, v in x.items()})
names = list(dict.fromkeys(x["events"] for x in rows))
with open(os.path.join(args.out, "events_wp.csv"), "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
    w.writeheader()
    w.writerows(rows)
summary = []
for events in names:
    for div in sorted({x["Tn_over_dt"] for x in rows}):
        sel = [x for x in rows if x["events"] == events and x["Tn_over_dt"] == div]
        s = {"events": events, "Tn_over_dt": div,
             "restitution_err_max": max(abs(x["restitution_error"]) for x in sel),
             "restitution_err_mean": sum(x["restitution_error"] for x in sel) / len(sel),
             "cpu_s_mean": sum(x["cpu_s"] for x in sel) / len(sel)}
        if args.bisect:
            s["v_stick_err_max"] = max(abs(x["v_stick_error"]) for x in sel)
            s["v_stick_err_min_signed"] = min(x["v_stick_error"] for x in sel)
            s["v_stick_err_max_signed"] = max(x["v_stick_error"] for x in sel)
        summary.append(s)
for events in names:
    sel = [s for s in summary if s["events"] == events]
    for key in ("restitution_err_max",) + (("v_stick_err_max",) if args.bisect else ()):
        xs = [math.log(s["Tn_over_dt"]) for s in sel]
        ys = [math.log(max(s[key], 1e-16)) for s in sel]
        n = len(xs)
        mx, my = sum(xs) / n, sum(ys) / n
        slope = sum((a - mx) * (b - my) for a, b in zip(xs, ys)) / sum((a - mx) ** 2 for a in xs)
        print(f"{events:15s} fitted order of {key}: {-slope:.2f}")
        for s in sel: s[key + "_order_fit"] = -slope
with open(os.path.join(args.out, "events_summary.csv"), "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(summary[0].keys()))
    w.writeheader()
    w.writerows(summary)

if args.no_plot:
    sys.exit(0)
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
panels = [("restitution_err_max", "max |e - e_exact| over phases (1.5 v_s)")]
if args.bisect:
    panels.append(("v_stick_err_max", "max |v_s,num/v_s - 1| over phases"))
fig, axes = plt.subplots(len(panels), 2, figsize=(10, 3.8 * len(panels)), squeeze=False)
for row_, (key, label) in enumerate(panels):
    for col, xkey in enumerate(("Tn_over_dt", "cpu_s_mean")):
        ax = axes[row_][col]
        for events, mk in zip(names, ("o-", "s-", "^-", "v-")):
            sel = [s for s in summary if s["events"] == events]
            ax.loglog([s[xkey] for s in sel], [max(s[key], 1e-12) for s in sel], mk, label=f"events {events}")
        if xkey == "Tn_over_dt":
            x = [s["Tn_over_dt"] for s in summary if s["events"] == "located"]
            y0 = [s[key] for s in summary if s["events"] == "located"][0]
            ax.loglog(x, [y0 * (x[0] / v) ** 2 for v in x], "k--", lw=0.8, label="slope -2")
            ax.loglog(x, [y0 * (x[0] / v) ** 1.5 for v in x], "k:", lw=0.8, label="slope -1.5")
            ax.set_xlabel("steps per normal period T_n")
        else:
            ax.set_xlabel("CPU seconds per collision (loaded 2-core box)")
        ax.set_ylabel(label)
        ax.legend(fontsize=8)
fig.suptitle(f"two silicate monomers (0.6 um), head-on, undamped, {args.phases} contact phases")
fig.tight_layout()
fig.savefig(os.path.join(args.out, "events_wp.png"), dpi=110)
print("wrote", args.out)
