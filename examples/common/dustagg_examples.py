# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
"""What the examples' Python scripts share (plot.py, run.py), one definition each.  A script of examples/NAME/
imports it with

    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
    import dustagg_examples as dx

(an example copied elsewhere needs examples/common copied next to it)."""
import csv
import math
import os
import shlex
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor

HERE = os.path.dirname(os.path.abspath(__file__))
EXAMPLES = os.path.dirname(HERE)
TOP = os.path.dirname(EXAMPLES)

# ---- literature fits ----------------------------------------------------------------------------------------------

# the static compression fit of Guettler et al. 2009 (ApJ 701, 130) as used by Geretshauser et al. 2010 (A&A 513,
# A58), measured on RBD SiO2 cakes pressed slowly by a piston
PM, DELTA, PHI1, PHI2 = 13.0e3, 0.58, 0.12, 0.58


def guettler(phi):
    """Sigma(phi) = p_m [(phi2 - phi1)/(phi2 - phi) - 1]^(Delta ln 10) [Pa]; NaN outside phi1 < phi < phi2."""
    return PM * ((PHI2 - PHI1) / (PHI2 - phi) - 1.0) ** (DELTA * math.log(10.0)) if PHI1 < phi < PHI2 else float("nan")


# ---- reading what the decks write ---------------------------------------------------------------------------------

def tagged(text, tag):
    """Key-value pairs of the last line of TEXT starting with 'TAG:' ('TAG: key value key value ...')."""
    lines = [l for l in text.splitlines() if l.startswith(tag + ":")]
    if not lines:
        raise RuntimeError(f"no {tag}: line in the LAMMPS log")
    tok = lines[-1].split(":", 1)[1].split()
    return {tok[k]: tok[k + 1] for k in range(0, len(tok) - 1, 2)}


def results(path):
    """Key-value pairs of every 'RESULT:' line of a LAMMPS log (later lines override earlier ones)."""
    out = {}
    for line in open(path):
        w = line.split()
        if w and w[0] == "RESULT:":
            out.update(dict(zip(w[1::2], w[2::2])))
    return out


def data_lines(path):
    """The words of each data line of a deck's output file (comment lines '#...' and blank lines left out)."""
    with open(path) as f:
        return [line.split() for line in f if line.strip() and not line.startswith("#")]


def read_series(path, tag, columns, what):
    """A time series of a deck: the key-value header line '# TAG key value ...' and whitespace-separated rows of
    COLUMNS; returns (header dict, column name -> list).  WHAT names the series in the error message."""
    meta, rows = {}, []
    with open(path) as f:
        for line in f:
            if line.startswith("# " + tag):
                words = line.split()[2:]
                meta = {k: float(v) for k, v in zip(words[0::2], words[1::2])}
            elif line.startswith("#") or not line.strip():
                continue
            else:
                rows.append([float(x) for x in line.split()])
    if not meta or not rows:
        sys.exit(f"plot.py: {path} is not {what} time series (header or data missing)")
    return meta, {name: [r[k] for r in rows] for k, name in enumerate(columns)}


# ---- writing ------------------------------------------------------------------------------------------------------

ROW_HEADER = ["experiment", "quantity", "measured", "reference", "tolerance", "source", "pass"]


def write_rows(path, rows, who="plot.py"):
    """The checked numbers as rows of the validation report (ROW_HEADER); WHO: the script named in the message."""
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(ROW_HEADER)
        w.writerows(rows)
    print(f"{who}: wrote {path} ({len(rows)} rows)")


def write_table(path, rows):
    """A list of dicts (one per run, same keys) as CSV, floats to 6 significant digits."""
    keys = list(rows[0].keys())
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{r[k]:.6g}" if isinstance(r[k], float) else r[k]) for k in keys})


def save_png(fig, folder, name, wrote):
    """FIG as FOLDER/NAME (120 dpi, tight layout); prints 'plot.py: wrote PNG' and WROTE (the other outputs)."""
    fig.tight_layout()
    png = os.path.join(folder, name)
    fig.savefig(png, dpi=120)
    print(f"plot.py: wrote {png}{wrote}")
    return png


def plot_args(doc, png_help=None):
    """The command line the RBD plot scripts share: OUTDIR, --png DIR (default OUTDIR), --rows FILE (report rows);
    the caller adds its own options."""
    import argparse
    ap = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out")
    ap.add_argument("--png", default=None, help=png_help)
    ap.add_argument("--rows", default=None)
    return ap


def pyplot():
    """matplotlib.pyplot on the file-only Agg backend."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


# ---- compression_uni and compression_omni -------------------------------------------------------------------------

LINTHRESH = 1.0e3    # Pa: the symlog axis is linear below 1 kPa, so zero and small tensile pressures stay visible


def read_compression(out, speeds, columns):
    """The compress_vSPEED.dat of each speed: rows of step, phi, then the pressures named by COLUMNS."""
    rows = []
    for v in speeds:
        for w in data_lines(os.path.join(out, f"compress_v{v}.dat")):
            if len(w) != 2 + len(columns):
                sys.exit(f"plot.py: compress_v{v}.dat: {len(w)} columns, expected step, phi, {', '.join(columns)}")
            row = {"vwall": float(v), "step": int(w[0]), "phi": float(w[1])}
            row.update({c: float(x) for c, x in zip(columns, w[2:])})
            rows.append(row)
    return rows


def transient_end(p):
    """Index of the first row after the impact transient (P: the pressures of one speed, in time order; row 0 is
    the start): the spike (the first interval with p > 0), then its decay and any intervals out of contact
    (p <= 0), up to the first interval with p > 0 that the next one does not undercut."""
    k = 1
    while k < len(p) and p[k] <= 0.0:
        k += 1
    k += 1
    while k + 1 < len(p) and (p[k] <= 0.0 or p[k + 1] < p[k]):
        k += 1
    return min(k, len(p))


def compression_plot(out, speeds, columns, key, walls, ylabel, title, reference=None):
    """compression.csv and compression.png of a lattice compression (compression_uni, compression_omni): the
    pressure KEY (one of COLUMNS) against phi, one curve per wall speed, REFERENCE: (phis, pressures, label) of a
    literature curve, or None.

    Every output interval is plotted, zero and negative (tensile) pressures included, on a symmetric-log axis
    (linear within +-LINTHRESH). The impact transient is drawn in grey (WALLS: 'wall' or 'walls', for its legend):
    the first interval holds the spike of the wall hitting the resting sample; at the higher speeds the wall then
    kicks the top monomers ahead of it and runs out of contact (p = 0) until it catches up; the spike decays over a
    few intervals. The transient ends at the first interval after the spike with p > 0 that the next interval does
    not undercut (the end of the spike's decay and of any contact loss); compression.csv marks its rows."""
    rows = read_compression(out, speeds, columns)
    ends = {}
    for v in speeds:
        d = [r for r in rows if r["vwall"] == float(v)]
        ends[float(v)] = transient_end([r[key] for r in d])
        for k, r in enumerate(d):
            r["transient"] = int(k < ends[float(v)])
    with open(os.path.join(out, "compression.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)

    plt = pyplot()
    fig, ax = plt.subplots(figsize=(7.0, 5.0))
    for c, v in enumerate(speeds):
        d = [r for r in rows if r["vwall"] == float(v)]
        e = ends[float(v)]
        ax.plot([r["phi"] for r in d[:e + 1]], [r[key] for r in d[:e + 1]], ".-", color="0.7", ms=3, lw=0.6)
        ax.plot([r["phi"] for r in d[e:]], [r[key] for r in d[e:]], ".-", color=f"C{c}", ms=3, lw=0.8,
                label=f"DUSTAGG, wall {v} m/s")
        neg = sum(1 for r in d[e:] if r[key] < 0.0)
        print(f"plot.py: {v} m/s: transient {e} of {len(d)} intervals (to phi = {d[min(e, len(d) - 1)]['phi']:.3f}),"
              f" {neg} tensile intervals after it, final p = {d[-1][key]:.3e} Pa")
    ax.plot([], [], ".-", color="0.7", label=f"impact transient (spike and its decay, {walls} out of contact)")
    if reference:
        ax.plot(reference[0], reference[1], "k--", lw=1.0, label=reference[2])
    ax.axhline(0.0, color="k", lw=0.5)
    ax.set_yscale("symlog", linthresh=LINTHRESH, linscale=0.5)
    pmin, pmax = min(r[key] for r in rows), max(r[key] for r in rows)
    ax.set_ylim(bottom=min(-LINTHRESH, 3.0 * pmin), top=3.0 * pmax)
    ax.set_yticks([t for t in ax.get_yticks() if abs(t) >= LINTHRESH or t == 0.0])
    ax.set_ylim(bottom=min(-LINTHRESH, 3.0 * pmin), top=3.0 * pmax)
    ax.set_xlabel("filling factor φ (walls' box)")
    ax.set_ylabel(f"{ylabel} [Pa] (linear within ±{LINTHRESH:g})")
    ax.set_title(title, fontsize=10)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "compression.png"), dpi=120)
    print("plot.py: wrote compression.png and compression.csv")


# ---- run.py drivers (collision_map, stock_comparison) -------------------------------------------------------------

def collision_args(doc, speeds, b, full):
    """The command line the collision drivers share (their own options added by the caller): SPEEDS and B the
    default impact speeds and parameters, FULL the help of --full."""
    import argparse
    ap = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default="out")
    ap.add_argument("--N", type=int, default=100)
    ap.add_argument("--speeds", default=speeds)
    ap.add_argument("--b", default=b)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--material", default="quartz_wada2007")
    ap.add_argument("--r", default="1.0e-7")
    ap.add_argument("--tcross", default="1.5")
    ap.add_argument("--jobs", type=int, default=2, help="runs at a time (default 2)")
    ap.add_argument("--np", type=int, default=1, help="MPI ranks per run")
    ap.add_argument("--full", action="store_true", help=full)
    return ap


def lammps_env():
    """The environment of the runs: LAMMPS_POTENTIALS (default: potentials/ of this checkout, where it exists) and
    LAMMPS_PLUGIN_PATH (default: the folder of PLUGIN); exits when either stays unset."""
    env = dict(os.environ)
    if not env.get("LAMMPS_POTENTIALS") and os.path.isfile(os.path.join(TOP, "potentials", "dustagg.materials")):
        env["LAMMPS_POTENTIALS"] = os.path.join(TOP, "potentials")
    if not env.get("LAMMPS_PLUGIN_PATH") and env.get("PLUGIN"):
        env["LAMMPS_PLUGIN_PATH"] = os.path.dirname(os.path.abspath(env["PLUGIN"]))
    for k in ("LAMMPS_POTENTIALS", "LAMMPS_PLUGIN_PATH"):
        if not env.get(k):
            sys.exit(f"run.py: set {k} (see README.md)")
    return env


def lammps(deck, args, env, cwd, log, np_=1):
    """Runs $LMP (default lmp; through mpirun with NP_ > 1 ranks) on DECK with -var K V for each of ARGS, in CWD,
    logging to LOG; returns (the log's text, wall seconds).  A failed run raises RuntimeError with its last ERROR."""
    cmd = shlex.split(os.environ.get("LMP", "lmp"))
    if np_ > 1:
        root = ["--allow-run-as-root"] if os.geteuid() == 0 else []
        cmd = ["mpirun", "--oversubscribe"] + root + ["-np", str(np_)] + cmd
    cmd += ["-in", deck, "-log", log, "-screen", "none"]
    for k, v in args.items():
        cmd += ["-var", k, str(v)]
    t0 = time.time()
    p = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True)
    text = open(os.path.join(cwd, log)).read() if os.path.exists(os.path.join(cwd, log)) else ""
    if p.returncode != 0:
        err = [l for l in (text + p.stdout + p.stderr).splitlines() if "ERROR" in l]
        raise RuntimeError(f"LAMMPS failed ({' '.join(cmd)}): {err[-1] if err else p.stderr[-500:]}")
    return text, time.time() - t0


def run_jobs(one, jobs, workers):
    """one(job) for every job, WORKERS at a time (threads: each job waits on its own LAMMPS process), in order."""
    with ThreadPoolExecutor(max_workers=max(1, workers)) as ex:
        return list(ex.map(one, jobs))


def aggregate_collision_plot():
    """examples/aggregate_collision/plot.py as a module: its classify() and read_dump() are the one definition of
    the outcome classes."""
    import importlib.util
    path = os.path.join(EXAMPLES, "aggregate_collision", "plot.py")
    spec = importlib.util.spec_from_file_location("aggregate_collision_plot", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod
