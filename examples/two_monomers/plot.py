#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
"""Plot and tabulate the two-monomer collision runs of in.two_monomers.

Usage: plot.py [--outcome outcome.txt] [--png energy.png] [--csv energy.csv] [--summary outcomes.csv] TS_FILE...

Each TS_FILE is a time series written by in.two_monomers (fix print): a '# two_monomers ...' header with the run
parameters, a column title line and rows of
    step time sep vrel ncontact E_kin U_N E_break E_create E_damp E_total      (SI units)
One panel per run shows, in units of E_hyst = 0.935503 F_c delta_c against t/T_n: the kinetic energy, the normal
elastic energy U_N, the booked energy (breaking + creation) and the total.  The time series of all runs go to one
CSV; if --outcome is given, the OUTCOME lines are parsed into a summary CSV as well.
"""
import argparse
import csv
import math
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import dustagg_examples as dx  # noqa: E402

plt = dx.pyplot()

COLUMNS = ["step", "time", "sep", "vrel", "ncontact", "E_kin", "U_N", "E_break", "E_create", "E_damp", "E_total"]


def read_series(path):
    return dx.read_series(path, "two_monomers", COLUMNS, "a two_monomers")


def read_outcomes(path):
    """OUTCOME lines of in.two_monomers -> list of dicts keyed by vfactor."""
    out = {}
    num = r"([-+0-9.eE]+)"
    with open(path) as f:
        for line in f:
            if "OUTCOME:" not in line:
                continue
            vf = re.search(r"vfactor = " + num, line)
            if not vf:
                continue
            e = re.search(r"restitution e = " + num, line)
            ea = re.search(r"analytic: separated, e = " + num, line)
            cl = re.search(r"closure error = " + num, line)
            out[float(vf.group(1))] = {
                "vfactor": float(vf.group(1)),
                "outcome": "stuck" if "OUTCOME: stuck" in line else "separated",
                "e_measured": float(e.group(1)) if e else "",
                "e_analytic": float(ea.group(1)) if ea else "",
                "closure_error_Ehyst": float(cl.group(1)) if cl else "",
            }
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("series", nargs="+", help="time-series files written by in.two_monomers")
    ap.add_argument("--outcome", help="outcome.txt with the OUTCOME lines (for the summary CSV and panel titles)")
    ap.add_argument("--png", default="energy.png")
    ap.add_argument("--csv", default="energy.csv", help="time series of all runs")
    ap.add_argument("--summary", default="outcomes.csv", help="one row per run (needs --outcome)")
    args = ap.parse_args()

    runs = sorted((read_series(p) for p in args.series), key=lambda r: r[0]["vfactor"])
    outcomes = read_outcomes(args.outcome) if args.outcome else {}

    fig, axes = plt.subplots(len(runs), 1, figsize=(8, 2.8 * len(runs) + 0.8), squeeze=False)
    for ax, (meta, s) in zip(axes[:, 0], runs):
        eh, tn = meta["Ehyst"], meta["Tn"]
        t = [x / tn for x in s["time"]]
        ax.plot(t, [x / eh for x in s["E_kin"]], label="kinetic")
        ax.plot(t, [x / eh for x in s["U_N"]], label="normal elastic $U_N$")
        ax.plot(t, [(a + b) / eh for a, b in zip(s["E_break"], s["E_create"])], label="booked (break + create)")
        if any(x != 0.0 for x in s["E_damp"]):
            ax.plot(t, [x / eh for x in s["E_damp"]], label="damping")
        ax.plot(t, [x / eh for x in s["E_total"]], "k--", lw=1.5, label="total")
        vf = meta["vfactor"]
        title = f"$v = {vf:g}\\,v_s$ ($v_s$ = {meta['vs']:.3f} m/s)"
        oc = outcomes.get(vf)
        if oc:
            if oc["outcome"] == "stuck":
                title += ": stuck"
            else:
                title += f": separated, e = {oc['e_measured']:.4f}"
            if oc["e_analytic"] != "":
                title += f" (analytic {oc['e_analytic']:.4f})"
        elif vf > 1.0:
            title += f" (analytic e = {math.sqrt(1.0 - 1.0 / vf ** 2):.4f})"
        ax.set_title(title, fontsize=10)
        # a run that separated: zoom on the collision (up to 1.5 T_n after the contact broke)
        touching = [x for x, n in zip(t, s["ncontact"]) if n > 0.5]
        if touching and s["ncontact"][-1] < 0.5:
            ax.set_xlim(0.0, min(t[-1], touching[-1] + 1.5))
        ax.set_xlabel("$t / T_n$" + (f"   ($T_n$ = {tn:.4g} s)" if ax is axes[0, 0] else ""))
        ax.set_ylabel("energy / $E_{hyst}$")
        ax.axhline(0.0, color="0.7", lw=0.5)
        ax.grid(alpha=0.3)
    handles, labels = axes[0, 0].get_legend_handles_labels()
    fig.suptitle("DUSTAGG two ice monomers (Wada 2007, r = 0.1 µm), head-on, damping off", fontsize=11)
    fig.legend(handles, labels, loc="upper center", bbox_to_anchor=(0.5, 0.965), ncol=len(labels), fontsize=8,
               frameon=False)
    fig.tight_layout(rect=(0, 0, 1, 0.94))
    fig.savefig(args.png, dpi=120)

    with open(args.csv, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["vfactor", "step", "time_s", "t_over_Tn", "sep_m", "vrel_m_per_s", "ncontact", "E_kin_J",
                    "U_N_J", "E_break_J", "E_create_J", "E_damp_J", "E_total_J"])
        for meta, s in runs:
            for k in range(len(s["step"])):
                w.writerow([meta["vfactor"], int(s["step"][k]), s["time"][k], s["time"][k] / meta["Tn"]] +
                           [s[c][k] for c in COLUMNS[2:]])
    written = [args.png, args.csv]
    if outcomes:
        with open(args.summary, "w", newline="") as f:
            cols = ["vfactor", "outcome", "e_measured", "e_analytic", "closure_error_Ehyst"]
            w = csv.DictWriter(f, fieldnames=cols)
            w.writeheader()
            for vf in sorted(outcomes):
                w.writerow(outcomes[vf])
        written.append(args.summary)
    print("plot.py: wrote " + ", ".join(written))


if __name__ == "__main__":
    main()
