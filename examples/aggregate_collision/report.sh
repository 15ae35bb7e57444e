#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
# Validation report source: energy monitoring of one aggregate collision (run.sh): the per-channel book of
# compute dust/energy closes to the run's energy error (rows), the dissipation split (information) and the plot.
#   LMP=... PLUGIN=... bash report.sh OUTDIR     -> OUTDIR/rows.csv, OUTDIR/<run>.png, OUTDIR/notes.md
# DUSTAGG_FULL=1: 2 x 5000 BAM1 monomers through MPI (DUSTAGG_NP ranks).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
. "$here/../common/report_preamble.sh"
dustagg_report_dirs "$@"    # out, py, work
n=150; v=2.0; np=1
if [ "${DUSTAGG_FULL:-0}" = 1 ]; then n=5000; np=${DUSTAGG_NP:-4}; fi
if [ "${DUSTAGG_DRY_RUN:-0}" = 1 ]; then
  echo "aggregate_collision: OUT=WORK METHOD=bam1 N=$n SPEEDS=$v NP=$np bash $here/run.sh (2 x $n monomers)"; exit 0
fi
OUT="$work" METHOD=bam1 N=$n SPEEDS=$v NP=$np bash "$here/run.sh" > "$work/run.log" 2>&1 || { tail -20 "$work/run.log"; exit 1; }
p="bam1_N${n}_v${v}_b0.0"
cp "$work/$p.png" "$out/"
"$py" - "$work/$p.dat" "$work/outcome.csv" "$out" "$p" "$here" <<'PY'
import csv, os, sys
import numpy as np
dat, outcome, out, p, here = sys.argv[1:6]
ts = np.loadtxt(dat, comments="#", ndmin=2)
# columns: time nfrag largest coord E_kin E_dissipated E_total E_break E_create E_damp E_roll E_slide E_twist E_elastic
d = ts[-1] - ts[0]
diss = d[5]
err = d[6]
exp = f"energy monitoring: {p}"
src = "compute dust/energy: kinetic + elastic + booked dissipation = const (energy book, Wada et al. 2007 channels)"
rows = [[exp, "|E_total(end) - E_total(0)| / E_dissipated", f"{abs(err) / diss:.3e}", "0", "1e-3", src,
         "pass" if abs(err) / diss <= 1e-3 else "FAIL"],
        # the .dat prints 7 significant digits per column: the sum of six rounded channels agrees to ~1e-6
        [exp, "(sum of the channels - E_dissipated) / E_dissipated",
         f"{(d[7] + d[8] + d[9] + d[10] + d[11] + d[12] - diss) / diss:.3e}", "0", "1e-5",
         "the dissipated total is the sum of its channels (values printed to 7 digits)", "pass"
         if abs(d[7] + d[8] + d[9] + d[10] + d[11] + d[12] - diss) <= 1e-5 * diss else "FAIL"],
        [exp, "E_kin(0) - E_kin(end) - E_dissipated - (E_elastic(end) - E_elastic(0)) [of E_kin(0)]",
         f"{(-d[4] - diss - d[13]) / ts[0, 4]:.3e}", "0", "1e-3", "the book closes against the kinetic energy lost",
         "pass" if abs(-d[4] - diss - d[13]) / ts[0, 4] <= 1e-3 else "FAIL"]]
for col, name in ((9, "damping"), (10, "rolling"), (11, "sliding"), (12, "twisting"), (7, "breaking"), (8, "creation")):
    rows.append([exp, f"share of the dissipation: {name}", f"{d[col] / diss:.4f}", "-", "-", src, "info"])
o = list(csv.DictReader(open(outcome)))[-1]
rows.append([exp, "outcome (growth efficiency)", f"{o['outcome']} ({float(o['growth_efficiency']):+.3f})", "-", "-",
             "classify() of examples/aggregate_collision/plot.py", "info"])
sys.path.insert(0, os.path.join(here, "..", "common"))
import dustagg_examples as dx  # noqa: E402
dx.write_rows(os.path.join(out, "rows.csv"), rows, "report.sh")
with open(os.path.join(out, "notes.md"), "w") as f:
    f.write(f"examples/aggregate_collision/run.sh: two BAM1 aggregates of Seizinger's SiO2 (r = 0.6 um, "
            f"viscoelastic damping), head-on; the time step is the deck's dt = 5e-11 s = T_fast/59. Tolerance "
            f"1e-3 of the dissipated energy: the O(dt) error of the events at that step (the committed results "
            f"show 1e-5 to 1e-4).")
PY
