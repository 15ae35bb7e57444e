#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
"""Multi-GPU scaling of pair dust/jkr/kk (issue 6): MPI domain decomposition with one rank per GPU, on the porous
two-cluster collision of the Kokkos benchmark (bench/kokkos/scenes.py; all channels, fix dust/orient/kk).

  LMP=lmp PLUGIN=dustaggplugin.so MPIRUN="mpirun -np" python3 bench/multigpu/scaling.py --out DIR \\
      --ranks 1,2,4,8 --strong 1e7 --weak 1e7 [--check-steps 1000] [--kk "-k on g {ranks} -sf kk ..."]

Per rank count K and mode (strong: --strong monomers in all; weak: --weak monomers per rank) one lmp run:
  1. the first --check-steps steps with thermo output every tenth of them: contacts (compute coord/atom), radius of
     gyration, every entry of compute dust/energy (energies, dissipation per channel, closure);
  2. two runs of S1 < S2 steps with one output step each: the per-step cost (t2 - t1) / (S2 - S1), per section
     (min / avg / max over ranks), as in bench_kokkos.py.
Writes scaling.csv (timings, efficiency), scaling_series.csv (the observables per output step and run, with their
relative difference to the 1-rank run of the same mode and size) and scaling.png.  Efficiency: strong
t(1) / (K t(K)), weak t(1) / t(K).  The same script runs on CPU ranks with the OpenMP backend ('-k on t 1'), which
is how it is checked on the development machine."""
import argparse, os, re, subprocess, sys, tempfile, time

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(here), "kokkos"))
sys.path.insert(0, os.path.dirname(here))
from benchutil import write_rows  # noqa: E402
from scenes import scene_commands  # noqa: E402
from scenes import porous_approach  # noqa: E402
from ice import a, period  # noqa: E402

ap = argparse.ArgumentParser()
ap.add_argument("--out", default=os.environ.get("OUT", "."))
ap.add_argument("--ranks", default="1,2,4,8")
ap.add_argument("--strong", type=float, default=1e7, help="monomers in all (strong scaling); 0: none")
ap.add_argument("--weak", type=float, default=1e7, help="monomers per rank (weak scaling); 0: none")
ap.add_argument("--check-steps", type=int, default=1000)
ap.add_argument("--timing-steps", type=int, default=200, help="S2 (S1 = S2/5)")
ap.add_argument("--steps-per-period", type=float, default=100.0,
                help="dt = T_n / this (the closure error falls with dt; 100 is the benchmark's)")
ap.add_argument("--kk", default="-k on g {ranks} -sf kk -pk kokkos neigh half newton off comm device",
                help="Kokkos arguments; {ranks} becomes the rank count (one GPU per rank)")
args = ap.parse_args()
lmp, plugin = os.environ["LMP"], os.environ["PLUGIN"]
mpirun = os.environ.get("MPIRUN", "mpirun --allow-run-as-root --oversubscribe -np").split()
SECS = ("Pair", "Neigh", "Comm", "Modify", "Output", "Other")
OBS = ["contacts", "rg"] + [f"e{k}" for k in range(1, 14)]


def input_text(n):
    # the spheres 0.02 a apart at 5 m/s each (1.7 v_s, so that contacts roll, slide and break; with no gap the
    # lattice site on the plane between them would be created twice); an approach run brings them to 20 steps
    # before the first two monomers of different spheres touch, then the checked steps begin
    gap, speed = 0.02 * a, 5.0
    step = period / args.steps_per_period
    s = scene_commands("porous", n, "dust", plugin, gap=gap, speed=speed, timestep=step)
    approach = max(0, int(porous_approach(n, gap) / (2.0 * speed * step)) - 20)
    c, s1, s2 = args.check_steps, max(10, args.timing_steps // 5), args.timing_steps
    s += ["compute rg all gyration", "compute e all dust/energy",
          "thermo_style custom step c_nc c_rg " + " ".join(f"c_e[{k}]" for k in range(1, 14)),
          "thermo_modify format float %.16g", "thermo 0", f"run {approach} post no", "reset_timestep 0",
          f"thermo {max(1, c // 10)}", "run 0 post no", f"run {c}", "thermo 0", f"run {s1}", f"run {s2}"]
    return "\n".join(s) + "\n"


def parse(out):
    res = {}
    # thermo tables: the approach run, run 0, the check run, the two timing runs
    tables = re.findall(r"^\s*Step\s+c_nc.*?\n(.*?)^Loop time", out, re.M | re.S)
    series = []
    for t in tables[1:3]:
        for line in t.strip().split("\n"):
            w = line.split()
            if len(w) == 2 + len(OBS) - 1 and w[0].isdigit():
                step = int(w[0])
                if not series or series[-1][0] != step:
                    series.append((step, [float(x) for x in w[1:]]))
    for _, v in series:
        v[0] /= 2.0    # sum of coordination = 2 x contacts
    res["series"] = series
    loops = re.findall(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", out)[-2:]
    (t1, _, n1, _), (t2, procs, n2, natoms) = loops
    t1, t2, n1, n2 = float(t1), float(t2), int(n1), int(n2)
    res.update(procs=int(procs), natoms=int(natoms), step_s=(t2 - t1) / (n2 - n1))
    for sec in SECS:
        lines = re.findall(rf"^{sec}\s*\|.*$", out, re.M)[-2:]
        a, b = ([float(x) if x.strip() else float("nan") for x in l.split("|")[1:4]] for l in lines)
        for k, name in enumerate(("min", "avg", "max")):
            res[f"{sec.lower()}_{name}_step_s"] = (b[k] - a[k]) / (n2 - n1)
    return res


def write(fn, table):
    write_rows(os.path.join(args.out, fn), table)


rows, series_rows = [], []
os.makedirs(args.out, exist_ok=True)
ranks = [int(x) for x in args.ranks.split(",")]
modes = ([("strong", args.strong)] if args.strong else []) + ([("weak", args.weak)] if args.weak else [])
for mode, n in modes:
    base, t_base = None, None
    for K in ranks:
        natoms_target = n if mode == "strong" else n * K
        cmd = mpirun + [str(K), lmp] + args.kk.format(ranks=K).split() + ["-in", "in.scaling", "-log", "none"]
        with tempfile.TemporaryDirectory() as tmp:
            with open(os.path.join(tmp, "in.scaling"), "w") as f:
                f.write(input_text(natoms_target))
            t0 = time.time()
            p = subprocess.run(cmd, cwd=tmp, capture_output=True, text=True)
            wall = time.time() - t0
        # the LAMMPS screen output of every run (warnings such as the switch to classic communication)
        with open(os.path.join(args.out, f"log_{mode}_{K}.txt"), "w") as f:
            f.write(" ".join(cmd) + "\n" + p.stdout + "\n--- stderr ---\n" + p.stderr)
        if p.returncode != 0:
            print(f"FAILED {mode} K={K}:\n{p.stdout[-2000:]}\n{p.stderr[-1000:]}", flush=True)
            continue
        res = parse(p.stdout)
        row = {"mode": mode, "ranks": K, "natoms": res["natoms"], "step_s": res["step_s"],
               "monomer_steps_per_s": res["natoms"] / res["step_s"], "wall_s": wall}
        row.update({k: v for k, v in res.items() if k.endswith("_step_s")})
        ser = res["series"]
        e = [v for _, v in ser]
        # closure: max |E_tot(t) - E_tot(0)| / E_kin(0) over the check run (E_tot = entry 6)
        row["closure_rel_ekin0"] = max(abs(v[2 + 5] - e[0][2 + 5]) for v in e) / e[0][2]
        if K == ranks[0]:
            base = ser
        if mode == "strong" and base is not None:
            # against the first rank count, same system: worst relative difference per observable over the series
            for j, name in enumerate(OBS):
                d = 0.0
                for (s0, v0), (s1_, v1) in zip(base, ser):
                    scale = max(abs(v0[j]), 1e-300)
                    d = max(d, abs(v1[j] - v0[j]) / scale)
                row[f"maxrel_{name}"] = d
        for step, v in ser:
            sr = {"mode": mode, "ranks": K, "step": step, **dict(zip(OBS, v))}
            if mode == "strong" and base is not None:
                ref = dict(base).get(step)
                if ref:
                    for j, name in enumerate(OBS):
                        sr[f"rel_{name}"] = abs(v[j] - ref[j]) / max(abs(ref[j]), 1e-300)
            series_rows.append(sr)
        if K == ranks[0]:
            t_base = res["step_s"] * K if mode == "strong" else res["step_s"]
        row["efficiency"] = t_base / (K * res["step_s"]) if mode == "strong" else t_base / res["step_s"]
        rows.append(row)
        print(f"{mode:6s} K={K:2d} N={res['natoms']:10d} {1e3*res['step_s']:.4f} ms/step "
              f"{row['monomer_steps_per_s']/1e9:.4f} G monomer-steps/s eff {row.get('efficiency', float('nan')):.3f} "
              f"closure {row['closure_rel_ekin0']:.2e}" +
              ("".join(f" {k[7:]} {row[k]:.1e}" for k in row if k.startswith("maxrel_")) if K != ranks[0] else "") +
              "  [avg ms/step: " + " ".join(f"{s} {1e3*row[s.lower() + '_avg_step_s']:.3f}" for s in SECS) +
              f"] wall {wall:.1f}s", flush=True)
        write("scaling.csv", rows)
        write("scaling_series.csv", series_rows)

# PNG: efficiency, breakdown per rank count, relative differences of the observables (strong, vs the first K)
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.exit(0)
fig, ax = plt.subplots(1, 3, figsize=(16, 4.5))
for mode, mk in (("strong", "o-"), ("weak", "s--")):
    rs = [r for r in rows if r["mode"] == mode and "efficiency" in r]
    if rs:
        ax[0].plot([r["ranks"] for r in rs], [r["efficiency"] for r in rs], mk, label=mode)
ax[0].set_xlabel("MPI ranks")
ax[0].set_ylabel("parallel efficiency")
ax[0].set_ylim(0, 1.1)
ax[0].legend()
rs = [r for r in rows if r["mode"] == (modes[0][0] if modes else "strong")]
bottom = [0.0] * len(rs)
for sec, col in zip(SECS, ("C1", "C0", "C2", "C3", "C4", "0.6")):
    v = [1e3 * max(r[sec.lower() + "_avg_step_s"], 0.0) for r in rs]
    ax[1].bar([str(r["ranks"]) for r in rs], v, bottom=bottom, color=col, label=sec)
    bottom = [b + x for b, x in zip(bottom, v)]
ax[1].set_xlabel("MPI ranks")
ax[1].set_ylabel("ms per step (average over ranks)")
ax[1].set_title(f"{rs[0]['mode'] if rs else ''} scaling: breakdown")
ax[1].legend(fontsize=7)
for K in ranks[1:]:
    for name, ls in (("contacts", "-"), ("rg", "--"), ("e3", ":"), ("e5", "-."), ("e10", "-"), ("e11", "--")):
        pts = [(s["step"], s.get(f"rel_{name}")) for s in series_rows
               if s["mode"] == "strong" and s["ranks"] == K and s.get(f"rel_{name}") is not None]
        if pts:
            ax[2].semilogy([p[0] for p in pts], [max(p[1], 1e-17) for p in pts], ls, label=f"K={K} {name}")
ax[2].set_xlabel("step")
ax[2].set_ylabel(f"relative difference to {ranks[0]} rank(s)")
ax[2].set_title("against 1 rank: contacts, R_g, e3 break, e5 damp, e10 roll, e11 slide\n(exact agreement drawn at 1e-17)",
                fontsize=9)
ax[2].legend(fontsize=6, ncol=2)
fig.tight_layout()
fig.savefig(os.path.join(args.out, "scaling.png"), dpi=110)
print("wrote", os.path.join(args.out, "scaling.png"))
