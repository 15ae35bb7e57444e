#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
"""Collision map of dust aggregates (Wada et al. 2009, ApJ 702, 1490; Seizinger & Kley 2013, A&A 551, A65).

Runs in.collision_map over aggregate types x impact speeds x impact parameters, classifies each outcome with the
growth efficiency of examples/aggregate_collision/plot.py (classify(): sticking / bouncing / fragmentation), and
writes collision_map.csv, collision_map.png (plot.py) and summary.csv (the fragmentation velocity per type and
impact parameter against the Wada et al. 2009 silicate range scaled to the monomer by the sticking velocity of
compute dust/scales).

  LMP=/path/to/lmp python3 run.py [--out DIR] [--methods bpca,bam1,cpe] [--N 100] [--speeds "2 3 4.5 6.5 9.5"]
                                  [--b "0 0.5"] [--seeds "1 2 3"] [--jobs 2] [--np 1] [--full]

The plugin is found through LAMMPS_PLUGIN_PATH and the material file through LAMMPS_POTENTIALS (both set from
this checkout when unset and PLUGIN / the checkout's potentials/ exist). --full: publication-like sizes
(N = 2000 per aggregate, 9 speeds, 4 impact parameters, MPI with --np). Default: Wada quartz r = 0.1 um,
BPCA, BAM1 and CPE (extracted to the BAM1 filling factor), 100 monomers each, 5 speeds, b = 0 and 0.5.
--seeds: one aggregate pair (realisation) per seed and point; summary.csv then has one row per seed and a "mean"
row per type and impact parameter (mean, lowest and highest fragmentation velocity of the seeds).
"""
import csv
import math
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import dustagg_examples as dx  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
DECK = os.path.join(HERE, "in.collision_map")

# Wada et al. 2009 (ApJ 702, 1490): critical velocity for growth of silicate aggregates of r0 = 0.1 um monomers,
# 5-6 m/s, i.e. the ice value (50-60 m/s) times sqrt(E_break/m) of silicate over ice. Their silicate is the quartz
# of Wada et al. 2007 (quartz_wada2007 in dustagg.materials).
WADA2009_SILICATE = (5.0, 6.0)
WADA2009_MATERIAL, WADA2009_R = "quartz_wada2007", 1.0e-7


def lammps(args, env, cwd, log, np_=1):
    return dx.lammps(DECK, args, env, cwd, log, np_)


parse = dx.tagged


def build_phi(method, n, seed, extra, env, out):
    log = f"log.build.{method}.{seed}.{extra.get('phi', '')}.lammps"
    text, _ = lammps(dict(method=method, N=n, seed=seed, buildonly=1, out="build", **extra), env, out, log)
    b = parse(text, "BUILD")
    return 0.5 * (float(b["phi1"]) + float(b["phi2"])), parse(text, "SCALES")


def frag_velocity(rows):
    """First speed where the growth efficiency falls from > 0 to <= 0, interpolated in log v (None if not seen)."""
    rows = sorted(rows, key=lambda r: r["vimp"])
    for a, b in zip(rows, rows[1:]):
        if a["growth_efficiency"] > 0.0 >= b["growth_efficiency"]:
            la, lb = math.log(a["vimp"]), math.log(b["vimp"])
            fa, fb = a["growth_efficiency"], b["growth_efficiency"]
            return math.exp(la + (lb - la) * fa / (fa - fb)), a["vimp"], b["vimp"]
    return None


def main():
    ap = dx.collision_args(__doc__, "2 3 4.5 6.5 9.5", "0 0.5", "N = 2000, 9 speeds, 4 impact parameters")
    ap.add_argument("--methods", default="bpca,bam1,cpe")
    ap.add_argument("--seeds", default="", help='several realisations, e.g. "1 2 3" (default: --seed)')
    ap.add_argument("--damping", default="none")
    a = ap.parse_args()
    if a.full:
        a.N = 2000
        a.speeds = "1 1.5 2 3 4.5 6.5 9.5 14 20"
        a.b = "0 0.3 0.5 0.7"
    env = dx.lammps_env()
    os.makedirs(a.out, exist_ok=True)
    out = os.path.abspath(a.out)
    agg = dx.aggregate_collision_plot()    # classify(), read_dump(): one definition of the outcome classes
    classify, read_dump = agg.classify, agg.read_dump
    methods = a.methods.split(",")
    speeds = [float(v) for v in a.speeds.split()]
    bs = [float(b) for b in a.b.split()]
    seeds = [int(x) for x in a.seeds.split()] if a.seeds.strip() else [a.seed]
    a.seed = seeds[0]
    common = dict(material=a.material, r=a.r, damping=a.damping, tcross=a.tcross)

    # the reference: Wada 2009 silicate range scaled by the sticking velocity of compute dust/scales
    # (v_stick = sqrt(2 E_hyst / mu) and E_break / E_hyst is a constant of the JKR law, so sqrt(E_break/m) ratio =
    # v_stick ratio for equal monomers)
    _, sc_ref = build_phi("bpca", 2, 1, dict(material=WADA2009_MATERIAL, r=WADA2009_R, damping="none"), env, out)
    _, sc = build_phi("bpca", 2, 1, dict(common), env, out)
    scale = float(sc["v_stick"]) / float(sc_ref["v_stick"])
    vref = (WADA2009_SILICATE[0] * scale, WADA2009_SILICATE[1] * scale)
    print(f"run.py: v_stick {a.material} r = {a.r}: {float(sc['v_stick']):.4e} m/s, {WADA2009_MATERIAL} r = "
          f"{WADA2009_R}: {float(sc_ref['v_stick']):.4e} m/s; Wada 2009 silicate 5-6 m/s scales to "
          f"{vref[0]:.3f}-{vref[1]:.3f} m/s", flush=True)

    # equal filling factor: CPE extracted to the filling factor of the BAM aggregates (one secant correction of the
    # extraction target, since the largest connected part and R_c = sqrt(5/3) R_g shift the measured value)
    extra = {m: {} for m in methods}
    bam = next((m for m in methods if m.startswith("bam")), None)
    if "cpe" in methods and bam:
        phi_bam, _ = build_phi(bam, a.N, a.seed, dict(common), env, out)
        target = phi_bam
        phi_c, _ = build_phi("cpe", a.N, a.seed, dict(common, phi=f"{target:.5f}"), env, out)
        target = min(0.7405, target * phi_bam / phi_c)
        extra["cpe"] = dict(phi=f"{target:.5f}")
        print(f"run.py: {bam} filling factor {phi_bam:.4f}; cpe extraction target {target:.4f}", flush=True)

    jobs = [(m, v, b, sd) for m in methods for b in bs for sd in seeds for v in speeds]
    t_start = time.time()

    def one(job):
        m, v, b, sd = job
        p = f"{m}_N{a.N}_v{v:g}_b{b:g}" + (f"_s{sd}" if len(seeds) > 1 else "")
        text, wall = lammps(dict(method=m, N=a.N, vimp=v, b=b, seed=sd, out=p, **common, **extra[m]), env, out,
                            f"log.{p}.lammps", a.np)
        bd, res = parse(text, "BUILD"), parse(text, "RESULT")
        before, after = read_dump(os.path.join(out, p + "_before.dump")), read_dump(os.path.join(out, p + "_after.dump"))
        cls, nfrag, f1, f2, fgr = classify(before, after)
        for f in (p + "_before.dump", p + "_after.dump"):
            os.remove(os.path.join(out, f))
        row = dict(method=m, N=a.N, seed=sd, n_monomers=int(float(bd["N1"])) + int(float(bd["N2"])), vimp=v, b=b, phi=0.5 * (float(bd["phi1"]) + float(bd["phi2"])),
                   coordination0=0.5 * (float(bd["coord1"]) + float(bd["coord2"])), outcome=cls, n_fragments=nfrag,
                   largest_mass_fraction=f1, second_mass_fraction=f2, growth_efficiency=fgr,
                   E_kin0=float(res["E_kin0"]), E_dissipated=float(res["E_dissipated"]),
                   E_break=float(res["E_break"]), E_roll=float(res["E_roll"]), E_slide=float(res["E_slide"]),
                   E_twist=float(res["E_twist"]), E_damp=float(res["E_damp"]), closure=float(res["closure"]),
                   steps=int(res["steps"]), wall_s=round(wall, 1))
        print(f"run.py: {p}: {cls}, f_gr {fgr:+.3f}, {nfrag} fragments, closure {row['closure']:.1e} "
              f"({wall:.0f} s, {time.time() - t_start:.0f} s so far)", flush=True)
        return row

    rows = dx.run_jobs(one, jobs, a.jobs)
    dx.write_table(os.path.join(out, "collision_map.csv"), rows)

    with open(os.path.join(out, "summary.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["method", "b", "seed", "v_frag", "v_below", "v_above", "v_ref_low", "v_ref_high", "v_stick",
                    "v_stick_ref", "material", "r", "Eimp_per_NcEbreak", "v_frag_min", "v_frag_max", "n_bracketed"])
        # impact energy at v_frag per contact in units of E_break = 1.54 F_c delta_c (the energy unit of Wada et
        # al. 2007, who find catastrophic disruption above about 10 N_c E_break); F_c, delta_c of compute dust/scales
        e_break = 1.54 * float(sc["F_c"]) * float(sc["delta_c"])
        ref_cols = [f"{vref[0]:.4g}", f"{vref[1]:.4g}", sc["v_stick"], sc_ref["v_stick"], a.material, a.r]
        for m in methods:
            for b in bs:
                found, pers = [], []
                for sd in seeds:
                    rs = [r for r in rows if r["method"] == m and r["b"] == b and r["seed"] == sd]
                    fv = frag_velocity(rs)
                    per = None
                    if fv:
                        r0 = rs[0]
                        n_c = 0.5 * r0["coordination0"] * r0["n_monomers"]
                        per = r0["E_kin0"] * (fv[0] / r0["vimp"]) ** 2 / (n_c * e_break)
                        found.append(fv[0])
                        pers.append(per)
                    w.writerow([m, b, sd] + ([f"{fv[0]:.4g}", fv[1], fv[2]] if fv else ["", "", ""]) + ref_cols +
                               [f"{per:.3g}" if fv else "", "", "", 1 if fv else 0])
                if len(seeds) > 1:
                    # the realisations' mean and spread (seeds whose f_gr did not cross zero are counted out)
                    mean = sum(found) / len(found) if found else None
                    w.writerow([m, b, "mean", f"{mean:.4g}" if found else "", "", ""] + ref_cols +
                               [f"{sum(pers) / len(pers):.3g}" if pers else "",
                                f"{min(found):.4g}" if found else "", f"{max(found):.4g}" if found else "",
                                len(found)])
    subprocess.run([sys.executable, os.path.join(HERE, "plot.py"), os.path.join(out, "collision_map.csv"),
                    "--summary", os.path.join(out, "summary.csv"), "--png", os.path.join(out, "collision_map.png")],
                   check=True)
    print(f"run.py: results in {out} (collision_map.csv, summary.csv, collision_map.png, log.*.lammps); "
          f"{time.time() - t_start:.0f} s")


if __name__ == "__main__":
    main()
