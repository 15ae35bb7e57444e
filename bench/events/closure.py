#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
"""Order of the energy closure on many-contact scenes (issue 15 item 2), for events located and step:
  aggregate  two BAM1 aggregates of N silicate monomers (r = 0.6 um, all channels inelastic, damping none) colliding
             head-on at VIMP, for a fixed physical time;
  walls      a porous simple-cubic silicate block compressed between a fixed floor and a top wall moving down at
             VWALL (fix wall/dust, periodic in x and y), for a fixed physical time;
  oblique    two silicate monomers colliding at VIMP with the offset 0.6 (2 r) across (one contact that slides;
             free before and after, so the final closure is the lasting part alone), for a fixed physical time;
  triple     a relaxed dimer (two silicate monomers at the equilibrium overlap delta0) hit at VIMP by a third monomer,
             offset 0.6 r across: the smallest scene whose closure has the lasting dt^2 term of the aggregates (the
             dimer breaks, the new pair slides and breaks; free at the end), for a fixed physical time;
  rolling    a relaxed dimer whose monomers spin about z at +SPIN and -SPIN rad/s (the first also at 0.3 SPIN about y):
             the contact rolls at its limit, corrected on every step, and then rolls elastically; bound at the end
             (its lasting part needs --series): the scene of a long run of corrections, which a per-step booking must
             telescope exactly;
  compression  a random-ballistic-deposition cake (dust_aggregate rbd, ~100 monomers, periodic in x and y) between
             two walls that both move towards each other at VWALL/2 (fix wall/dust vel), for a fixed physical time.
dt = T_fast/DIV with T_fast = the shortest contact period of compute dust/scales (sliding).  Closure: the largest
|E_tot(t) - E_tot(0)| over the run (compute dust/energy [6], sampled every 1/100 of the run) divided by the energy
dissipated over the run (the growth of the book entries breaking + creation + damping + rolling + sliding + twisting
from the setup to the end; the setup books the creation of the contacts the scene starts with, which is no dissipation).
Writes closure.csv and closure.png.  --series samples every step and estimates the live contacts' E - H~ (the
velocity-Verlet fluctuation, H~ the modified energy) from three consecutive steps,
H~ - E = (h^2/12) d^2W/dt^2 + (h^2/24) sum(|F|^2/m + |T|^2/I), W = U + book (continuous through the events), which
follows from H~ - E = h^2 U''(v,v)/12 - h^2 F.M^-1.F/24 (smooth steps only; an event step's sample is not
meaningful); closure_final_shadow is the closure with it removed, the median over the last tenth of the run (the
lasting part of a bound final state; an event step's sample is an outlier); its closure max is over every step.
A DIV may be fractional (a sweep such as 28.5,28.8,...,31.5 moves where the
steps fall against the events); closure_final_signed is the signed final closure, whose mean over such a sweep is
the lasting part of the closure (free scenes: oblique).

  LMP_LIB=... PLUGIN=... python3 bench/events/closure.py [--n 50] [--divs 30,60,120] [--scenes aggregate,compression,walls]
      [--channels "sliding elastic"] [--tag NAME]      (results/closure_NAME.csv and .png; default closure.csv)
The 2 x 2000 collision of issue 15: --n 2000 --scenes aggregate --tag aggregate2000 (the first 0.6 us: 2 x 2000 at
2.4 us stopped at T_fast/30 while the break check read the break step's share of a fragment's break at 5 m/s; with
the whole entry it runs, --time 2.4e-6 --divs 30: closure 7.9e-4 located, 7.4e-4 step, 30 s each, loaded 2-core box)."""
import argparse, csv, math, os, statistics, sys, time

here = os.path.dirname(os.path.abspath(__file__))
top = os.path.dirname(os.path.dirname(here))
ap = argparse.ArgumentParser()
ap.add_argument("--n", type=int, default=50, help="monomers per aggregate")
ap.add_argument("--vimp", type=float, default=5.0)
ap.add_argument("--vwall", type=float, default=2.0)
ap.add_argument("--spin", type=float, default=3e6, help="the rolling scene's spin [rad/s]")
ap.add_argument("--divs", default="30,60,120")
ap.add_argument("--scenes", default="aggregate,compression")
ap.add_argument("--events", default="located", help="located and/or step (comma list)")
ap.add_argument("--time", type=float, default=6e-7, help="physical time of each run [s]")
ap.add_argument("--out", default=os.path.join(here, "results"))
ap.add_argument("--channels", default="", help="extra pair_style keywords (e.g. 'sliding elastic'): the channel split")
ap.add_argument("--tag", default="", help="output name closure_TAG.csv/.png")
ap.add_argument("--series", action="store_true",
                help="sample every step: closure_TAG_series_<scene>_<div>.csv (E_tot, every compute dust/energy entry,\n"
                     "the live E - H~ estimate) and the column closure_final_shadow")
args = ap.parse_args()
sys.path.insert(0, here)
from lmpc import Lmp    # noqa: E402
os.makedirs(args.out, exist_ok=True)
mat = os.path.join(top, "potentials", "dustagg.materials")
r, rho = 0.6e-6, 2650.0
d0 = 1.663e-10    # the equilibrium overlap delta0 of two monomers (compute dust/scales, column 7)


def evkw(events):
    # 'default': no keyword (a plugin without it, e.g. an earlier version, for comparison)
    return (args.channels + " " if args.channels else "") + ("" if events == "default" else f"events {events}")


def common(L, events):
    for c in ["units si", "atom_style sphere", "atom_modify map array", "comm_modify vel yes"]:
        L.cmd(c)


def aggregate(L, events):
    common(L, events)
    Rest = r * (args.n / 0.1) ** (1 / 3)
    for c in ["boundary f f f", f"region box block {-12 * Rest} {12 * Rest} {-6 * Rest} {6 * Rest} {-6 * Rest} {6 * Rest} units box",
              "create_box 1 box", f"pair_style dust/jkr {evkw(events)} dtcheck warn",
              f"pair_coeff * * {mat} silicate_seizinger2012", "neighbor 1e-7 bin", "neigh_modify delay 0 every 1 check yes",
              "fix nve all nve/sphere", "fix orient all dust/orient",
              f"dust_aggregate bam1 {args.n} type 1 radius {r} center 0 0 0 seed 1 velocity {0.5 * args.vimp} 0 0 group a1 relax yes",
              f"displace_atoms a1 move $(-bound(a1,xmax)-{1.05 * r}) 0 0 units box",
              f"dust_aggregate bam1 {args.n} type 1 radius {r} center {6 * Rest} 0 0 seed 2 velocity {-0.5 * args.vimp} 0 0 group a2 relax yes",
              f"displace_atoms a2 move $(-bound(a2,xmin)+{1.05 * r}) $({0.1 * r}) 0 units box"]:
        L.cmd(c)


def walls(L, events):
    common(L, events)
    # simple cubic at the contact spacing 2 r - d0
    for c in ["boundary p p f", "lattice sc 1.19983e-6 origin 0.5 0.5 0", "region box block 0 5 0 5 -0.6 5.4", "create_box 1 box",
              "region sample block 0 5 0 5 0 4.5", "create_atoms 1 region sample",
              "delete_atoms random fraction 0.4 no all NULL 4711 compress yes",
              f"set type 1 diameter {2 * r}", f"set type 1 density {rho}",
              f"pair_style dust/jkr {evkw(events)} dtcheck warn", f"pair_coeff * * {mat} silicate_seizinger2012",
              "neighbor 3e-8 bin", "neigh_modify delay 0 every 1 check yes", "fix nve all nve/sphere",
              "fix orient all dust/orient",
              f"fix walls all wall/dust wall zlo $(bound(all,zmin)-{r}+1e-11) wall zhi $(bound(all,zmax)+{r}-1e-11) vel 0 0 {-args.vwall}"]:
        L.cmd(c)


def compression(L, events):
    common(L, events)
    # RBD cake of 0.6 um silicate monomers on the floor z = 0, 5 diameters wide, both walls closing in at VWALL/2
    for c in ["boundary p p f", "region box block 0 6e-6 0 6e-6 -1e-6 1.2e-5 units box", "create_box 1 box",
              f"pair_style dust/jkr {evkw(events)} dtcheck warn", f"pair_coeff * * {mat} silicate_seizinger2012",
              "neighbor 1e-7 bin", "neigh_modify delay 0 every 1 check yes",
              f"dust_aggregate rbd 150 type 1 radius {r} center 3e-6 3e-6 5e-6 seed 5 cake 6e-6 6e-6 1e-5",
              "fix nve all nve/sphere", "fix orient all dust/orient",
              f"fix walls all wall/dust wall zlo $(bound(all,zmin)-{r}+1e-11) vel 0 0 {0.5 * args.vwall} "
              f"wall zhi $(bound(all,zmax)+{r}-1e-11) vel 0 0 {-0.5 * args.vwall}"]:
        L.cmd(c)


def monomers(L, events, positions, motion):
    # free silicate monomers at POSITIONS in an open box, MOTION the commands that group them and set them moving
    common(L, events)
    for c in ["boundary f f f", "region box block -8e-6 8e-6 -8e-6 8e-6 -8e-6 8e-6 units box", "create_box 1 box",
              *[f"create_atoms 1 single {x!r} {y!r} {z!r} units box" for x, y, z in positions],
              f"set type 1 diameter {2 * r!r}", f"set type 1 density {rho}", *motion,
              f"pair_style dust/jkr {evkw(events)} dtcheck warn", f"pair_coeff * * {mat} silicate_seizinger2012",
              "neighbor 1e-7 bin", "neigh_modify delay 0 every 1 check yes", "fix nve all nve/sphere",
              "fix orient all dust/orient"]:
        L.cmd(c)


def oblique(L, events):
    # two monomers 2e-8 m apart approaching at VIMP, offset 0.6 (2 r) across: one oblique contact that slides,
    # free before and after (E - H~ = 0 at both ends: the final closure is the lasting part alone)
    x, b = r + 1e-8, 0.6 * r
    monomers(L, events, [(-x, -b, 0), (x, b, 0)],
             ["group a id 1", "group b id 2", f"velocity a set {0.5 * args.vimp} 0 0 units box",
              f"velocity b set {-0.5 * args.vimp} 0 0 units box"])


def triple(L, events):
    # C (id 1) moving +y at VIMP/2 towards the dimer B (id 2) - A (id 3) moving -y, B 0.6 r across from C
    g, b = 1e-8, 0.4 * r    # the gap to C, B's x
    monomers(L, events, [(r, -(r + g), 0), (b, r + g, 0), (b - (2 * r - d0), r + g, 0)],
             ["group c id 1", "group ab id 2:3", f"velocity c set 0 {0.5 * args.vimp} 0 units box",
              f"velocity ab set 0 {-0.5 * args.vimp} 0 units box"])


def rolling(L, events):
    # A (id 1) and B (id 2) at the equilibrium overlap delta0 along x, spinning the opposite ways about z
    w = args.spin
    monomers(L, events, [(-(r - 0.5 * d0), 0, 0), (r - 0.5 * d0, 0, 0)],
             ["group a id 1", "group b id 2", f"set group a omega 0 {0.3 * w!r} {w!r}", f"set group b omega 0 0 {-w!r}"])


def t_fast(build):
    L = Lmp()
    build(L, args.events.split(",")[0])
    L.cmd("compute S all dust/scales")
    L.cmd("timestep 1e-12")
    L.cmd("run 0 post no")
    T = L.eq("c_S[1][22]")    # T_shortest
    L.close()
    return T


name = "closure" + (f"_{args.tag}" if args.tag else "")    # the output files' stem
rows = []
for scene_name in args.scenes.split(","):
    build = {"aggregate": aggregate, "walls": walls, "compression": compression, "oblique": oblique,
             "triple": triple, "rolling": rolling}[scene_name]
    T = t_fast(build)
    for events in args.events.split(","):
        for div in [float(d) if "." in d else int(d) for d in args.divs.split(",")]:
            dt = T / div
            n = int(round(args.time / dt))
            L = Lmp()
            build(L, events)
            L.cmd(f"timestep {dt!r}")
            L.cmd("compute e all dust/energy")
            L.cmd("thermo 0")
            L.cmd("run 0 post no")
            e0 = L.eq("c_e[6]")
            k0 = L.eq("c_e[1]")
            # the book after the setup: the creation entry holds -U_N of the contacts the scene starts with (the
            # relaxed aggregates and the cake sit at delta0), which is no dissipation of the run
            book0 = {k: L.eq(f"c_e[{k}]") for k in (3, 4, 5, 10, 11, 12, 13)}
            worst, t0 = 0.0, time.process_time()
            chunk = max(1, n // 100)
            series = []
            if args.series:
                # |F|^2/m + |T|^2/I per atom (solid spheres), summed; thermo makes both computes current each step
                L.cmd("compute cs_tq all property/atom tqx tqy tqz")
                L.cmd("variable cs_s atom (fx^2+fy^2+fz^2)/mass+(c_cs_tq[1]^2+c_cs_tq[2]^2+c_cs_tq[3]^2)/(0.4*mass*radius^2)")
                L.cmd("compute cs_S all reduce sum v_cs_s")
                L.cmd("thermo_style custom step c_cs_S c_e[6]")
                L.cmd("run 0 post no")
                sample = lambda: ([L.eq(f"c_e[{k}]") for k in range(1, 15)], L.eq("c_cs_S"))
                series.append(sample())
                for _ in range(100 * chunk):
                    L.cmd("run 1 pre no post no")
                    series.append(sample())
                    worst = max(worst, abs(series[-1][0][5] - e0))
            else:
                for _ in range(100):
                    L.cmd(f"run {chunk} pre no post no")
                    worst = max(worst, abs(L.eq("c_e[6]") - e0))
            cpu = time.process_time() - t0
            diss = sum(L.eq(f"c_e[{k}]") - book0[k] for k in (3, 4, 5, 10, 11, 12))
            signed = L.eq("c_e[6]") - e0
            final = abs(signed)
            parts = {nm: (L.eq(f"c_e[{k}]") - book0[k]) / diss for nm, k in (("f_break", 3), ("f_creation", 4), ("f_rolling", 10),
                                                                  ("f_sliding", 11), ("f_twisting", 12), ("wall_work", 13))}
            natoms = L.eq("count(all)")
            L.close()
            shadow = {}
            if series:
                # W = U (entries 2, 7, 8, 9) + book (3, 4, 5, 10 ... 13): H~ - E at the inner samples
                W = [sum(e[k - 1] for k in (2, 3, 4, 5, 7, 8, 9, 10, 11, 12, 13)) for e, _ in series]
                hs = [(W[i + 1] - 2.0 * W[i] + W[i - 1]) / 12.0 + dt * dt / 24.0 * series[i][1]
                      for i in range(1, len(series) - 1)]
                et = [e[5] - e[13] for e, _ in series]    # the total without its live shadow part (element 14)
                # the median over the last tenth of the run (an event step's estimate is an outlier)
                Ht = [et[i] + hs[i - 1] for i in range(1, len(series) - 1)]
                shadow["closure_final_shadow"] = (statistics.median(Ht[int(0.9 * len(Ht)):]) - Ht[0]) / diss
                with open(os.path.join(args.out, f"{name}_series_{scene_name}_{div}.csv"), "w", newline="") as f:
                    w = csv.writer(f)
                    w.writerow(["step", "E_tot", "live_H_minus_E"] + [f"e{k}" for k in range(1, 15)] + ["sum_F2_over_m"])
                    for i in range(1, len(series) - 1):
                        w.writerow([i, repr(et[i]), repr(hs[i - 1])] + [repr(x) for x in series[i][0]] + [repr(series[i][1])])
            rows.append({"scene": scene_name, "channels": args.channels or "all inelastic", "events": events,
                         "Tfast_over_dt": div, "natoms": int(natoms),
                         "steps": 100 * chunk, "E_kin0": k0, "dissipated": diss, "closure_max_rel": worst / diss,
                         "closure_final_rel": final / diss, "closure_final_signed": signed / diss, "cpu_s": cpu, **parts,
                         **shadow})
            print(f"{scene_name:9s} {events:8s} T_fast/{div:<5g} N={int(natoms)} dissipated {diss:.3e} J, "
                  f"closure max {worst / diss:.3e} final {signed / diss:+.3e}"
                  + (f" (without the live E - H~: {shadow['closure_final_shadow']:+.3e})" if shadow else "")
                  + f" ({cpu:.1f} s)", flush=True)
for scene_name in args.scenes.split(","):
    for events in args.events.split(","):
        sel = [x for x in rows if x["scene"] == scene_name and x["events"] == events]
        for a, b in zip(sel, sel[1:]):
            if b["Tfast_over_dt"] < 1.5 * a["Tfast_over_dt"]:
                continue    # neighbours of a sweep: no order between them
            o = math.log(a["closure_max_rel"] / b["closure_max_rel"]) / math.log(b["Tfast_over_dt"] / a["Tfast_over_dt"])
            print(f"{scene_name} {events}: order T_fast/{a['Tfast_over_dt']} -> /{b['Tfast_over_dt']}: {o:.2f}")
            b["order_from_previous"] = o
with open(os.path.join(args.out, name + ".csv"), "w", newline="") as f:
    keys = list(dict.fromkeys([k for r in rows for k in r] + ["order_from_previous"]))
    w = csv.DictWriter(f, fieldnames=keys)
    w.writeheader()
    w.writerows(rows)
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
fig, ax = plt.subplots(figsize=(6, 4.2))
for scene_name in args.scenes.split(","):
    for events, mk in (("step", "o-"), ("located", "s-")):
        sel = [x for x in rows if x["scene"] == scene_name and x["events"] == events]
        if sel:
            ax.loglog([x["Tfast_over_dt"] for x in sel], [x["closure_max_rel"] for x in sel], mk,
                      label=f"{scene_name}, events {events}")
x = sorted({x["Tfast_over_dt"] for x in rows})
y0 = max(x_["closure_max_rel"] for x_ in rows)
ax.loglog(x, [y0 * (x[0] / v) ** 2 for v in x], "k--", lw=0.8, label="slope -2")
ax.loglog(x, [y0 * (x[0] / v) for v in x], "k:", lw=0.8, label="slope -1")
ax.set_xlabel("steps per T_fast")
ax.set_ylabel("max |E_tot - E_tot(0)| / dissipated")
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(os.path.join(args.out, name + ".png"), dpi=110)
print("wrote", args.out)
