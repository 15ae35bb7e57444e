#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
"""The install route (ctest install_route): 'cmake --install' into a scratch prefix, then an input deck with no
'plugin load' line and a bare material file name, run with only LAMMPS_PLUGIN_PATH and LAMMPS_POTENTIALS set (by the
installed dustagg-env.sh) from an empty folder.  Two ice monomers overlapping by 0.1 nm (below delta0 = 1 nm, so
the contact pulls them together): the contact force on each must be non-zero, equal and opposite, and equal to the
force the build-tree plugin gives with 'plugin load' (the same code, found another way).

usage: check_install_route.py --lmp LMP --build BUILD_DIR --plugin PLUGIN --potentials DIR --scratch DIR
"""
import os
import shutil
import subprocess
import sys

from ice_pair_deck import deck, required_args, run_tagged

# after the shared deck (ice_pair_deck.py): the forces of the first step
TAIL = """variable f1 equal fx[1]
variable f2 equal fx[2]
run 0 post no
print "FORCES ${f1} ${f2}"
"""


def run_lmp(lmp, cwd, load, matfile, env):
    return run_tagged("check_install_route", lmp, cwd, deck(load, matfile, TAIL), "FORCES", env)


def main():
    a = required_args("--lmp", "--build", "--plugin", "--potentials", "--scratch")
    root = os.path.join(a.scratch, "install_route")
    shutil.rmtree(root, ignore_errors=True)
    prefix, run_dir, ref_dir = (os.path.join(root, d) for d in ("prefix", "run", "ref"))
    for d in (run_dir, ref_dir):
        os.makedirs(d)
    p = subprocess.run(["cmake", "--install", a.build, "--prefix", prefix], capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"check_install_route: cmake --install failed:\n{p.stdout}\n{p.stderr}")
    for f in ("lib/dustagg/plugins/dustaggplugin.so", "share/dustagg/potentials/dustagg.materials",
              "share/dustagg/dustagg-env.sh"):
        if not os.path.isfile(os.path.join(prefix, f)):
            sys.exit(f"check_install_route: {f} not installed under {prefix}")
    # the environment the installed dustagg-env.sh sets, starting from one without either variable
    clean = {k: v for k, v in os.environ.items() if k not in ("LAMMPS_PLUGIN_PATH", "LAMMPS_POTENTIALS")}
    p = subprocess.run(["bash", "-c", f". '{prefix}/share/dustagg/dustagg-env.sh' && env -0"], env=clean,
                       capture_output=True, text=True)
    env = dict(kv.split("=", 1) for kv in p.stdout.split("\0") if "=" in kv)
    want = {"LAMMPS_PLUGIN_PATH": os.path.join(prefix, "lib/dustagg/plugins"),
            "LAMMPS_POTENTIALS": os.path.join(prefix, "share/dustagg/potentials")}
    for k, v in want.items():
        if os.path.realpath(env.get(k, "")) != os.path.realpath(v):
            sys.exit(f"check_install_route: dustagg-env.sh sets {k}={env.get(k)}, expected {v}")
    f_inst, out = run_lmp(a.lmp, run_dir, "", "dustagg.materials", env)
    if f"Loaded 1 plugins from {env['LAMMPS_PLUGIN_PATH']}" not in out:
        sys.exit(f"check_install_route: no autoload message from {env['LAMMPS_PLUGIN_PATH']}:\n{out[-2000:]}")
    f_ref, _ = run_lmp(a.lmp, ref_dir, f"plugin load {a.plugin}", os.path.join(a.potentials, "dustagg.materials"),
                       clean)
    # Newton's third law holds to rounding (the pair force is applied as +F and -F)
    if f_inst[0] == 0.0 or abs(f_inst[0] + f_inst[1]) > 1e-12 * abs(f_inst[0]) or f_inst != f_ref:
        sys.exit(f"check_install_route: installed route forces {f_inst}, build-tree plugin {f_ref}")
    print(f"check_install_route: pass (fx = {f_inst[0]:.6e} N on atom 1 from the installed plugin and "
          f"material file, the same from the build tree)")


if __name__ == "__main__":
    main()
