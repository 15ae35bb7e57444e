#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
# Tensile and shear strength of an RBD dust cake with glued top and bottom layers (in.strength_rbd); writes
# strength.csv and strength.png (stress against displacement, strength against filling factor) with plot.py.
#   LMP=/path/to/lmp PLUGIN=/path/to/dustaggplugin.so [CASES="tensile:0 tensile:0.3 shear:0"] [L=16] [STRAIN=0.8]
#   [NICE=10] [OUT=./out] [PYTHON=/usr/bin/python3] [ROWS=rows.csv] [PNG=DIR] bash run.sh
# A case is TEST:PHI (PHI 0: the cake as deposited; else pre-compressed to PHI). The plugin is loaded from
# LAMMPS_PLUGIN_PATH (set here to the folder of PLUGIN), the material file from LAMMPS_POTENTIALS (the
# folder holding dustagg.materials).
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
. "$HERE/../common/preamble.sh"    # LMP, OUT, PY and the dustagg_* functions
CASES=${CASES:-"tensile:0 tensile:0.3 shear:0"}; L=${L:-16}; STRAIN=${STRAIN:-0.8}
dustagg_plugin_path
dustagg_outdir
: > results.txt
for c in $CASES; do
  t=${c%%:*}; p=${c##*:}; name="${t}_phi${p}"
  dustagg_run_result "$name" "$HERE/in.strength_rbd" -var test "$t" -var phi "$p" -var L "$L" \
       -var strain "$STRAIN" -var out "$name"
done
"$PY" "$HERE/plot.py" "$OUT" --cases "$CASES" ${PNG:+--png "$PNG"} ${ROWS:+--rows "$ROWS"}
echo "run.sh: results in $OUT (strength.csv, strength.png, *.dat, log.*.lammps)"
