#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
"""Tensile and shear strength of the glued RBD cakes of in.strength_rbd: stress on the top layer against its
displacement, and the strength (largest stress after a running mean over 5 output intervals, leaving out the
start transient of the first 2 % of the plate's travel) against the
filling factor, compared with
  Tatsuuma et al. 2019: Y = 6e5 Pa (r0/0.1 um)^-1 (gamma/100 mJ m^-2) phi^1.8 (periodic stretching, Wada ice);
  Blum et al. 2006: 200-1100 Pa measured on RBD cakes of SiO2 spheres of 0.75 um radius; the measured ice
    strength is carried to that monomer with the r0^-1 gamma scaling of the same formula (gamma_SiO2 = 20 mJ m^-2,
    the value of Seizinger's SiO2 set).
gamma is read from the material file of the run (the value in dustagg.materials), r0 from the run's log.
Writes strength.csv (one row per case), strength_series.csv (every sample), strength.png and, with --rows, the checked numbers as rows
(experiment,quantity,measured,reference,tolerance,source,pass).

  python3 plot.py OUTDIR --cases "tensile:0 tensile:0.3 shear:0" [--png DIR] [--rows rows.csv]
"""
import csv
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import dustagg_examples as dx  # noqa: E402

FACTOR = 3.0    # tolerance on a strength: a factor 3 either way (one small cake, one seed, plates not periodic)
R_BLUM, GAMMA_SIO2 = 0.75e-6, 0.020
START_SKIP = 0.02    # displacement / height of the start transient left out of the strength


def gamma_of(material):
    path = os.path.join(os.environ.get("LAMMPS_POTENTIALS", os.path.join(os.path.dirname(__file__), "..", "..",
                                                                         "potentials")), "dustagg.materials")
    cur = None
    for line in open(path):
        w = line.split()
        if len(w) >= 2 and w[0] == "material":
            cur = w[1]
        elif cur == material and len(w) >= 2 and w[0] == "gamma":
            return float(w[1])
    raise SystemExit(f"plot.py: no gamma of {material} in {path}")


def tatsuuma(phi, r0, gamma):
    return 6.0e5 * (r0 / 1.0e-7) ** -1 * (gamma / 0.1) * phi ** 1.8


def read_dat(path):
    rows = []
    for w in dx.data_lines(path):
        step, t, d, sig, tau, e = w
        rows.append(dict(step=int(step), time=float(t), disp=float(d), sigma=float(sig), tau=float(tau), E=float(e)))
    return rows


def smooth(y, k=5):
    return [sum(y[max(0, i - k // 2):i + k // 2 + 1]) / len(y[max(0, i - k // 2):i + k // 2 + 1]) for i in range(len(y))]


def main():
    ap = dx.plot_args(__doc__)
    ap.add_argument("--cases", default="tensile:0 tensile:0.3 shear:0")
    a = ap.parse_args()
    cases = []
    for c in a.cases.split():
        test, phi = c.split(":")
        name = f"{test}_phi{phi}"
        info = dx.results(os.path.join(a.out, f"log.{name}.lammps"))
        rows = read_dat(os.path.join(a.out, name + ".dat"))
        key = "sigma" if test == "tensile" else "tau"
        s = smooth([r[key] for r in rows])
        # the strength: the largest running mean after the start transient (the plate starts at full speed, and
        # the stress wave of that jerk, up to twice the plateau, passes in the first 2 % of the travel)
        late = [i for i in range(len(rows)) if rows[i]["disp"] >= START_SKIP]
        s_late = smooth([rows[i][key] for i in late])
        j = max(range(len(late)), key=lambda i: s_late[i])
        k = late[j]
        s_peak = s_late[j]
        cases.append(dict(name=name, test=test, phi=float(info["phi"]), r0=float(info["r0"]), material=info["material"],
                          N=int(info["N"]), rows=rows, s=s, strength=s_peak, at=rows[k]["disp"]))
    with open(os.path.join(a.out, "strength.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["case", "test", "phi", "N", "strength_Pa", "displacement_at_peak_over_H0"])
        for c in cases:
            w.writerow([c["name"], c["test"], f"{c['phi']:.5f}", c["N"], f"{c['strength']:.5g}", f"{c['at']:.4f}"])
    with open(os.path.join(a.out, "strength_series.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["case", "step", "time", "displacement_over_H0", "sigma_tensile_Pa", "tau_shear_Pa", "E_total_J"])
        for c in cases:
            for r in c["rows"]:
                w.writerow([c["name"], r["step"], r["time"], r["disp"], r["sigma"], r["tau"], r["E"]])
    gamma = gamma_of(cases[0]["material"])
    r0 = cases[0]["r0"]

    plt = dx.pyplot()
    fig, ax = plt.subplots(1, 2, figsize=(12, 4.6))
    for c in cases:
        ax[0].plot([r["disp"] for r in c["rows"]], c["s"], "-", lw=1,
                   label=f"{c['test']}, phi = {c['phi']:.3f} (N = {c['N']})")
    ax[0].axhline(0, color="0.6", lw=0.5)
    ax[0].axvspan(0, START_SKIP, color="0.9", label="start transient (not in the strength)")
    ax[0].set_xlabel("displacement of the top plate / sample height")
    ax[0].set_ylabel("stress on the glued top layer [Pa] (running mean of 5)")
    ax[0].legend(fontsize=8)
    phis = [0.05 + 0.005 * k for k in range(90)]
    ax[1].loglog(phis, [tatsuuma(p, r0, gamma) for p in phis], "k--", label="Tatsuuma et al. 2019 fit")
    for test, mk in (("tensile", "o"), ("shear", "s")):
        sel = [c for c in cases if c["test"] == test]
        if sel:
            ax[1].loglog([c["phi"] for c in sel], [c["strength"] for c in sel], mk, label=f"DUSTAGG {test} strength")
    ax[1].set_xlabel("filling factor phi")
    ax[1].set_ylabel("strength [Pa]")
    ax[1].set_title(f"{cases[0]['material']}, r0 = {r0 * 1e6:.2g} um; Blum et al. 2006 (SiO2 0.75 um): 200-1100 Pa",
                    fontsize=9)
    ax[1].legend(fontsize=8)
    dx.save_png(fig, a.png or a.out, "strength.png", f" and {os.path.join(a.out, 'strength.csv')}")
    if not a.rows:
        return
    rows = []
    for c in cases:
        ref = tatsuuma(c["phi"], c["r0"], gamma)
        if c["test"] == "tensile":
            ok = ref / FACTOR <= c["strength"] <= ref * FACTOR
            rows.append(["strength", f"tensile strength at phi={c['phi']:.3f} [Pa]", f"{c['strength']:.4g}",
                         f"{ref:.4g}", f"factor {FACTOR:g}", "Tatsuuma et al. 2019 fit", "PASS" if ok else "FAIL"])
            scaled = c["strength"] * (R_BLUM / c["r0"]) ** -1 * (GAMMA_SIO2 / gamma)
            rows.append(["strength", f"tensile strength at phi={c['phi']:.3f} carried to SiO2 r0=0.75 um, "
                         "gamma=20 mJ/m2 by Y ~ gamma/r0 [Pa]", f"{scaled:.4g}", "200-1100", "-",
                         "Blum et al. 2006 (lab RBD cakes)", "INFO"])
        else:
            rows.append(["strength", f"shear strength at phi={c['phi']:.3f} [Pa]", f"{c['strength']:.4g}",
                         f"{ref:.4g} (tensile fit)", "-",
                         "Seizinger et al. 2013 give no closed form; Tatsuuma et al. 2019 tensile fit for scale",
                         "INFO"])
    ten = sorted([c for c in cases if c["test"] == "tensile"], key=lambda c: c["phi"])
    if len(ten) >= 2 and ten[0]["strength"] > 0 and ten[-1]["strength"] > 0:
        slope = math.log(ten[-1]["strength"] / ten[0]["strength"]) / math.log(ten[-1]["phi"] / ten[0]["phi"])
        rows.append(["strength", "exponent of tensile strength against phi (two cakes)", f"{slope:.3g}", "1.8", "-",
                     "Tatsuuma et al. 2019", "INFO"])
        rows.append(["strength", "tensile strength grows with phi", "yes" if slope > 0 else "no", "yes", "-",
                     "Tatsuuma et al. 2019; Seizinger et al. 2013", "PASS" if slope > 0 else "FAIL"])
    dx.write_rows(a.rows, rows)


if __name__ == "__main__":
    main()
