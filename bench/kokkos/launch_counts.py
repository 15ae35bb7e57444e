#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
"""Kokkos launches, deep copies, fences and DualView syncs per step of a Kokkos run (issue 16, item 3: the fixed
cost per step of small scenes), per style, on non-output and on output steps, from the Kokkos Tools library
kp_trace.cpp (built here with $CXX unless --kp-trace gives it).

Three runs of the same scene (default bam1, scenes.py), each in its own lmp process (kp_trace writes at
Kokkos::finalize):
  A  'thermo 0', run S1 steps        B  'thermo 0', run S2 steps        C  'thermo K', run S2 steps
so that per non-output step = (B - A) / (S2 - S1) and per output step = that + (C - B) / (S2/K - 1) (A and B end
on their only output step, C has S2/K of them).  Setups cancel.  Neighbor list builds in the window are reported
(neigh_builds_*): where A, B and C differ in builds, the rows include the builds' share.

An event belongs to the style whose profiling region is open (DUSTAGG's kk styles push one around their per-step
work), else to the style of its kernel or view label, else to that of the last kernel launched before it.  Kokkos
is asked not to fence around every kernel for the tool (KP_TRACE_NO_GLOBAL_FENCE=1), so the fences counted are
the program's.  'dualview_sync_calls' counts DualView::sync calls where host and device share memory (OpenMP,
Serial), where Kokkos fences after each; on a GPU none of these fence, and 'dualview_sync_h2d/d2h' count the
syncs that copied (reported by Kokkos only where the memories differ).

  python3 bench/kokkos/launch_counts.py --lmp lmp --plugin dustaggplugin.so --out launch_counts.csv \\
      [--label after] [--append] [--n 2e4] [--steps 400 --short 100 --every 50] \\
      -- -k on g 1 -sf kk -pk kokkos neigh half newton off

The LAMMPS command-line arguments follow '--' (default: OpenMP, one thread)."""
import argparse, collections, csv, os, re, shlex, subprocess, sys, tempfile

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
from scenes import bam1_build_commands, bam1_commands, scene_commands  # noqa: E402

ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("--lmp", required=True)
ap.add_argument("--plugin", required=True)
ap.add_argument("--kp-trace", help="a built kp_trace.so (default: build bench/kokkos/kp_trace.cpp with $CXX)")
ap.add_argument("--out", required=True, help="CSV file")
ap.add_argument("--append", action="store_true", help="add the rows to --out")
ap.add_argument("--label", default="", help="label column, e.g. before / after")
ap.add_argument("--scene", default="bam1", choices=("bam1", "porous", "dense"))
ap.add_argument("--style", default="dust", choices=("dust", "dust_normal"))
ap.add_argument("--n", type=float, default=2e4, help="monomers (bam1: two aggregates of n/2)")
ap.add_argument("--short", type=int, default=100, help="S1")
ap.add_argument("--steps", type=int, default=400, help="S2")
ap.add_argument("--every", type=int, default=50, help="K, thermo interval of run C (S2 a multiple of K)")
ap.add_argument("--thermo", default="step atoms pe ke", help="thermo_style custom keywords")
ap.add_argument("--extra", default="", help="LAMMPS commands before the runs, separated by ';'")
ap.add_argument("--data-dir", default=os.environ.get("BAM1_DATA_DIR", "/tmp/bam1_data"))
ap.add_argument("--raw", help="keep the kp_trace reports and logs in this folder")
ap.add_argument("lmp_args", nargs=argparse.REMAINDER, help="after '--': the LAMMPS command-line arguments")
args = ap.parse_args()
lmp_args = [a for a in args.lmp_args if a != "--"] or "-k on t 1 -sf kk -pk kokkos neigh half newton off".split()
if args.steps % args.every or args.steps // args.every < 2 or args.short >= args.steps:
    raise SystemExit("need S1 < S2 and S2 a multiple of K with S2/K >= 2")

# style of an event: profiling regions of DUSTAGG's kk styles, then kernel names / view labels (first match)
STYLES = [("pair dust/jkr/kk", r"dust/jkr/kk|PairDustJKRKokkos|DustKK::Pair"),
          ("fix dust/orient/kk", r"dust/orient/kk|FixDustOrientKokkos"),
          ("fix wall/dust/kk", r"wall/dust/kk|FixWallDustKokkos|DustKK::Wall"),
          ("fix nve/sphere/kk", r"FixNVESphere"),
          ("neigh history", r"FixNeighHistory|neighbor_history|fix_neigh_history"),
          ("neighbor", r"Neighbor|NPair|NBin|NStencil|NeighBond|neighlist|neigh:|neighbor:"),
          ("comm", r"CommKokkos|comm:|comm::|AtomVec.*Pack|AtomVec.*Unpack|BuildBorderlist|BuildExchangeList"),
          ("force clear (Verlet)", r"^for: Zero<|VerletKokkos|f_merge"),
          ("computes (thermo)", r"Compute|coord/atom"),
          ("domain", r"Domain")]


def style_of(text):
    for name, rx in STYLES:
        if re.search(rx, text):
            return name
    return None


def classify(cat, ctx, name):
    if not ctx.startswith("after:"):
        s = style_of(ctx)          # an open region
        if s:
            return s
    s = style_of(name) if cat in ("kernel", "deep_copy", "dualview_sync", "dualview_modify") else None
    if s:
        return s
    return (style_of(ctx[len("after:"):]) if ctx.startswith("after:") else None) or "other (LAMMPS)"


def column(cat, name):
    """the CSV column an event counts in (None: not counted)"""
    if cat == "kernel":
        return "launches_for" if name.startswith("for:") else "launches_reduce" if name.startswith("reduce:") \
            else "launches_scan"
    if cat == "deep_copy":
        dst, src = (x.strip() for x in name.split(" : ")[0].split("<-"))
        dh, sh = ("Host" in dst), ("Host" in src)    # Host, CudaHostPinned, ... against Cuda, CudaUVM, HIP, ...
        if dst == src or (dh and sh):
            return "deep_copies_same_space"
        return "deep_copies_d2h" if dh and not sh else "deep_copies_h2d" if sh and not dh else "deep_copies_d2d"
    if cat == "fence":
        if "Kokkos Profile Tool Fence" in name:
            return None
        return "dualview_sync_calls" if "fence after syncing DualView" in name else "fences"
    if cat == "dualview_sync":
        return "dualview_sync_h2d" if name.startswith("device <-") else "dualview_sync_d2h"
    if cat == "dualview_modify":
        return None
    return None


COLS = ["launches_for", "launches_reduce", "launches_scan", "deep_copies_h2d", "deep_copies_d2h", "deep_copies_d2d",
        "deep_copies_same_space", "fences", "dualview_sync_h2d", "dualview_sync_d2h", "dualview_sync_calls"]


def kp_trace_lib(tmp):
    if args.kp_trace:
        return os.path.abspath(args.kp_trace)
    so = os.path.join(tmp, "kp_trace.so")
    cxx = os.environ.get("CXX", "g++")
    subprocess.run([cxx, "-O2", "-shared", "-fPIC", "-o", so, os.path.join(here, "kp_trace.cpp")], check=True)
    return so


def bam1_data(n):
    fn = os.path.join(args.data_dir, f"bam1_{int(n)}.data")
    if not os.path.exists(fn):
        os.makedirs(args.data_dir, exist_ok=True)
        with tempfile.TemporaryDirectory() as tmp:
            with open(os.path.join(tmp, "in.build"), "w") as f:
                f.write("\n".join(bam1_build_commands(n, args.plugin, fn)) + "\n")
            p = subprocess.run([args.lmp, "-in", "in.build", "-log", "none"], cwd=tmp, capture_output=True, text=True)
            if p.returncode != 0 or not os.path.exists(fn):
                raise SystemExit(f"building the bam1 scene of {n:g} failed:\n{p.stdout[-1500:]}\n{p.stderr[-800:]}")
    return fn


def scene():
    if args.scene == "bam1":
        s = bam1_commands(args.n, args.style, args.plugin, bam1_data(args.n))
    else:
        s = scene_commands(args.scene, args.n, args.style, args.plugin)
    return s + [c.strip() for c in args.extra.split(";") if c.strip()] + [f"thermo_style custom {args.thermo}"]


def trace(tmp, lib, tag, thermo, steps):
    inp = os.path.join(tmp, f"in.{tag}")
    with open(inp, "w") as f:
        f.write("\n".join(scene() + [f"thermo {thermo}", f"run {steps}"]) + "\n")
    csv_out, txt_out = os.path.join(tmp, f"trace_{tag}.csv"), os.path.join(tmp, f"trace_{tag}.txt")
    env = dict(os.environ, KOKKOS_TOOLS_LIBS=lib, KP_TRACE_CSV=csv_out, KP_TRACE_OUT=txt_out,
               KP_TRACE_NO_GLOBAL_FENCE="1")
    env.setdefault("OMP_PROC_BIND", "false")
    log = os.path.join(tmp, f"log.{tag}")
    p = subprocess.run([args.lmp] + lmp_args + ["-in", inp, "-log", log, "-screen", "none"], cwd=tmp,
                       capture_output=True, text=True, env=env)
    if p.returncode != 0 or not os.path.exists(csv_out):
        raise SystemExit(f"run {tag} failed ({p.returncode}):\n{p.stdout[-1500:]}\n{p.stderr[-1500:]}"
                         + (open(log).read()[-2000:] if os.path.exists(log) else ""))
    counts = collections.Counter()
    with open(csv_out) as f:
        for r in csv.DictReader(f):
            col = column(r["category"], r["name"])
            if col:
                counts[(classify(r["category"], r["context"], r["name"]), col)] += int(r["count"])
    builds = re.findall(r"Neighbor list builds = (\d+)", open(log).read())
    return counts, int(builds[-1]) if builds else -1


with tempfile.TemporaryDirectory() as tmp:
    work = os.path.abspath(args.raw) if args.raw else tmp
    os.makedirs(work, exist_ok=True)
    lib = kp_trace_lib(work)
    S1, S2, K = args.short, args.steps, args.every
    a, ba = trace(work, lib, "A", 0, S1)
    b, bb = trace(work, lib, "B", 0, S2)
    c, bc = trace(work, lib, "C", K, S2)

if ba != bb or bb != bc:
    print(f"note: neighbor list builds differ (A {ba}, B {bb}, C {bc}): the counts include the builds' share",
          file=sys.stderr)
styles = sorted({s for s, _ in set(a) | set(b) | set(c)})
rows = []
n_out = S2 // K - 1
for kind in ("non_output", "output"):
    for st in styles + ["all"]:
        row = {"label": args.label, "lmp_args": " ".join(lmp_args), "scene": args.scene, "style_set": args.style,
               "n": int(args.n), "steps": f"{S1}/{S2}/every {K}", "neigh_builds_A_B_C": f"{ba}/{bb}/{bc}",
               "step_kind": kind, "style": st}
        for col in COLS:
            def get(d):
                return sum(v for (s, cc), v in d.items() if cc == col and (st == "all" or s == st))
            per = (get(b) - get(a)) / (S2 - S1)
            if kind == "output":
                per += (get(c) - get(b)) / n_out
            row[col] = round(per, 3)
        if st != "all" and not any(row[col] for col in COLS):
            continue
        rows.append(row)

fields = list(rows[0].keys())
mode = "a" if args.append and os.path.exists(args.out) else "w"
with open(args.out, mode, newline="") as f:
    w = csv.DictWriter(f, fieldnames=fields)
    if mode == "w":
        w.writeheader()
    w.writerows(rows)
short = ["launches_for", "launches_reduce", "deep_copies_h2d", "deep_copies_d2h", "deep_copies_same_space", "fences",
         "dualview_sync_h2d", "dualview_sync_d2h", "dualview_sync_calls"]
print(f"{'step':10s} {'style':22s} " + " ".join(f"{c[:14]:>14s}" for c in short))
for r in rows:
    print(f"{r['step_kind']:10s} {r['style']:22s} " + " ".join(f"{r[c]:14g}" for c in short))
print(f"wrote {args.out} ({len(rows)} rows; neighbor builds A/B/C {ba}/{bb}/{bc})")
