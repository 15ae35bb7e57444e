#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
# Two small BPCA ice aggregates colliding at several speeds, with DUSTAGG and with stock pair granular; writes
# outcome.txt, collision.csv and collision.png (centre-of-mass velocities, radius of gyration and overlap
# coordination against time).
#   LMP=/path/to/lmp [PLUGIN=/path/to/dustaggplugin.so] [SPEEDS="5 30"] [METHOD=bpca] [N=100] [TCROSS=2]
#   [OUT=./out] [PYTHON=/usr/bin/python3] bash run.sh
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
. "$HERE/../common/preamble.sh"    # LMP, OUT, PY and the dustagg_* functions
SPEEDS=${SPEEDS:-"5.0 30.0"}; METHOD=${METHOD:-bpca}; N=${N:-100}; TCROSS=${TCROSS:-2.0}
MATERIAL=ice_wada2007
dustagg_plugin_var
# pair granular takes E, nu and gamma as numbers: read from the material file, not repeated here
mat() { awk -v m="$MATERIAL" -v k="$1" '$1 == "material" { on = ($2 == m) } on && $1 == k { print $2; exit }' \
          "$LAMMPS_POTENTIALS/dustagg.materials"; }
E=$(mat E); NU=$(mat nu); GAM=$(mat gamma)
[ -n "$E" ] && [ -n "$NU" ] && [ -n "$GAM" ] || { echo "run.sh: $MATERIAL lacks E, nu or gamma in dustagg.materials" >&2; exit 1; }
dustagg_outdir
: > outcome.txt
for v in $SPEEDS; do
  for s in dust granular; do
    $LMP -in "$HERE/in.collision" -log "log.$s.v$v.lammps" "${plugvar[@]}" -var style "$s" -var method "$METHOD" \
         -var N "$N" -var tcross "$TCROSS" -var vimp "$v" -var outfile "collision_${s}_v$v.dat" \
         -var E "$E" -var nu "$NU" -var gam "$GAM"
    grep '^OUTCOME' "log.$s.v$v.lammps" | tail -1 | tee -a outcome.txt
  done
done
"$PY" "$HERE/plot.py" "$OUT" $SPEEDS
echo "run.sh: results in $OUT (outcome.txt, collision.csv, collision.png)"
