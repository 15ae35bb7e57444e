#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
"""Plot and tabulate the runs of in.cluster.

Usage: plot.py [--png cluster.png] [--csv cluster.csv] LABEL=TS_FILE...

Each TS_FILE is a time series written by in.cluster (fix print): a '# cluster_at_rest ...' header with the run
parameters, a column title line and rows of
    step time ncontact max_displacement E_kin U_N E_break E_create E_damp E_total      (SI units)
Per run, the upper panel shows the first ZOOM normal periods of the energy components in units of the
binding energy per contact E_bond = |sum U_N(0)|/N_c against t/T_n: kinetic, U_N - U_N(0), booked (break + create)
- booked(0) and total - total(0).  The lower panel shows the relative energy error
(E_total - E_total(0))/|sum U_N(0)| on a log scale as a running envelope: in windows of WINDOW normal periods, the
largest |error| (the band's top: the O(dt^2) oscillation of the energy within a period) and |window mean| (a secular
drift shows as a rising mean; round-off as a flat floor), with the number of contacts on the right axis.
All time series go to one CSV.
"""
import argparse
import csv
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import dustagg_examples as dx  # noqa: E402

plt = dx.pyplot()

COLUMNS = ["step", "time", "ncontact", "max_displacement", "E_kin", "U_N", "E_break", "E_create", "E_damp",
           "E_total"]


def read_series(path):
    return dx.read_series(path, "cluster_at_rest", COLUMNS, "an in.cluster")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("series", nargs="+", help="LABEL=FILE (or FILE) for each time series written by in.cluster")
    ap.add_argument("--png", default="cluster.png")
    ap.add_argument("--csv", default="cluster.csv")
    ap.add_argument("--zoom", type=float, default=20.0, help="normal periods shown in the upper panels")
    ap.add_argument("--window", type=float, default=10.0, help="normal periods per window of the error envelope")
    args = ap.parse_args()

    runs = []
    for item in args.series:
        label, _, path = item.rpartition("=")
        runs.append((label or path, *read_series(path)))

    fig, axes = plt.subplots(2, len(runs), figsize=(6.0 * len(runs), 6.5), squeeze=False)
    for col, (label, meta, s) in enumerate(runs):
        eb, tn, un0 = meta["Ebond"], meta["Tn"], meta["UN0"]
        t = [x / tn for x in s["time"]]
        book = [a + b for a, b in zip(s["E_break"], s["E_create"])]
        ax = axes[0, col]
        ax.plot(t, [x / eb for x in s["E_kin"]], label="kinetic")
        ax.plot(t, [(x - s["U_N"][0]) / eb for x in s["U_N"]], label="$U_N - U_N(0)$")
        ax.plot(t, [(x - book[0]) / eb for x in book], label="booked (break + create) $-$ initial")
        ax.plot(t, [(x - s["E_total"][0]) / eb for x in s["E_total"]], "k--", lw=1.2, label="total $-$ initial")
        ax.set_title(f"{label}: {int(meta['natoms'])} monomers, {int(meta['ncontact0'])} contacts at start",
                     fontsize=10)
        ax.set_ylabel("energy / $E_{bond}$")
        ax.set_xlabel("$t / T_n$ (first %g periods)" % min(args.zoom, t[-1]))
        ax.set_xlim(0.0, min(args.zoom, t[-1]))
        ax.grid(alpha=0.3)
        if col == 0:
            fig.legend(*ax.get_legend_handles_labels(), loc="upper center", bbox_to_anchor=(0.5, 0.955),
                       ncol=4, fontsize=8, frameon=False)

        ax = axes[1, col]
        drift = [(x - meta["Etot0"]) / abs(un0) for x in s["E_total"]]
        # running envelope over windows of args.window normal periods: max |error| and |mean error|
        tw, emax, emean = [], [], []
        k0 = 0
        floor = 1e-17    # below double round-off of the total: plotted as the floor of the log axis
        while k0 < len(t):
            k1 = k0
            while k1 < len(t) and t[k1] < t[k0] + args.window:
                k1 += 1
            win = drift[k0:k1]
            if tw and t[k1 - 1] - t[k0] < 0.5 * args.window:
                break    # a short last window: left out
            tw.append(0.5 * (t[k0] + t[k1 - 1]))
            emax.append(max(max(abs(x) for x in win), floor))
            emean.append(max(abs(sum(win) / len(win)), floor))
            k0 = k1
        ax.semilogy(tw, emax, color="C3", lw=1.2, label=f"max |error| per {args.window:g} $T_n$")
        ax.semilogy(tw, emean, color="C3", lw=1.0, ls="--", label=f"|mean error| per {args.window:g} $T_n$")
        ax.set_ylabel("$|E - E_0| / |\\sum U_N(0)|$", color="C3")
        ax.set_xlabel("$t / T_n$" + f"   ($T_n$ = {tn:.4g} s, dt = {meta['dt']:.3g} s)")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=7, loc="lower right")
        ax2 = ax.twinx()
        ax2.plot(t, s["ncontact"], color="C0", lw=1.0, label="contacts")
        ax2.set_ylabel("contacts", color="C0")
        lo, hi = min(s["ncontact"]), max(s["ncontact"])
        ax2.set_ylim(lo - 0.1 * max(lo, 1) - 1, hi + 0.1 * max(hi, 1) + 1)
        half = len(emean) // 2
        ax.set_title(f"max |error| {max(abs(x) for x in drift):.2e}; |mean| first/second half "
                     f"{sum(emean[:half]) / max(half, 1):.1e} / {sum(emean[half:]) / max(len(emean) - half, 1):.1e}; "
                     f"contacts {int(s['ncontact'][0])} → {int(s['ncontact'][-1])}", fontsize=8)
    fig.suptitle("DUSTAGG: simple cubic ice cluster (Wada 2007, r = 0.1 µm) at JKR equilibrium, damping off",
                 fontsize=11)
    fig.tight_layout(rect=(0, 0, 1, 0.92))
    fig.savefig(args.png, dpi=110)

    with open(args.csv, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["run", "step", "time_s", "t_over_Tn", "ncontact", "max_displacement_m", "E_kin_J", "U_N_J",
                    "E_break_J", "E_create_J", "E_damp_J", "E_total_J", "relative_drift"])
        for label, meta, s in runs:
            for k in range(len(s["step"])):
                w.writerow([label, int(s["step"][k]), s["time"][k], s["time"][k] / meta["Tn"]] +
                           [s[c][k] for c in COLUMNS[2:]] +
                           [(s["E_total"][k] - meta["Etot0"]) / abs(meta["UN0"])])
    print(f"plot.py: wrote {args.png}, {args.csv}")


if __name__ == "__main__":
    main()
