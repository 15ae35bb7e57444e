#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
"""Work-precision diagrams (issue 15, item 4a): error against CPU time for pair dust/jkr events located ('new',
the default), events step ('old') and stock pair granular jkr/mindlin/sds/marshall ('stock', against its own
fine-dt reference), silicate_seizinger2012 monomers (r = 0.6 um), undamped, on three scenes:

 pair   two monomers head-on, NPHASE contact phases (the initial gap moves creation and break through every
        fraction of a step): restitution at 1.5 v_s (dust: against sqrt(1 - (v_s/v)^2); stock: against its own
        finest dt) and the sticking velocity by bisection (dust: against the analytic v_s of compute dust/scales);
        error = max over the phases; work = CPU seconds of one collision (mean over the phases).
 chain  a straight chain of NCHAIN monomers hit perpendicularly at one end by one monomer (it bounces off, the end
        of the chain rolls): bend angle at monomer 1, the impactor's angle about monomer 0 and (dust) the energy
        dissipated in rolling after TCHAIN, against each model's finest dt.
 agg    two BAM1 aggregates (dust_aggregate bam1, NAGG monomers each) head-on at VAGG: largest fragment, contacts
        and E_kin left at the end, (dust) the dissipated energy per channel and the energy closure, against each
        model's finest dt.
 aggchaos  the agg scene at T_n/CHAOS_DIV with the impact speed changed by +-1e-9: the sensitivity of its outcome.
Variants are interleaved (for each dt and phase all variants in turn); CPU time is process time (user + system)
of the timed "run N pre no post no" (after a "run 0": the setup is not timed).  Writes into --out: scales.csv,
pair_raw.csv, pair.csv, chain.csv, agg.csv, agg_perturb.csv, matched_cpu.csv and
workprec_{pair,chain,agg}.png.  With --seed DIR, the rows of DIR/seed_{pair,chain}.csv (produced outside this
repository, see README.md) are drawn too.

  python3 bench/workprec/run.py --plugin build/dustaggplugin.so --lmp /path/to/lmp --out DIR [--quick]
"""
import argparse, csv, math, os, sys, time

here = os.path.dirname(os.path.abspath(__file__))
top = os.path.dirname(os.path.dirname(here))
sys.path.insert(0, here)
sys.path.insert(0, os.path.dirname(here))
import lmp_lib, scenes    # noqa: E402
from benchutil import write_rows    # noqa: E402
from scenes import VARIANTS    # noqa: E402

ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("--plugin", required=True, help="dustaggplugin.so")
ap.add_argument("--lmp", required=True, help="lmp binary (its liblammps.so is used through ctypes)")
ap.add_argument("--lib", help="liblammps.so (default: the one the lmp binary links)")
ap.add_argument("--out", required=True)
ap.add_argument("--quick", action="store_true", help="a small subset (a check of the driver, about 1 min)")
ap.add_argument("--scenes", default="pair,chain,agg,aggchaos")
ap.add_argument("--seed", help="folder with seed_pair.csv / seed_chain.csv to draw as well")
ap.add_argument("--phases", type=int, default=16)
ap.add_argument("--pair-divs", default="20,30,60,120,240,480,960,1920", help="dt = T_n/div (pair)")
ap.add_argument("--divs", default="30,60,120,240,480,960,1920", help="dt = T_n/div (chain)")
ap.add_argument("--bisect", type=int, default=14)
ap.add_argument("--nchain", type=int, default=8)
ap.add_argument("--vchain", type=float, default=1.0, help="impact speed on the chain (m/s)")
ap.add_argument("--tchain", type=float, default=100.0, help="chain run length in T_n")
ap.add_argument("--agg-divs", default="30,60,120,240,480")
ap.add_argument("--ref-div", type=int, default=7680, help="the fine-dt reference (pair: stock only; chain)")
ap.add_argument("--agg-ref-div", type=int, default=960)
ap.add_argument("--chaos-div", type=int, default=240, help="dt of the perturbed aggregate runs (aggchaos)")
ap.add_argument("--nagg", type=int, help="monomers per aggregate (default 100)")
ap.add_argument("--vagg", type=float, default=0.5)
ap.add_argument("--tagg", type=float, default=0.5, help="aggregate run length in crossing times (R1+R2)/v")
a = ap.parse_args()
if a.quick:
    a.phases, a.pair_divs, a.divs, a.bisect, a.agg_divs, a.nagg, a.ref_div, a.agg_ref_div, a.tchain, a.chaos_div = \
        4, "30,120", "30,120", 6, "30,60", a.nagg or 30, 480, 240, 30.0, 60
a.nagg = a.nagg or 100
os.makedirs(a.out, exist_ok=True)
L = lmp_lib.Lib(a.lib or lmp_lib.find_liblammps(a.lmp), a.plugin)
Lmp = lmp_lib.Lmp
mat = os.path.join(top, "potentials", "dustagg.materials")
S = scenes.scales(Lmp, L, mat)
ctx = dict(S=S, mat=mat, Eng=scenes.material_constants(mat, scenes.MATERIAL))
print(f"silicate r = 0.6 um: v_s = {S['vs']:.6g} m/s, T_n = {S['Tn']:.6g} s, T_shortest = {S['Tshort']:.6g} s, "
      f"delta_c = {S['dc']:.4g} m", flush=True)
with open(os.path.join(a.out, "scales.csv"), "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["name", "value"])
    w.writerows(sorted(S.items()))
load0 = os.getloadavg()
t_start = time.time()


def write(name, rows):
    write_rows(os.path.join(a.out, name), rows)


def fit_order(xs, ys):
    pts = [(math.log(x), math.log(y)) for x, y in zip(xs, ys) if y > 0]
    if len(pts) < 2:
        return float("nan")
    mx, my = sum(p[0] for p in pts) / len(pts), sum(p[1] for p in pts) / len(pts)
    return -sum((p - mx) * (q - my) for p, q in pts) / sum((p - mx) ** 2 for p, _ in pts)


divs = [int(d) for d in a.divs.split(",")]
Tn, vs = S["Tn"], S["vs"]
sel = a.scenes.split(",")

# ------------------------------------------------------------------------------------------- 1. two monomers
if "pair" in sel:
    VF = 1.5

    def one(variant, div, k, vf):
        dt = Tn / div
        v = vf * vs
        gap = (2.0 + (k + 0.5) / a.phases) * dt * v    # contact after 2 + phase steps
        return scenes.collide(Lmp, L, ctx, variant, dt, gap, v, int(math.ceil(4.0 * Tn / dt)) + 3)

    def vstick(variant, div, k, lo, hi):
        for _ in range(a.bisect):
            mid = 0.5 * (lo + hi)
            if one(variant, div, k, mid)[1]:
                hi = mid
            else:
                lo = mid
        return 0.5 * (lo + hi), 0.5 * (hi - lo)

    # stock: its own sticking velocity (bracketed once at the reference dt) and restitution at the reference dt
    lo, hi = 0.05, 1.5
    for _ in range(a.bisect + 4):
        mid = 0.5 * (lo + hi)
        if one("stock", a.ref_div, 0, mid)[1]:
            hi = mid
        else:
            lo = mid
    vs_stock0 = 0.5 * (lo + hi)
    ref_e, ref_vs = [], []
    for k in range(a.phases):
        ref_e.append(one("stock", a.ref_div, k, VF)[0])
        ref_vs.append(vstick("stock", a.ref_div, k, 0.9 * vs_stock0, 1.1 * vs_stock0)[0])
    stock_ref = dict(e=sum(ref_e) / len(ref_e), vs=sum(ref_vs) / len(ref_vs),
                     e_spread=max(ref_e) - min(ref_e), vs_spread=max(ref_vs) - min(ref_vs))
    print(f"stock reference at T_n/{a.ref_div}: e = {stock_ref['e']:.6f} (spread {stock_ref['e_spread']:.2e}), "
          f"v_s = {stock_ref['vs']:.5f} v_s,dust (spread {stock_ref['vs_spread']:.2e})", flush=True)
    e_exact = math.sqrt(1 - 1 / VF ** 2)
    raw = []
    for div in [int(d) for d in a.pair_divs.split(",")]:
        for k in range(a.phases):
            for variant in VARIANTS:
                e, _, cpu = one(variant, div, k, VF)
                if variant == "stock":
                    vsn, res = vstick(variant, div, k, 0.85 * stock_ref["vs"], 1.15 * stock_ref["vs"])
                    raw.append(dict(variant=variant, Tn_over_dt=div, phase=k, restitution=e,
                                    restitution_error=e - stock_ref["e"], v_stick=vsn,
                                    v_stick_error=vsn / stock_ref["vs"] - 1, v_stick_resolution=res, cpu_s=cpu))
                else:
                    vsn, res = vstick(variant, div, k, 0.85, 1.15)
                    raw.append(dict(variant=variant, Tn_over_dt=div, phase=k, restitution=e,
                                    restitution_error=e - e_exact, v_stick=vsn, v_stick_error=vsn - 1,
                                    v_stick_resolution=res, cpu_s=cpu))
        for variant in VARIANTS:
            r = [x for x in raw if x["variant"] == variant and x["Tn_over_dt"] == div]
            print(f"pair {variant:5s} T_n/{div:<4d} |e err| max {max(abs(x['restitution_error']) for x in r):.2e}"
                  f"  |v_s err| max {max(abs(x['v_stick_error']) for x in r):.2e}"
                  f"  cpu {sum(x['cpu_s'] for x in r) / len(r) * 1e3:.2f} ms", flush=True)
    write("pair_raw.csv", raw)
    summ = []
    for variant in VARIANTS:
        for div in [int(d) for d in a.pair_divs.split(",")]:
            r = [x for x in raw if x["variant"] == variant and x["Tn_over_dt"] == div]
            summ.append(dict(variant=variant, Tn_over_dt=div,
                             restitution_err_max=max(abs(x["restitution_error"]) for x in r),
                             restitution_err_rms=math.sqrt(sum(x["restitution_error"] ** 2 for x in r) / len(r)),
                             v_stick_err_max=max(abs(x["v_stick_error"]) for x in r),
                             v_stick_err_rms=math.sqrt(sum(x["v_stick_error"] ** 2 for x in r) / len(r)),
                             v_stick_resolution=max(x["v_stick_resolution"] for x in r),
                             cpu_s_mean=sum(x["cpu_s"] for x in r) / len(r),
                             reference="analytic" if variant != "stock" else f"own T_n/{a.ref_div}"))
    write("pair.csv", summ)

# ------------------------------------------------------------------------------------------- 2. chain
if "chain" in sel:
    tend = a.tchain * Tn
    rows = []
    ref = {}
    for variant in VARIANTS:
        ref[variant] = scenes.chain(Lmp, L, ctx, variant, Tn / a.ref_div, a.nchain, a.vchain, tend)
        ref[variant].update(variant=variant, Tn_over_dt=a.ref_div, reference=1)
        rows.append(ref[variant])
        print(f"chain {variant:5s} reference T_n/{a.ref_div}: bend {ref[variant]['bend_angle']:.6f} rad, impactor "
              f"{ref[variant]['impactor_angle']:.6f} rad" +
              (f", E_roll {ref[variant]['e_roll']:.4e} J" if variant != "stock" else ""), flush=True)
    # both dust schemes against the located reference (the same model; the old scheme's own is in the CSV)
    for div in divs:
        for variant in VARIANTS:
            r = scenes.chain(Lmp, L, ctx, variant, Tn / div, a.nchain, a.vchain, tend)
            rr = ref["stock" if variant == "stock" else "new"]
            r.update(variant=variant, Tn_over_dt=div, reference=0,
                     bend_err=abs(r["bend_angle"] - rr["bend_angle"]),
                     impactor_err=abs(r["impactor_angle"] - rr["impactor_angle"]))
            if variant != "stock" and rr["e_roll"] > 0:
                r["e_roll_err"] = abs(r["e_roll"] / rr["e_roll"] - 1)
            rows.append(r)
            print(f"chain {variant:5s} T_n/{div:<4d} bend err {r['bend_err']:.2e} impactor err "
                  f"{r['impactor_err']:.2e} cpu {r['cpu_s']:.3f} s", flush=True)
    write("chain.csv", rows)

# ------------------------------------------------------------------------------------------- 3. aggregates
if "agg" in sel:
    datafile = os.path.join(a.out, "agg.data")
    RR = scenes.build_aggregates(Lmp, L, ctx, a.nagg, 1, datafile)
    tend = a.tagg * RR / a.vagg
    dump = os.path.join(a.out, "agg_tmp.dump")
    rows, ref = [], {}
    adivs = [int(d) for d in a.agg_divs.split(",")]
    for variant in VARIANTS:
        ref[variant] = scenes.aggregate(Lmp, L, ctx, variant, Tn / a.agg_ref_div, datafile, a.vagg, tend, dump)
        ref[variant].update(variant=variant, Tn_over_dt=a.agg_ref_div, reference=1)
        rows.append(ref[variant])
        print(f"agg {variant:5s} reference T_n/{a.agg_ref_div}: " +
              " ".join(f"{k} {v:.5g}" for k, v in ref[variant].items() if isinstance(v, float)), flush=True)
    for div in adivs:
        for variant in VARIANTS:
            try:
                r = scenes.aggregate(Lmp, L, ctx, variant, Tn / div, datafile, a.vagg, tend, dump)
            except RuntimeError as err:    # a DUSTAGG check stopped the run: recorded, no error value
                rows.append(dict(variant=variant, Tn_over_dt=div, reference=0, failed=str(err)[:300]))
                print(f"agg {variant:5s} T_n/{div:<4d} stopped: {str(err)[:160]}", flush=True)
                continue
            rr = ref["stock" if variant == "stock" else "new"]
            r.update(variant=variant, Tn_over_dt=div, reference=0)
            for key in ("largest", "contacts", "ekin_left", "e_break", "e_roll", "e_slide", "e_twist", "e_diss"):
                if key in r and key in rr and rr[key]:
                    r[key + "_err"] = abs(r[key] / rr[key] - 1)
            rows.append(r)
            print(f"agg {variant:5s} T_n/{div:<4d} " + " ".join(f"{k} {v:.3g}" for k, v in r.items()
                                                                if k.endswith("_err") or k in ("closure", "cpu_s")),
                  flush=True)
    write("agg.csv", rows)
    os.remove(datafile)

# ------------------------------------------------------------------------------------------- 3b. the same, perturbed
if "aggchaos" in sel:
    # the sensitivity of the outcome to the initial state: the aggregate scene at one dt with the impact speed
    # changed by +-1e-9 (relative); a dt error below this spread cannot be resolved pointwise
    datafile = os.path.join(a.out, "aggchaos.data")
    RR = scenes.build_aggregates(Lmp, L, ctx, a.nagg, 1, datafile)
    tend = a.tagg * RR / a.vagg
    dump = os.path.join(a.out, "agg_tmp.dump")
    rows = []
    for variant in VARIANTS:
        for eps in (0.0, 1e-9, -1e-9):
            r = scenes.aggregate(Lmp, L, ctx, variant, Tn / a.chaos_div, datafile, a.vagg * (1 + eps), tend, dump)
            r.update(variant=variant, Tn_over_dt=a.chaos_div, dv_over_v=eps)
            rows.append(r)
            print(f"aggchaos {variant:5s} dv/v {eps:+.0e} " + " ".join(
                f"{k} {r[k]:.6g}" for k in ("largest", "contacts", "ekin_left", "e_diss", "e_roll", "e_twist")
                if k in r), flush=True)
    write("agg_perturb.csv", rows)
    os.remove(datafile)

load1 = os.getloadavg()
with open(os.path.join(a.out, "run_info.txt"), "w") as f:
    f.write(f"plugin {os.path.abspath(a.plugin)}\nlmp {a.lmp}\nwall_s {time.time() - t_start:.0f}\n"
            f"loadavg_start {load0[0]:.2f} loadavg_end {load1[0]:.2f} cores {os.cpu_count()}\n"
            f"args {vars(a)}\n")
print(f"wall {time.time() - t_start:.0f} s, load average {load0[0]:.1f} -> {load1[0]:.1f} on {os.cpu_count()} cores")
import plot    # noqa: E402
plot.plot_all(a.out, a.seed)
plot.matched(a.out, a.seed)
