#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
# Validation report source: the restitution curve of two monomers (run.sh) at a fine time step, undamped points
# against e = sqrt(1 - v_s^2/v^2) (rows with tolerances), viscoelastic points as information (no closed form).
#   LMP=... PLUGIN=... bash report.sh OUTDIR     -> OUTDIR/rows.csv, OUTDIR/restitution.png, OUTDIR/notes.md
# DUSTAGG_FULL=1: more speeds and dt = dt_recommended/100.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
. "$here/../common/report_preamble.sh"
dustagg_report_dirs "$@"    # out, py, work
ndt=0.05; vf="0.5 0.95 1.05 1.1 1.2 1.5 2 3 5 12 20"
if [ "${DUSTAGG_FULL:-0}" = 1 ]; then ndt=0.01; vf="0.5 0.8 0.95 0.99 1.01 1.05 1.1 1.2 1.5 2 3 5 8 12 20"; fi
if [ "${DUSTAGG_DRY_RUN:-0}" = 1 ]; then
  echo "restitution: OUT=WORK NDT=$ndt VFACTORS=\"$vf\" bash $here/run.sh (dt = $ndt dt_recommended)"; exit 0
fi
OUT="$work" NDT=$ndt VFACTORS="$vf" bash "$here/run.sh" > "$work/run.log" 2>&1 || { tail -20 "$work/run.log"; exit 1; }
cp "$work/restitution.png" "$work/restitution.csv" "$out/"
"$py" - "$work/restitution.csv" "$out" "$ndt" "$here" <<'PY'
import csv, os, sys
src, out, ndt, here = sys.argv[1], sys.argv[2], float(sys.argv[3]), sys.argv[4]
rows = []
for r in csv.DictReader(open(src)):
    v, e, stuck, ea = float(r["v_over_vs"]), float(r["e"]), int(r["stuck"]), float(r["e_analytic_undamped"])
    exp = f"restitution ({r['damping']}, dt = {ndt:g} dt_recommended)"
    if r["damping"] != "none":
        rows.append([exp, f"e at {v:g} v_s", f"{e:.6f}", "no closed form", "-",
                     "viscoelastic damping (Krijt et al. 2013 law): raises the sticking threshold", "info"])
    elif v < 1.0:
        rows.append([exp, f"stuck at {v:g} v_s (1 yes)", str(stuck), "1", "exact",
                     "sticks below v_s = sqrt(2 E_hyst/mu), E_hyst = 0.935503 F_c delta_c", "pass" if stuck == 1 else "FAIL"])
    else:
        # O(dt) error of the energy lost per cycle (creation and break on step boundaries), magnified near v_s
        # where de/dv = v_s^2/(v^3 e) diverges: 1e-2 up to 1.2 v_s, 2e-3 above (at dt_recommended/20)
        tol = (1e-2 if v <= 1.2 else 2e-3) * (ndt / 0.05)
        ok = stuck == 0 and abs(e - ea) <= tol
        rows.append([exp, f"e at {v:g} v_s", f"{e:.6f}", f"{ea:.6f}", f"{tol:.2g}",
                     "e = sqrt(1 - v_s^2/v^2) of the undamped JKR contact (Thornton & Ning 1998; Wada et al. 2007)",
                     "pass" if ok else "FAIL"])
sys.path.insert(0, os.path.join(here, "..", "common"))
import dustagg_examples as dx  # noqa: E402
dx.write_rows(os.path.join(out, "rows.csv"), rows, "report.sh")
with open(os.path.join(out, "notes.md"), "w") as f:
    f.write(f"examples/restitution/run.sh: two silicate monomers (silicate_seizinger2012, r = 0.6 um) head-on, "
            f"v_s and dt_recommended = T_shortest/50 from compute dust/scales; this run uses dt = {ndt:g} "
            f"dt_recommended (T/{50 / ndt:.0f}).")
PY
