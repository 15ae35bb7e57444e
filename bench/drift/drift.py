#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
"""Long-run drift of a bound aggregate (issue 15, item 4c): a relaxed 20-monomer BPCA aggregate of silicate
monomers (r = 0.6 micron, all channels inelastic) with random internal velocities, run for --steps steps at
dt = T_shortest/--div (T_shortest from compute dust/scales), undamped and with viscoelastic damping (both runs at
once, one rank each).  Every --every steps: the energy closure E_total (compute dust/energy, kinetic + elastic +
book), max | |q|-1 | over atoms (fix dust/orient) and max | |n|-1 | over the contact pointers (pair dust/jkr p8).
Writes drift.csv, drift_summary.csv and drift.png into --out (default bench/drift/results).

  /usr/bin/python3 bench/drift/drift.py --plugin build/dustaggplugin.so [--lmp LMP] [--steps 10000000]
"""
import argparse, csv, os, re, subprocess, sys, time

here = os.path.dirname(os.path.abspath(__file__))
top = os.path.dirname(os.path.dirname(here))
sys.path.insert(0, os.path.dirname(here))
from benchutil import default_lmp  # noqa: E402


ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("--plugin", required=True, help="path of dustaggplugin.so")
ap.add_argument("--lmp", default=os.environ.get("LMP") or default_lmp())
ap.add_argument("--steps", type=int, default=10_000_000)
ap.add_argument("--every", type=int, default=0, help="output interval (default steps/100)")
ap.add_argument("--N", type=int, default=20, help="monomers of the BPCA aggregate")
ap.add_argument("--div", type=float, default=50.0, help="dt = T_shortest/div")
ap.add_argument("--vfrac", type=float, default=0.3, help="velocity amplitude / v_stick")
ap.add_argument("--seed", type=int, default=4321)
ap.add_argument("--variants", default="none,viscoelastic", help="damping laws to run (comma separated)")
ap.add_argument("--out", default=os.path.join(here, "results"))
ap.add_argument("--replot", action="store_true", help="only redraw drift.png from drift.csv in --out")
ap.add_argument("--update-docs", action="store_true", help="write the drift table of docs/Howto_stability.rst")
a = ap.parse_args()
every = a.every or max(1, a.steps // 100)
os.makedirs(a.out, exist_ok=True)
mat = os.path.join(top, "potentials", "dustagg.materials")

def run_and_parse():
    procs = {}
    for damp in a.variants.split(","):
        cmd = ["nice", "-n", "10", a.lmp, "-in", os.path.join(here, "in.drift"), "-log", "none", "-screen", "none",
               "-var", "plugin", os.path.abspath(a.plugin), "-var", "matfile", mat, "-var", "N", str(a.N),
               "-var", "div", repr(a.div), "-var", "nsteps", str(a.steps), "-var", "every", str(every),
               "-var", "damping", damp, "-var", "vfrac", repr(a.vfrac), "-var", "seed", str(a.seed)]
        logf = os.path.join(a.out, f"drift_{damp}.log")
        cmd[cmd.index("-log") + 1] = logf
        procs[damp] = (subprocess.Popen(cmd), logf, time.time())

    cpu, wall = {}, {}
    pending = {p.pid: d for d, (p, _, _) in procs.items()}
    while pending:
        pid, status, ru = os.wait4(-1, 0)
        if pid in pending:
            d = pending.pop(pid)
            cpu[d] = ru.ru_utime + ru.ru_stime
            wall[d] = time.time() - procs[d][2]
            if status != 0:
                print(f"run {d} failed (status {status}); see {procs[d][1]}", file=sys.stderr)

    rows, summary = [], []
    for d, (_, logf, _) in procs.items():
        txt = open(logf).read()
        m = re.search(r"^DUSTAGG_DRIFT dt (\S+) T_shortest (\S+) v_stick (\S+) atoms (\S+)", txt, re.M)
        dt = float(m.group(1))
        data = []
        for line in txt.splitlines():
            f = line.split()
            if len(f) == 7 and re.fullmatch(r"\d+", f[0]):
                try:
                    data.append([int(f[0])] + [float(x) for x in f[1:]])
                except ValueError:
                    pass
        if not data:
            sys.exit(f"no thermo output in {logf}")
        e0, k0 = data[0][1], data[0][2]
        for s, e, k, diss, q, n, nc in data:
            rows.append(dict(damping=d, step=s, time=s * dt, E_total=e, E_kin=k, book=diss,
                             closure_rel=(e - e0) / k0, q_norm_err=q, ptr_norm_err=n, contacts=int(nc)))
        last = data[-1]
        summary.append(dict(damping=d, atoms=m.group(4), dt=dt, dt_over_T=1.0 / a.div, steps=last[0],
                            closure_final=(last[1] - e0) / k0,
                            closure_max=max(abs(r[1] - e0) for r in data) / k0,
                            q_norm_err_max=max(r[4] for r in data), ptr_norm_err_max=max(r[5] for r in data),
                            contacts_first=int(data[0][6]), contacts_last=int(last[6]),
                            ekin_final_over_initial=last[2] / k0, cpu_s=round(cpu[d], 1), wall_s=round(wall[d], 1)))

    with open(os.path.join(a.out, "drift.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    with open(os.path.join(a.out, "drift_summary.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(summary[0]))
        w.writeheader()
        w.writerows(summary)
    for s in summary:
        print(s)

    return rows, summary


def read_back():
    rows = list(csv.DictReader(open(os.path.join(a.out, "drift.csv"))))
    for r in rows:
        for k in r:
            if k != "damping":
                r[k] = float(r[k])
    summary = list(csv.DictReader(open(os.path.join(a.out, "drift_summary.csv"))))
    return rows, summary


rows, summary = read_back() if a.replot else run_and_parse()
variants = list(dict.fromkeys(r["damping"] for r in rows))
# drift: mean closure over the last fifth of the samples against the first fifth (step 0 left out: velocity
# Verlet's energy is offset from the initial state by its O(dt^2) fluctuation from the first step on)
for srow in summary:
    c = [r["closure_rel"] for r in rows if r["damping"] == srow["damping"]][1:]
    n5 = max(1, len(c) // 5)
    srow["drift_of_mean"] = sum(c[-n5:]) / n5 - sum(c[:n5]) / n5
    srow["fluct_rms"] = (sum((x - sum(c) / len(c)) ** 2 for x in c) / len(c)) ** 0.5
with open(os.path.join(a.out, "drift_summary.csv"), "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(summary[0]))
    w.writeheader()
    w.writerows(summary)
for srow in summary:
    print(dict(srow))
if a.update_docs:
    dp = os.path.join(top, "docs", "Howto_stability.rst")
    doc = open(dp).read()
    for srow in summary:
        vals = "".join(f"     - {float(srow[k]):.2g}\n" for k in ("closure_max", "drift_of_mean", "fluct_rms",
                                                                 "q_norm_err_max", "ptr_norm_err_max"))
        doc = re.sub(r"(^   \* - " + srow["damping"] + r"\n)((?:     - .*\n){5})", lambda m: m.group(1) + vals, doc,
                     flags=re.M)
    open(dp, "w").write(doc)

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.exit(0)
fig, ax = plt.subplots(2, 2, figsize=(10, 7), sharex=True)
for d in variants:
    r = [x for x in rows if x["damping"] == d]
    s = [x["step"] for x in r]
    ax[0][0].plot(s, [x["closure_rel"] for x in r], label=f"damping {d}")
    ax[0][1].plot(s, [x["E_kin"] / r[0]["E_kin"] for x in r], label=f"damping {d}")
    ax[1][0].semilogy(s, [max(x["q_norm_err"], 1e-18) for x in r], label=f"damping {d}")
    ax[1][1].semilogy(s, [max(x["ptr_norm_err"], 1e-18) for x in r], label=f"damping {d}")
ax[0][0].set_ylabel("(E_total - E_total(0)) / E_kin(0)")
ax[0][1].set_ylabel("E_kin / E_kin(0)")
ax[1][0].set_ylabel("max | |q| - 1 |")
ax[1][1].set_ylabel("max | |n| - 1 |")
for x in ax[1]:
    x.set_xlabel("step")
ax[0][0].legend()
fig.suptitle(f"{summary[0]['atoms']}-monomer BPCA, silicate 0.6 um, dt = T_shortest/{a.div:g}")
fig.tight_layout()
fig.savefig(os.path.join(a.out, "drift.png"), dpi=110)
