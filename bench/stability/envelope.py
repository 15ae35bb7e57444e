#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
"""Stability envelope of pair dust/jkr (issue 15, item 4b): oblique collisions (impact parameter 0.5 (r1 + r2)) of
two silicate_seizinger2012 monomers, r_s = 0.6 micron and ratio * r_s, all channels inelastic, no damping, over
  dt = T_shortest/div, div = 200 ... 1 (T_shortest from compute dust/scales, column 22: the pair style's own period)
  x relative speed v = 0.1 ... 100 m/s  x  radius ratio 1 ... 10.
Each cell runs the approach and 100 T_shortest of contact/separation (in.cell) and records
  energy error = max_t |E_total(t) - E_total(0)| / E_kin(0)   (compute dust/energy: kinetic + elastic + book)
and the first failure: a DUSTAGG error stopping the run (unresolved break, deep overlap, non-finite state, a contact
that left the neighbor list in one step), a NaN,
lost atoms (LAMMPS error), or an energy error above --emax (default 1e-2).
All cells run in one LAMMPS process ('clear' between cells); after an error the batch restarts at the next cell.
Writes envelope.csv, envelope.png and envelope_table.rst (the docs table) into --out (default
bench/stability/results).

  /usr/bin/python3 bench/stability/envelope.py --plugin build/dustaggplugin.so [--lmp LMP] [--quick]
"""
import argparse, csv, math, os, re, resource, subprocess, sys, tempfile, time

here = os.path.dirname(os.path.abspath(__file__))
top = os.path.dirname(os.path.dirname(here))
sys.path.insert(0, os.path.dirname(here))
from benchutil import default_lmp  # noqa: E402


ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("--plugin", required=True, help="path of dustaggplugin.so")
ap.add_argument("--lmp", default=os.environ.get("LMP") or default_lmp())
ap.add_argument("--divs", default="200,100,50,20,10,5,2,1", help="dt = T_shortest/div")
ap.add_argument("--speeds", default="0.1,1,10,30,100", help="relative impact speeds (m/s)")
ap.add_argument("--ratios", default="1,2,5,10", help="radius ratios r_large/r_small")
ap.add_argument("--rs", type=float, default=6e-7, help="small radius (m)")
ap.add_argument("--b", type=float, default=0.5, help="impact parameter / (r1 + r2)")
ap.add_argument("--emax", type=float, default=1e-2, help="energy error counted as a failure")
ap.add_argument("--quick", action="store_true", help="a 2 x 2 x 2 subset (a smoke test of the driver)")
ap.add_argument("--out", default=os.path.join(here, "results"))
ap.add_argument("--update-docs", action="store_true",
                help="replace the table of docs/Howto_stability.rst by the new one (then check its text: "
                     "ctest -R docs_stability_record)")
a = ap.parse_args()
if a.quick:
    a.divs, a.speeds, a.ratios = "50,2", "1,100", "1,10"
divs = [float(x) for x in a.divs.split(",")]
speeds = [float(x) for x in a.speeds.split(",")]
ratios = [float(x) for x in a.ratios.split(",")]
os.makedirs(a.out, exist_ok=True)
mat = os.path.join(top, "potentials", "dustagg.materials")
cells = [(r, v, d) for r in ratios for v in speeds for d in divs]

FAILS = [("negative booked energy", "break"), ("overlap by", "overlap"), ("non-finite", "nonfinite"),
         ("left the neighbor cutoff", "skin"), ("Lost atoms", "lost")]


def batch_input(first):
    lines = []
    for k in range(first, len(cells)):
        r, v, d = cells[k]
        # 'clear' drops the styles of a plugin: load it again per cell
        lines += ["clear", f"plugin load {os.path.abspath(a.plugin)}", f'print "CELLSTART {k}"']
        for name, val in (("matfile", mat), ("rs", repr(a.rs)), ("ratio", repr(r)), ("v", repr(v)),
                          ("b", repr(a.b)), ("div", repr(d))):
            lines += [f"variable {name} delete", f"variable {name} string {val}"]
        lines.append(f"include {os.path.join(here, 'in.cell')}")
    return "\n".join(lines) + "\n"


def parse_block(txt):
    """One cell's log text -> dict(T, dt, nsteps, rows, error)."""
    res = dict(T=math.nan, dt=math.nan, nsteps=0, rows=[], error=None, done="CELLDONE" in txt)
    m = re.search(r"^CELL T (\S+) dt (\S+) nsteps (\S+) Ehyst12 (\S+) vstick12 (\S+)", txt, re.M)
    if m:
        res.update(T=float(m.group(1)), dt=float(m.group(2)), nsteps=int(float(m.group(3))),
                   Ehyst=float(m.group(4)), vstick=float(m.group(5)))
    body = txt[m.end():] if m else ""    # the thermo rows of the cell's run (not those of its 'run 0')
    for line in body.splitlines():
        f = line.split()
        if len(f) == 6 and re.fullmatch(r"\d+", f[0]):
            try:
                res["rows"].append([float(x) for x in f])
            except ValueError:
                pass
    for line in txt.splitlines():
        if line.startswith("ERROR"):
            res["error"] = line.strip()
    return res


t0 = time.time()
blocks, first, restarts = {}, 0, 0
while first < len(cells):
    with tempfile.TemporaryDirectory() as tmp:
        inp = os.path.join(tmp, "in.batch")
        open(inp, "w").write(batch_input(first))
        log = os.path.join(tmp, "log")
        p = subprocess.run(["nice", "-n", "10", a.lmp, "-in", inp, "-log", log, "-screen", "none"],
                           stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        txt = open(log).read() if os.path.exists(log) else ""
    with open(os.path.join(a.out, "envelope.log"), "a" if first else "w") as f:
        f.write(txt)
    parts = re.split(r"^CELLSTART (\d+)\s*$", txt, flags=re.M)
    last = first - 1
    for i in range(1, len(parts), 2):
        k = int(parts[i])
        blocks[k] = parse_block(parts[i + 1])
        last = k
    if last < first:    # the batch died before its first cell: report and stop
        sys.exit(f"LAMMPS failed before cell {first}: {p.stderr[-2000:]}\n{txt[-2000:]}")
    if not blocks[last]["done"] and blocks[last]["error"] is None:
        blocks[last]["error"] = "ERROR (process ended: " + (p.stderr.strip().splitlines() or ["?"])[-1] + ")"
    first = last + 1
    restarts += 1
cpu = resource.getrusage(resource.RUSAGE_CHILDREN)
cpu_s = cpu.ru_utime + cpu.ru_stime

rows = []
for k, (r, v, d) in enumerate(cells):
    b = blocks[k]
    data = b["rows"]
    fail, step = "", ""
    eerr = math.nan
    if data:
        e0, k0 = data[0][1], data[0][2]
        errs = [abs(x[1] - e0) / k0 for x in data]
        eerr = max(errs) if all(math.isfinite(x) for x in errs) else math.inf
        if any(not all(math.isfinite(y) for y in x) for x in data):
            fail = "nan"
            step = next(int(x[0]) for x in data if not all(math.isfinite(y) for y in x))
        elif any(x[4] < data[0][4] for x in data):
            fail = "lost"
    if b["error"]:
        msg = b["error"]
        fail = next((code for key, code in FAILS if key in msg), "error")
        m = re.search(r"at step (\d+)", msg)
        step = int(m.group(1)) if m else (int(data[-1][0]) if data else 0)
    # the first failure: an energy error above emax on an earlier (sampled) step than the error comes first
    later = ""
    estep = next((int(x[0]) for x in data if not abs(x[1] - data[0][1]) / data[0][2] <= a.emax), None)
    if estep is not None and (not fail or estep < step):
        later, fail, step = fail, "energy", estep
    contacts = int(data[-1][5]) if data else -1
    rows.append(dict(ratio=r, v=v, div=d, dt=b["dt"], T_shortest=b["T"], nsteps=b["nsteps"],
                     energy_error=eerr, failure=fail, failure_step=step, then=later, contacts_end=contacts,
                     vstick=b.get("vstick", math.nan), error=(b["error"] or "")[:300]))

with open(os.path.join(a.out, "envelope.csv"), "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0]))
    w.writeheader()
    w.writerows(rows)

# the docs table: one row per (ratio, v), one column per div; energy error or the failure
CODE = {"break": "B", "overlap": "O", "nonfinite": "N", "skin": "S", "nan": "NaN", "lost": "L", "energy": "E"}


def cell_text(x):
    if x["failure"]:
        c = "**" + CODE.get(x["failure"], "X") + "**"
        then = CODE.get(x["then"], "X")
        return c + (f" ({x['energy_error']:.1e})" if x["failure"] == "energy" and math.isfinite(x["energy_error"])
                    else "") + (f", then {then}" if x["then"] else "")
    return f"{x['energy_error']:.1e}"


tab = [".. list-table::", "   :header-rows: 1", "", "   * - ratio", "     - *v* (m/s)"]
tab += [f"     - T/{d:g}" for d in divs]
for r in ratios:
    for v in speeds:
        tab.append(f"   * - 1:{r:g}")
        tab.append(f"     - {v:g}")
        for d in divs:
            x = next(y for y in rows if y["ratio"] == r and y["v"] == v and y["div"] == d)
            tab.append(f"     - {cell_text(x)}")
open(os.path.join(a.out, "envelope_table.rst"), "w").write("\n".join(tab) + "\n")
if a.update_docs:
    dp = os.path.join(top, "docs", "Howto_stability.rst")
    doc = open(dp).read()
    anchor = ".. _howto-stability-table:\n\n"
    i = doc.index(anchor) + len(anchor)
    j = doc.index("\n**Reading the table.**", i)
    open(dp, "w").write(doc[:i] + "\n".join(tab) + "\n" + doc[j:])

nf = sum(1 for x in rows if x["failure"])
print(f"{len(rows)} cells, {nf} failed, {restarts} LAMMPS processes, CPU {cpu_s:.1f} s, wall {time.time() - t0:.0f} s")
with open(os.path.join(a.out, "envelope_cost.txt"), "w") as f:
    f.write(f"cells {len(rows)} failed {nf} lammps_processes {restarts} cpu_s {cpu_s:.1f} "
            f"wall_s {time.time() - t0:.0f}\n")

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
except ImportError:
    sys.exit(0)
ylab = [f"1:{r:g}, {v:g} m/s" for r in ratios for v in speeds]
Z = np.full((len(ylab), len(divs)), np.nan)
for i, (r, v) in enumerate([(r, v) for r in ratios for v in speeds]):
    for j, d in enumerate(divs):
        x = next(y for y in rows if y["ratio"] == r and y["v"] == v and y["div"] == d)
        e = x["energy_error"]
        Z[i, j] = math.log10(max(e, 1e-16)) if (math.isfinite(e) and not x["failure"]) else np.nan
fig, ax = plt.subplots(figsize=(8, 0.32 * len(ylab) + 1.8))
cmap = matplotlib.colormaps["viridis"].copy()
cmap.set_bad("lightgray")    # failed cells: grey with the failure's letter
im = ax.imshow(np.ma.masked_invalid(Z), aspect="auto", cmap=cmap, vmin=-6, vmax=-1)
for i, (r, v) in enumerate([(r, v) for r in ratios for v in speeds]):
    for j, d in enumerate(divs):
        x = next(y for y in rows if y["ratio"] == r and y["v"] == v and y["div"] == d)
        if x["failure"]:
            ax.text(j, i, CODE.get(x["failure"], "X"), ha="center", va="center", color="red",
                    fontsize=9, fontweight="bold")
ax.set_xticks(range(len(divs)), [f"T/{d:g}" for d in divs])
ax.set_yticks(range(len(ylab)), ylab, fontsize=8)
ax.set_xlabel("time step (T = T_shortest of compute dust/scales)")
ax.set_title(f"max |E_total - E_total(0)| / E_kin(0), log10; failures (grey): B unresolved break, O overlap,\n"
             f"N non-finite, S contact left the list in one step, L lost atoms, E energy error > {a.emax:g}",
             fontsize=9)
fig.colorbar(im, ax=ax, label="log10 energy error")
fig.tight_layout()
fig.savefig(os.path.join(a.out, "envelope.png"), dpi=110)
