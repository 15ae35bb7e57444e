#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
"""Pressure against filling factor of the RBD cake compressions of in.compress_rbd, against
  uni:  the static compression fit of Guettler et al. 2009 / Geretshauser et al. 2010 (RBD SiO2 cakes),
        Sigma(phi) = p_m [(phi2 - phi1)/(phi2 - phi) - 1]^(Delta ln 10), p_m = 13 kPa, Delta = 0.58,
        phi1 = 0.12, phi2 = 0.58;
  omni, periodic: the compressive strength of Tatsuuma et al. 2023, P = (E_roll/r0^3) (1/phi - 1/phi_max)^(-3),
        phi_max = 0.74, with E_roll of the run (compute dust/scales column 24) and r0 of the run
        (periodic: the uni sample squeezed isotropically, x and y by the shrinking periodic box, z by the lid:
        no side walls, as in the periodic boxes of Tatsuuma et al.).
Inertia: p_floor/p_wall of uni (1 when quasi-static: the floor carries what the lid pushes) and the wall speed
against the sticking velocity v_stick (compute dust/scales column 10) and v_roll = sqrt(2 E_roll/m) (the speed
whose kinetic energy rolls one monomer a quarter turn over another).
Writes compression.csv (every sample), compression.png and, with --rows, the checked numbers as rows
(experiment,quantity,measured,reference,tolerance,source,pass).

  python3 plot.py OUTDIR --modes "uni omni periodic" --speeds "0.1 0.5 2" [--png DIR] [--rows rows.csv]
"""
import csv
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import dustagg_examples as dx  # noqa: E402

guettler = dx.guettler                              # Guettler et al. 2009 / Geretshauser et al. 2010
PHI_MAX = 0.74                                      # Tatsuuma et al. 2023
FACTOR = 3.0    # tolerance on a pressure: a factor 3 either way (one small cake, one seed; the lab fit scatters)
PHI_CHECK = (0.25, 0.30)


def tatsuuma(phi, eroll, r0):
    return eroll / r0 ** 3 * (1.0 / phi - 1.0 / PHI_MAX) ** -3


def read_dat(path):
    rows = []
    for w in dx.data_lines(path):
        step, t, phi, p, nc, er, es, et = w[:8]
        pf, pl = (float(w[8]), float(w[9])) if len(w) >= 10 else (float("nan"), float("nan"))
        rows.append(dict(step=int(step), time=float(t), phi=float(phi), p=float(p), contacts=int(float(nc)),
                         E_roll=float(er), E_slide=float(es), E_twist=float(et), p_floor=pf, p_lateral=pl))
    return rows


def p_at(rows, phi, half=0.01, key="p"):
    """mean of column KEY (default: the pressure) of the samples within phi +- half (the curve is noisy at the
    default size)"""
    s = [r[key] for r in rows if abs(r["phi"] - phi) <= half]
    return sum(s) / len(s) if s else float("nan")


def main():
    ap = dx.plot_args(__doc__, "folder of compression.png (default: OUTDIR)")
    ap.add_argument("--modes", default="uni omni periodic")
    ap.add_argument("--speeds", default="0.1 0.5 2")
    ap.add_argument("--diag", default="none", help="SPEED:WALLSLIDE of the omni diagnostic run, or none")
    a = ap.parse_args()
    modes, speeds = a.modes.split(), a.speeds.split()
    data, info = {}, {}
    for m in modes:
        for v in speeds:
            name = f"{m}_v{v}"
            data[(m, v)] = read_dat(os.path.join(a.out, name + ".dat"))
            info[(m, v)] = dx.results(os.path.join(a.out, f"log.{name}.lammps"))
    diag = None
    if a.diag != "none" and "omni" in modes:
        dv, dws = a.diag.split(":")
        dname = f"omni_v{dv}_ws{dws}"
        if os.path.exists(os.path.join(a.out, dname + ".dat")):
            diag = (dv, dws, read_dat(os.path.join(a.out, dname + ".dat")))
    with open(os.path.join(a.out, "compression.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["mode", "vwall", "step", "time", "phi", "p_wall", "wall_contacts", "E_roll_diss", "E_slide_diss",
                    "E_twist_diss", "p_floor", "p_lateral"])
        for (m, v), rows in data.items():
            for r in rows:
                w.writerow([m, v, r["step"], r["time"], r["phi"], r["p"], r["contacts"], r["E_roll"], r["E_slide"],
                            r["E_twist"], r["p_floor"], r["p_lateral"]])

    plt = dx.pyplot()
    fig, axs = plt.subplots(1, len(modes), figsize=(6.0 * len(modes), 4.6), squeeze=False)
    for ax, m in zip(axs[0], modes):
        i0 = info[(m, speeds[0])]
        eroll, r0 = float(i0["Eroll"]), float(i0["r0"])
        for v in speeds:
            d = [r for r in data[(m, v)] if r["p"] > 0]
            ax.semilogy([r["phi"] for r in d], [r["p"] for r in d], ".-", ms=2, lw=0.7, label=f"DUSTAGG, wall {v} m/s")
        phis = [0.10 + 0.002 * k for k in range(240)]
        if m == "omni" and diag:
            d = [r for r in diag[2] if r["p"] > 0]
            ax.semilogy([r["phi"] for r in d], [r["p"] for r in d], "-", color="0.5", lw=0.8,
                        label=f"wall {diag[0]} m/s, wall sliding stiffness x {diag[1]} (diagnostic)")
        ax.semilogy([p for p in phis if p < 0.57], [guettler(p) for p in phis if p < 0.57], "k--",
                    label="Guettler 2009 / Geretshauser 2010 fit (uni, static)")
        ax.semilogy(phis, [tatsuuma(p, eroll, r0) for p in phis], "k:",
                    label="Tatsuuma 2023, (E_roll/r0^3)(1/phi - 1/0.74)^-3")
        ax.set_xlabel("filling factor phi (between the walls)")
        ax.set_ylabel("pressure on the moving wall(s) [Pa]" if m != "periodic" else
                      "mean pressure (p_xx + p_yy + p_lid)/3 [Pa]")
        n = i0.get("N", "?")
        title = {"uni": "unidirectional", "omni": "omnidirectional (6 walls)",
                 "periodic": "isotropic, periodic in x, y (no side walls)"}.get(m, m)
        ax.set_title(f"{title}, RBD cake of {n} SiO2 monomers (r0 = {r0 * 1e6:.2g} um)", fontsize=9)
        ax.set_xlim(0.1, 0.5)
        ax.set_ylim(1e1, 1e7)
        ax.legend(fontsize=7, loc="upper left")
    dx.save_png(fig, a.png or a.out, "compression.png", f" and {os.path.join(a.out, 'compression.csv')}")

    if not a.rows:
        return
    rows = []

    def row(q, meas, ref, tol, src, ok):
        rows.append(["compression", q, meas, ref, tol, src, ok])

    i0 = info[(modes[0], speeds[0])]
    phi0 = float(i0["phi0"])
    row("bulk filling factor of the RBD cake (uni sample)", f"{phi0:.3f}", "0.15", "+-0.03",
        "Blum & Schraepler 2004 (RBD of monodisperse SiO2 spheres); the sample is the cake above its lowest "
        "20 r0 (the floor densifies the first 10 diameters of an RBD cake: phi 0.17-0.21 against 0.155-0.162 above)",
        "PASS" if abs(phi0 - 0.15) <= 0.03 else "FAIL")
    vslow, vfast = min(speeds, key=float), max(speeds, key=float)
    # the inertia of the compression: the wall speeds against the contact scales of compute dust/scales
    if "vstick" in i0 and "mass" in i0:
        vstick, mono = float(i0["vstick"]), float(i0["mass"])
        vroll = math.sqrt(2.0 * float(i0["Eroll"]) / mono)
        row("wall speeds over the sticking velocity v_stick (compute dust/scales column 10)",
            " ".join(f"{float(v) / vstick:.3g}" for v in speeds), "< 1 for a wall that monomers stick to", "-",
            f"v_stick = {vstick:.3g} m/s (two monomers; a monomer on a wall has about the same): a monomer "
            "met faster than v_stick bounces", "INFO")
        row("wall speeds over v_roll = sqrt(2 E_roll/m) (E_roll: column 24)",
            " ".join(f"{float(v) / vroll:.3g}" for v in speeds), "<< 1 for rolling to follow the wall", "-",
            f"v_roll = {vroll:.3g} m/s: the speed whose kinetic energy rolls a monomer a quarter turn "
            "(Wada et al. 2007 E_roll)", "INFO")
    for m in modes:
        eroll, r0 = float(info[(m, vslow)]["Eroll"]), float(info[(m, vslow)]["r0"])
        for phi in PHI_CHECK:
            p = p_at(data[(m, vslow)], phi)
            if m == "uni":
                ref, src = guettler(phi), "Guettler et al. 2009 / Geretshauser et al. 2010 fit"
            else:
                ref, src = tatsuuma(phi, eroll, r0), "Tatsuuma et al. 2023 (E_roll from compute dust/scales)"
            if m == "omni":
                src += ("; 6 walls: about a third of the monomers of this 10-diameter cube touch a wall, and the "
                        "side walls' friction carries most of the load (the diagnostic row with the wall sliding "
                        "stiffness x 0.01; the periodic rows: the same comparison without side walls)")
            if m == "periodic":
                src += "; no side walls: x and y squeezed by the shrinking periodic box, as in Tatsuuma et al."
            ok = (p > 0 and ref / FACTOR <= p <= ref * FACTOR)
            row(f"{m} pressure at phi={phi} (wall {vslow} m/s) [Pa]", f"{p:.4g}", f"{ref:.4g}", f"factor {FACTOR:g}",
                src, "PASS" if ok else "FAIL")
            other = tatsuuma(phi, eroll, r0) if m == "uni" else guettler(phi)
            row(f"{m} pressure at phi={phi} (wall {vslow} m/s) against the other law [Pa]", f"{p:.4g}",
                f"{other:.4g}", "-", "Tatsuuma et al. 2023" if m == "uni" else "Guettler et al. 2009 fit", "INFO")
        def floor_ratio(v, phi):
            """p_floor over the pressure on the lid (uni, periodic: the lid alone, 3 p - 2 p_lateral) or over the
            moving walls' mean (omni) at phi"""
            d = data[(m, v)]
            lid = p_at(d, phi) if m != "periodic" else 3.0 * p_at(d, phi) - 2.0 * p_at(d, phi, key="p_lateral")
            pfl = p_at(d, phi, key="p_floor")
            return pfl / lid if lid > 0 else float("nan")
        ps, pf = p_at(data[(m, vslow)], 0.30), p_at(data[(m, vfast)], 0.30)
        ratio = pf / ps if ps > 0 else float("nan")
        mids = [v for v in speeds if v not in (vslow, vfast)]
        src = "Seizinger et al. 2012 (the curve depends on the compression speed)"
        if ratio <= 1.0 and m != "omni":
            # why, from this run's own numbers: is the fast run quasi-static (floor = lid), and how far apart are
            # the slower runs?
            src += (f"; the {vfast} m/s run is not quasi-static: p_floor/p_lid = {floor_ratio(vfast, 0.25):.2f} at "
                    f"phi = 0.25 and {floor_ratio(vfast, 0.30):.2f} at 0.3 (the load has not yet crossed the sample: "
                    f"the lid presses the layer it has compacted, less than the static strength at the mean phi; "
                    f"past phi ~ 0.35 it presses more: the 0.42 row)")
            if mids:
                vm = mids[0]
                pm = p_at(data[(m, vm)], 0.30)
                src += (f"; the slower runs: p_floor/p_lid {floor_ratio(vslow, 0.30):.2f} at "
                        f"{vslow} m/s, {floor_ratio(vm, 0.30):.2f} at {vm} m/s, and p(0.3) at {vm} over {vslow} m/s "
                        f"= {pm / ps if ps > 0 else float('nan'):.2f}")
        elif ratio <= 1.0:
            src += (f"; the floor carries {floor_ratio(vslow, 0.30):.2f} of the moving walls' mean pressure at "
                    f"{vslow} m/s and {floor_ratio(vfast, 0.30):.2f} at {vfast} m/s (phi = 0.3): friction on the "
                    f"side walls (the diagnostic rows), not the speed, sets the omni curve at this size")
        row(f"{m} p(phi=0.3) wall {vfast} m/s over wall {vslow} m/s", f"{ratio:.3g}", "> 1", "> 1",
            src, "PASS" if ratio > 1.0 else "FAIL")
        for v in speeds:
            d = data[(m, v)]
            nc = [r["contacts"] for r in d if 0.2 <= r["phi"] <= 0.3]
            row(f"{m} mean contacts of the {'lid' if m != 'omni' else 'six walls'} at phi = 0.2-0.3 (wall {v} m/s)",
                f"{sum(nc) / len(nc):.1f}" if nc else "nan", "-", "-", "run (fewer: the wall outruns the sample)",
                "INFO")
            # the slowest uni run is the one compared with the static laboratory fit: it must be quasi-static,
            # p_floor = p_wall within 0.1 (the +-0.01 phi window averages ~10 noisy samples of each)
            q = floor_ratio(v, 0.30)
            checked = m == "uni" and v == vslow
            row(f"{m} p_floor/p_{'wall' if m == 'omni' else 'lid'} at phi = 0.3 (wall {v} m/s)", f"{q:.3g}",
                "1 (quasi-static)" if m != "omni" else "1 without side-wall friction",
                "+-0.1" if checked else "-", "force balance of the sample: the difference is the momentum the "
                "walls give the sample per unit time (inertia)" + ("; the run compared with the static fit"
                                                                   if checked else ""),
                ("PASS" if abs(q - 1.0) <= 0.1 else "FAIL") if checked else "INFO")
        ps, pf = p_at(data[(m, vslow)], 0.42), p_at(data[(m, vfast)], 0.42)
        row(f"{m} p(phi=0.42) wall {vfast} m/s over wall {vslow} m/s (the dense end, where the curves part)",
            f"{pf / ps if ps > 0 else float('nan'):.3g}", "> 1", "-", "Seizinger et al. 2012", "INFO")
        for v in speeds:
            row(f"{m} final filling factor (wall {v} m/s; the run stops at phiend)",
                f"{float(info[(m, v)].get('final_phi', 'nan')):.3f}", "-", "-", "run", "INFO")
    if diag:
        for phi in PHI_CHECK:
            p = p_at(diag[2], phi)
            eroll, r0 = float(info[("omni", vslow)]["Eroll"]), float(info[("omni", vslow)]["r0"])
            row(f"omni pressure at phi={phi}, wall {diag[0]} m/s, monomer-wall sliding stiffness x {diag[1]} [Pa]",
                f"{p:.4g}", f"{tatsuuma(phi, eroll, r0):.4g}", "-",
                "Tatsuuma et al. 2023 (diagnostic: the friction of the side walls)", "INFO")
    dx.write_rows(a.rows, rows)


if __name__ == "__main__":
    main()
