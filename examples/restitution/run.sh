#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
# Restitution curve e(v) of two equal monomers, from 0.5 v_s to 20 v_s, damping off and viscoelastic, against the
# analytic e = sqrt(1 - v_s^2/v^2) of the undamped JKR contact; writes restitution.csv and restitution.png.
#   LMP=/path/to/lmp [PLUGIN=/path/to/dustaggplugin.so] [VFACTORS="0.5 ... 20"] [DAMPINGS="none viscoelastic"]
#   [MATERIAL=silicate_seizinger2012 R=0.6e-6 RHO=2650] [NDT=0.25] [OUT=./out] [PYTHON=/usr/bin/python3] bash run.sh
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
. "$HERE/../common/preamble.sh"    # LMP, OUT, PY and the dustagg_* functions
VFACTORS=${VFACTORS:-"0.5 0.8 0.95 1.05 1.1 1.2 1.5 2 3 5 8 12 20"}
DAMPINGS=${DAMPINGS:-"none viscoelastic"}
MATERIAL=${MATERIAL:-silicate_seizinger2012}; R=${R:-0.6e-6}; RHO=${RHO:-2650.0}; NDT=${NDT:-0.25}
dustagg_plugin_var
dustagg_outdir
: > results.txt
for d in $DAMPINGS; do
  for vf in $VFACTORS; do
    $LMP -in "$HERE/in.restitution" -log "log.$d.$vf.lammps" "${plugvar[@]}" -var vfactor "$vf" \
         -var damping "$d" -var material "$MATERIAL" -var r "$R" -var rho "$RHO" -var ndt "$NDT"
    grep '^RESULT' "log.$d.$vf.lammps" | tail -1 | tee -a results.txt
  done
done
"$PY" "$HERE/plot.py" results.txt --csv restitution.csv --png restitution.png --title "$MATERIAL, r = $R m, dt = $NDT dt_recommended"
echo "run.sh: results in $OUT (restitution.csv, restitution.png, log.*.lammps)"
