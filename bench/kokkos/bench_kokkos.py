#!/usr/bin/env python3
"""Throughput of pair dust/jkr/kk (+ fix dust/orient/kk, fix nve/sphere/kk) on one GPU against stock
gran/hooke/history/kk on the same particle set, and against the CPU dust/jkr (issue 5).  Scenes, N = 1e4 .. 1e7:

  dense   relaxed simple cubic packing at the JKR equilibrium spacing, periodic: every listed pair touches
          (coordination 6)
  porous  two spheres cut from a diamond lattice at the equilibrium spacing (coordination 4, filling factor 0.34)
          colliding head-on at 2 m/s

Styles: dust (all channels inelastic), dust_normal (rolling, sliding, twisting no), hooke (gran/hooke/history/kk,
the only stock granular Kokkos style), cpu (dust/jkr, the CPU style on one core, N <= --cpu-max).
Every run reports the loop time (throughput runs) and, with CUDA_LAUNCH_BLOCKING=1 (breakdown runs, so that GPU
time is booked where it is spent), the LAMMPS timing breakdown Pair / Neigh / Comm / Modify / Output / Other.

  LMP=lmp PLUGIN=dustaggplugin.so python3 bench/kokkos/bench_kokkos.py --out DIR [--sizes 1e4,1e5] [--gpu-args ...]

Writes bench_kokkos.csv; plot_kokkos.py makes the PNG from it."""
import argparse, csv, math, os, re, subprocess, sys, tempfile, time

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(os.path.dirname(here))
ap = argparse.ArgumentParser()
ap.add_argument("--out", default=os.environ.get("OUT", "."))
ap.add_argument("--sizes", default="1e4,3e4,1e5,3e5,1e6,3e6,1e7")
ap.add_argument("--scenes", default="dense,porous")
ap.add_argument("--styles", default="dust,dust_normal,hooke,cpu")
ap.add_argument("--gpu-args", default="-k on g 1 -sf kk -pk kokkos neigh half newton off")
ap.add_argument("--cpu-max", type=float, default=1e5)
ap.add_argument("--work", type=float, default=3e8, help="atom-steps per GPU throughput run")
ap.add_argument("--breakdown", default="dust,dust_normal,hooke", help="styles that also get a CUDA_LAUNCH_BLOCKING=1 run")
ap.add_argument("--tag", default="", help="CSV name bench_kokkos<tag>.csv")
ap.add_argument("--throughput", default="dust,dust_normal,hooke,cpu", help="styles that get a throughput run")
ap.add_argument("--write-input", nargs=5, metavar=("SCENE", "N", "STYLE", "STEPS", "FILE"),
                help="only write that input (e.g. for ncu) and exit")
args = ap.parse_args()
lmp, plugin = os.environ["LMP"], os.environ["PLUGIN"]
mat = os.path.join(root, "potentials", "dustagg.materials")

# the ice monomers of the tests (ice.py)
sys.path.insert(0, here)
from ice import r, rho, delta0, k_n, v_stick, dt, a  # noqa: E402


def input_text(scene, n, style, steps):
    s = [f"plugin load {plugin}", "units si", "atom_style sphere", "atom_modify map array", "newton off",
         "comm_modify vel yes"]
    if scene == "dense":
        m = max(2, round(n ** (1.0 / 3.0)))
        s += ["boundary p p p", f"lattice sc {a!r}", f"region box block 0 {m} 0 {m} 0 {m}", "create_box 1 box",
              "create_atoms 1 box"]
    else:
        ad = 4.0 * a / math.sqrt(3.0)              # diamond: nearest neighbours at a
        rs = (0.5 * n / (8.0 / ad ** 3) / (4.0 / 3.0 * math.pi)) ** (1.0 / 3.0)
        gap = 0.5 * a
        L = 2.0 * rs + 2.0 * a
        s += ["boundary s s s", f"lattice diamond {ad!r}",
              f"region box block {-2*L!r} {2*L!r} {-L!r} {L!r} {-L!r} {L!r} units box", "create_box 1 box",
              f"region s1 sphere {-rs-gap!r} 0 0 {rs!r} units box", f"region s2 sphere {rs+gap!r} 0 0 {rs!r} units box",
              "create_atoms 1 region s1", "create_atoms 1 region s2",
              f"group g1 region s1", f"group g2 region s2"]
    s += [f"set type 1 diameter {2*r!r}", f"set type 1 density {rho!r}"]
    if scene == "dense":
        s += ["velocity all create 300 4928 loop geom"]
    else:
        s += ["velocity g1 set 1.0 0 0 units box", "velocity g2 set -1.0 0 0 units box"]
    if style in ("dust", "dust_normal", "cpu"):
        opts = "" if style != "dust_normal" else " rolling no sliding no twisting no"
        s += [f"pair_style dust/jkr{opts}", f"pair_coeff * * {mat} ice_wada2007"]
    else:
        # linear spring of the JKR stiffness, tangential 2/7 of it, no damping, friction 0.5
        s += [f"pair_style gran/hooke/history {k_n!r} {2.0/7.0*k_n!r} 0.0 0.0 0.5 0", "pair_coeff * *"]
    s += ["neighbor 2e-8 bin", "neigh_modify delay 0 every 1 check yes", "fix nve all nve/sphere"]
    if style in ("dust", "cpu"):
        s += ["fix q all dust/orient"]
    s += [f"timestep {dt!r}", f"compute cn all coord/atom cutoff {2*r!r}", "compute nc all reduce sum c_cn",
          "thermo_style custom step atoms c_nc", f"thermo {steps}", "run 0 post no", f"run {steps}"]
    return "\n".join(s) + "\n"


def parse(out):
    # the last run (the first is 'run 0')
    loop = re.findall(r"Loop time of ([0-9.eE+-]+) on \d+ procs for (\d+) steps with (\d+) atoms", out)[-1]
    res = {"loop_s": float(loop[0]), "steps": int(loop[1]), "natoms": int(loop[2])}
    # the timing breakdown of the last run: "Section | min | avg | max | %varavg | %total" (Other: avg only)
    for sec in ("Pair", "Neigh", "Comm", "Modify", "Output", "Other"):
        lines = re.findall(rf"^{sec}\s*\|.*$", out, re.M)
        try:
            res[sec.lower() + "_s"] = float(lines[-1].split("|")[2])
        except (IndexError, ValueError):
            res[sec.lower() + "_s"] = float("nan")
    # thermo line of step 0 ('run 0'): step atoms c_nc (sum of coordination = 2 x contacts).  Step 0, because
    # compute coord/atom/kk is unreliable later with Kokkos device communication (it gave 0 after some runs and
    # differs by ~2 % with 'comm device' even for stock styles on the CPU); the scenes keep their contacts.
    th = re.findall(r"^\s*(\d+)\s+(\d+)\s+([0-9.eE+-]+)\s*$", out, re.M)
    res["contacts"] = float(th[0][2]) / 2.0 if th else float("nan")
    return res


if args.write_input:
    sc, n, st, steps, fn = args.write_input
    with open(fn, "w") as f:
        f.write(input_text(sc, float(n), st, int(steps)))
    sys.exit(0)

rows = []
out_csv = os.path.join(args.out, f"bench_kokkos{args.tag}.csv")
os.makedirs(args.out, exist_ok=True)
fields = ["scene", "style", "mode", "n_target", "natoms", "contacts", "steps", "loop_s", "pair_s", "neigh_s",
          "comm_s", "modify_s", "output_s", "other_s", "monomer_steps_per_s", "contact_updates_per_s",
          "pair_ns_per_contact", "wall_s"]


def write():
    with open(out_csv, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        w.writerows(rows)


for scene in args.scenes.split(","):
    for n in [float(x) for x in args.sizes.split(",")]:
        for style in args.styles.split(","):
            if style == "cpu" and n > args.cpu_max:
                continue
            modes = (["throughput"] if style in args.throughput.split(",") else []) + \
                (["breakdown"] if style in args.breakdown.split(",") and style != "cpu" else [])
            for mode in modes:
                if style == "cpu":
                    steps = max(10, int(2e6 / n))
                else:
                    steps = int(max(50, min(2000, args.work / n)))
                    if mode == "breakdown":
                        steps = max(20, steps // 4)
                env = dict(os.environ)
                if mode == "breakdown":
                    env["CUDA_LAUNCH_BLOCKING"] = "1"
                cmd = [lmp] + ([] if style == "cpu" else args.gpu_args.split()) + ["-in", "in.bench", "-log", "none"]
                with tempfile.TemporaryDirectory() as tmp:
                    with open(os.path.join(tmp, "in.bench"), "w") as f:
                        f.write(input_text(scene, n, style, steps))
                    t0 = time.time()
                    p = subprocess.run(cmd, cwd=tmp, capture_output=True, text=True, env=env)
                    wall = time.time() - t0
                if p.returncode != 0:
                    print(f"FAILED {scene} {style} {n:g} {mode}:\n{p.stdout[-1500:]}\n{p.stderr[-800:]}", flush=True)
                    continue
                res = parse(p.stdout)
                if not res["contacts"] > 0:
                    print(f"no contacts parsed {scene} {style} {n:g} {mode}:\n{p.stdout[-1500:]}", flush=True)
                    continue
                row = {"scene": scene, "style": style, "mode": mode, "n_target": int(n), **res, "wall_s": wall}
                row["monomer_steps_per_s"] = res["natoms"] * res["steps"] / res["loop_s"]
                row["contact_updates_per_s"] = res["contacts"] * res["steps"] / res["loop_s"]
                row["pair_ns_per_contact"] = 1e9 * res["pair_s"] / (res["contacts"] * res["steps"])
                rows.append(row)
                write()
                print(f"{scene:6s} {style:11s} {mode:10s} N={res['natoms']:9d} contacts={res['contacts']:.3g} "
                      f"steps={res['steps']:5d} loop={res['loop_s']:.3f}s  {row['monomer_steps_per_s']/1e9:.3f} G monomer-steps/s"
                      f"  pair {row['pair_ns_per_contact']:.3f} ns/contact  "
                      f"[Pair {res['pair_s']:.3f} Neigh {res['neigh_s']:.3f} Comm {res['comm_s']:.3f} "
                      f"Modify {res['modify_s']:.3f} Other {res['other_s']:.3f}]  wall {wall:.1f}s", flush=True)
write()
