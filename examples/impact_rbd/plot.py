#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
"""Penetration of a large sphere into an RBD dust cake (in.impact_rbd): depth against time for each impact
speed, and the largest depth against the speed, with
  the constant-strength energy balance: a sphere of mass m and radius R_s that meets a constant resisting
  pressure Y over its cross-section pi a^2 = 2 pi R_s D (D << R_s) stops at D = v sqrt(m/(2 pi R_s Y)), so
  D grows linearly with v, and the effective strength Y_eff = m v^2/(2 pi R_s D^2) of each run is the
  constant pressure that would stop it there; Y_eff is compared with the Guettler et al. 2009 / Geretshauser
  et al. 2010 static compression fit at the cake's filling factor.
Writes impact.csv (every sample), impact_summary.csv, impact.png and, with --rows, the checked numbers.

  python3 plot.py OUTDIR --speeds "0.5 1 2" [--png DIR] [--rows rows.csv]
"""
import csv
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import dustagg_examples as dx  # noqa: E402


def read_dat(path):
    rows = []
    for w in dx.data_lines(path):
        t, z, vz, d, fz, eks, ek, e = map(float, w)
        rows.append(dict(time=t, z=z, vz=vz, depth=d, fz=fz, Ek_sphere=eks, Ek=ek, E=e))
    return rows


def main():
    ap = dx.plot_args(__doc__)
    ap.add_argument("--speeds", default="0.25 0.5 1")
    a = ap.parse_args()
    speeds = a.speeds.split()
    runs = []
    for v in speeds:
        name = f"v{v}"
        info = dx.results(os.path.join(a.out, f"log.{name}.lammps"))
        rows = read_dat(os.path.join(a.out, name + ".dat"))
        dmax = max(r["depth"] for r in rows)
        m, Rs = float(info["msphere"]), float(info["Rs"])
        yeff = m * float(v) ** 2 / (2.0 * math.pi * Rs * dmax ** 2) if dmax > 0 else float("nan")
        runs.append(dict(v=float(v), name=name, rows=rows, dmax=dmax, Rs=Rs, m=m, yeff=yeff,
                         phi0=float(info["phi0"]), N=int(info["N"]), stopped=info.get("stopped", "0") == "1",
                         vend=float(info.get("vz", "nan"))))
    with open(os.path.join(a.out, "impact.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["vimp", "time", "z_sphere", "vz_sphere", "depth", "Fz_on_sphere", "Ekin_sphere", "Ekin_total",
                    "E_total"])
        for r in runs:
            for s in r["rows"]:
                w.writerow([r["v"], s["time"], s["z"], s["vz"], s["depth"], s["fz"], s["Ek_sphere"], s["Ek"], s["E"]])
    with open(os.path.join(a.out, "impact_summary.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["vimp", "max_depth_m", "max_depth_over_Rs", "Y_eff_Pa", "stopped", "phi0", "N"])
        for r in runs:
            w.writerow([r["v"], f"{r['dmax']:.5e}", f"{r['dmax'] / r['Rs']:.4f}", f"{r['yeff']:.4g}",
                        int(r["stopped"]), r["phi0"], r["N"]])

    plt = dx.pyplot()
    fig, ax = plt.subplots(1, 2, figsize=(12, 4.6))
    for r in runs:
        ax[0].plot([s["time"] * 1e6 for s in r["rows"]], [s["depth"] / r["Rs"] for s in r["rows"]], "-", lw=1,
                   label=f"v = {r['v']:g} m/s")
    ax[0].axhline(0, color="0.6", lw=0.5)
    ax[0].set_xlabel("time [us]")
    ax[0].set_ylabel("penetration depth / sphere radius")
    ax[0].set_title(f"sphere R_s = {runs[0]['Rs'] * 1e6:.2g} um into an RBD cake of {runs[0]['N']} SiO2 monomers "
                    f"(phi = {runs[0]['phi0']:.2f})", fontsize=9)
    ax[0].legend(fontsize=8)
    vs = [r["v"] for r in runs]
    ax[1].loglog(vs, [r["dmax"] / r["Rs"] for r in runs], "o-", label="DUSTAGG, largest depth")
    # D ∝ v through the slowest run: the constant-strength energy balance
    r0 = runs[0]
    ax[1].loglog(vs, [r0["dmax"] / r0["Rs"] * v / r0["v"] for v in vs], "k--", label="D ∝ v (constant strength)")
    ax[1].set_xlabel("impact speed [m/s]")
    ax[1].set_ylabel("largest depth / sphere radius")
    ax[1].legend(fontsize=8)
    dx.save_png(fig, a.png or a.out, "impact.png", ", impact.csv and impact_summary.csv")
    if not a.rows:
        return
    rows = []
    for r in runs:
        rows.append(["impact", f"largest penetration depth at {r['v']:g} m/s [R_s]", f"{r['dmax'] / r['Rs']:.4g}", "-",
                     "-", "run" + ("" if r["stopped"] else " (sphere had not come to rest at tmax)"), "INFO"])
        ref = dx.guettler(r["phi0"])
        rows.append(["impact", f"effective strength m v^2/(2 pi R_s D^2) at {r['v']:g} m/s [Pa]", f"{r['yeff']:.4g}",
                     f"{ref:.4g}", "-", f"Guettler et al. 2009 static fit at phi0={r['phi0']:.3f}", "INFO"])
    inc = all(b["dmax"] > a_["dmax"] for a_, b in zip(runs, runs[1:]))
    rows.append(["impact", "largest depth grows with the impact speed", "yes" if inc else "no", "yes", "-",
                 "energy balance (any target of finite strength)", "PASS" if inc else "FAIL"])
    if len(runs) >= 2 and runs[0]["dmax"] > 0:
        slope = math.log(runs[-1]["dmax"] / runs[0]["dmax"]) / math.log(runs[-1]["v"] / runs[0]["v"])
        rows.append(["impact", "exponent of largest depth against speed", f"{slope:.3g}", "1", "-",
                     "constant-strength energy balance (a strength growing with compaction gives less)", "INFO"])
    dx.write_rows(a.rows, rows)


if __name__ == "__main__":
    main()
