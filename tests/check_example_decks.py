#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
"""The example inputs read the material's scales instead of re-deriving them (ctest example_decks).

Scans every file of examples/*/ (input decks, run.sh, plot scripts) for what the examples must not do:
  - reach into the checkout (../../potentials, ../ paths to another example, a matfile variable);
  - repeat E, nu, gamma of a material or re-derive a contact scale (F_c = 3 pi gamma R, E*, a0, delta0, delta_c,
    v_stick, k_n, T_fast) in variable lines: they come from compute dust/scales or Pair::extract;
  - hide the progress (-screen none) or switch atom sorting off (atom_modify sort 0).
The patterns are checked against known offending lines first, so that a pattern which no longer matches anything
is itself an error.

usage: check_example_decks.py [EXAMPLES_DIR]
"""
import os
import re
import sys

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

RULES = [
    ("a path into the checkout's potentials/", re.compile(r"\.\./(\.\./)?potentials")),
    # examples/common (preamble.sh, dustagg_examples.py) is the examples' shared code, not another example
    ("a script of another example",
     re.compile(r"\$HERE/\.\./(?!\.\./potentials|common/)"
                r"|\.\./(?!common/)[A-Za-z_]+/(run\.sh|in\.[A-Za-z_]+|plot\.py)")),
    ("a matfile variable (use pair_coeff * * dustagg.materials and LAMMPS_POTENTIALS)",
     re.compile(r"^\s*variable\s+matfile\b")),
    ("a material constant E, nu or gamma repeated in a variable",
     re.compile(r"^\s*variable\s+(E|nu|gam|gamma)\s+(equal|index|string)\s+(?!0(\.0*)?(\s|$))[-+0-9.]")),
    ("a re-derived contact scale (F_c, E*, a0, delta0, delta_c, v_stick, k_n, k_s, T)",
     re.compile(r"^\s*variable\s+(Fc|Estar|Es|a0|d0|delta0|deltac|vs|vstick|kn|ks|Tn|Tfast|Ehyst|Ebond)\s+equal\s+"
                r"(?!\$\(c_\w+\[)")),
    ("a JKR formula written out", re.compile(r"3\.0\*PI\*v_gam|v_E/\(2\.0\*\(1\.0-|PI\*v_gamma\*v_R")),
    ("LAMMPS screen output switched off", re.compile(r"-screen\s+none")),
    ("atom sorting switched off", re.compile(r"atom_modify\s+.*sort\s+0")),
]

# lines of the examples before compute dust/scales; each must be caught by the rule of the same index
OFFENDERS = [
    'MATFILE="$HERE/../../potentials/dustagg.materials"',
    'exec bash "$HERE/../compression_uni/run.sh"',
    "variable        matfile  index ../../potentials/dustagg.materials",
    "variable        E        equal 7.0e9                                 # Young modulus [Pa]",
    "variable        Fc       equal 3.0*PI*v_gamma*v_R",
    "variable        Es      equal v_E/(2.0*(1.0-v_nu*v_nu))",
    '$LMP -in "$INPUT" -log "log.v$v.lammps" -screen none -var plugin "$PLUGIN"',
    "atom_modify     map array sort 0 0.0",
]


def scan(root):
    hits = []
    for ex in sorted(os.listdir(root)):
        folder = os.path.join(root, ex)
        if not os.path.isdir(folder):
            continue
        for name in sorted(os.listdir(folder)):
            path = os.path.join(folder, name)
            if not os.path.isfile(path) or not (name.startswith("in.") or name.endswith((".sh", ".py"))):
                continue
            for n, line in enumerate(open(path, errors="replace"), 1):
                for what, rx in RULES:
                    if rx.search(line):
                        hits.append(f"{ex}/{name}:{n}: {what}: {line.strip()}")
    return hits


def main():
    for k, line in enumerate(OFFENDERS):
        if not RULES[k][1].search(line):
            sys.exit(f"check_example_decks: rule '{RULES[k][0]}' no longer catches: {line}")
    for line in ("variable        Fc       equal $(c_S[1][5])", "pair_coeff      * * dustagg.materials ice_wada2007",
                 '. "$HERE/../common/preamble.sh"',
                 "variable        E         index 0    # filled in by run.sh from the material file"):
        if any(rx.search(line) for _, rx in RULES):
            sys.exit(f"check_example_decks: a rule catches the allowed line: {line}")
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(TOP, "examples")
    hits = scan(root)
    if hits:
        sys.exit("check_example_decks: FAIL\n  " + "\n  ".join(hits))
    print(f"check_example_decks: pass ({len(os.listdir(root))} example folders, {len(RULES)} rules)")


if __name__ == "__main__":
    main()
