#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
"""Examples run when their folder is copied anywhere (ctest examples_portable).

Copies examples/two_monomers and examples/cluster_at_rest, with the examples' shared examples/common next to them,
into a fresh folder under the system's temporary directory (outside the repository, so no relative path into the
checkout resolves), and runs each run.sh there with
an environment that holds only PATH, HOME, LMP, PYTHON, LAMMPS_PLUGIN_PATH and LAMMPS_POTENTIALS: the plugin must be
autoloaded from LAMMPS_PLUGIN_PATH and the material file found through LAMMPS_POTENTIALS. Checks the outcomes
of short runs (two monomers stick at 0.97 v_s and separate at 2 v_s within 10 normal periods; the cluster keeps its
54 contacts for 2000 steps), that the plots were
written, and that LAMMPS showed its progress on the screen (thermo output with cpuremain).

usage: check_examples_portable.py --lmp LMP --plugin-dir DIR --potentials DIR
"""
import argparse
import os
import shutil
import subprocess
import sys
import tempfile

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run(example, scratch, env, extra):
    if not os.path.isdir(os.path.join(scratch, "common")):    # what every run.sh sources (../common/preamble.sh)
        shutil.copytree(os.path.join(TOP, "examples", "common"), os.path.join(scratch, "common"))
    here = os.path.join(scratch, example)
    shutil.copytree(os.path.join(TOP, "examples", example), here)
    shutil.rmtree(os.path.join(here, "results"), ignore_errors=True)    # the committed results are not inputs
    p = subprocess.run(["bash", "run.sh"], cwd=here, env=dict(env, **extra), capture_output=True, text=True,
                       timeout=600)
    if p.returncode != 0:
        sys.exit(f"check_examples_portable: {example}/run.sh failed in {here}:\n{p.stdout[-3000:]}\n{p.stderr[-3000:]}")
    if "CPULeft" not in p.stdout:
        sys.exit(f"check_examples_portable: {example} showed no thermo progress (cpuremain) on the screen")
    return here, p.stdout


def main():
    ap = argparse.ArgumentParser()
    for key in ("--lmp", "--plugin-dir", "--potentials"):
        ap.add_argument(key, required=True)
    a = ap.parse_args()
    env = {"PATH": os.environ.get("PATH", "/usr/bin:/bin"), "HOME": os.environ.get("HOME", "/tmp"),
           "LMP": a.lmp, "PYTHON": "/usr/bin/python3",
           "LAMMPS_PLUGIN_PATH": a.plugin_dir, "LAMMPS_POTENTIALS": a.potentials}
    scratch = tempfile.mkdtemp(prefix="dustagg-examples-")
    if os.path.commonpath([scratch, TOP]) == TOP:
        sys.exit(f"check_examples_portable: the scratch folder {scratch} lies inside the repository")
    bad = []
    here, _ = run("two_monomers", scratch, env, {"OUT": "out", "NPERIOD": "10", "NDIV": "1000"})
    outcome = open(os.path.join(here, "out", "outcome.txt")).read().splitlines()
    if len(outcome) != 3 or not outcome[0].startswith("OUTCOME: stuck") or "separated" not in outcome[2]:
        bad.append(f"two_monomers outcomes: {outcome}")
    here2, _ = run("cluster_at_rest", scratch, env, {"OUT": "out", "NSTEPS": "2000"})
    outcome2 = open(os.path.join(here2, "out", "outcome.txt")).read()
    if outcome2.count("cluster bound, 54 contacts") != 2:
        bad.append(f"cluster_at_rest outcomes: {outcome2}")
    for png in (os.path.join(here, "out", "energy.png"), os.path.join(here2, "out", "cluster.png")):
        if not os.path.isfile(png) or os.path.getsize(png) == 0:
            bad.append(f"no plot {png}")
    if bad:
        sys.exit("check_examples_portable: FAIL\n  " + "\n  ".join(bad))
    shutil.rmtree(scratch, ignore_errors=True)
    print("check_examples_portable: pass (two_monomers and cluster_at_rest copied to a temporary folder, plugin from "
          "LAMMPS_PLUGIN_PATH, material from LAMMPS_POTENTIALS)")


if __name__ == "__main__":
    main()
