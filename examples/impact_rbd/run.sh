#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
# A large sphere falling onto an RBD dust cake at several speeds (in.impact_rbd); writes impact.csv,
# impact_summary.csv and impact.png (depth against time, largest depth against speed) with plot.py.
#   LMP=/path/to/lmp PLUGIN=/path/to/dustaggplugin.so [SPEEDS="0.25 0.5 1"] [L=24] [H=20] [RS=6] [NICE=10]
#   [OUT=./out] [PYTHON=/usr/bin/python3] [ROWS=rows.csv] [PNG=DIR] bash run.sh
# The plugin is loaded from LAMMPS_PLUGIN_PATH (set here to the folder of PLUGIN), the material file from
# LAMMPS_POTENTIALS (the folder holding dustagg.materials). LMP may be "mpirun -np 4 lmp".
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
. "$HERE/../common/preamble.sh"    # LMP, OUT, PY and the dustagg_* functions
SPEEDS=${SPEEDS:-"0.25 0.5 1"}; L=${L:-24}; H=${H:-20}; RS=${RS:-6}
dustagg_plugin_path
dustagg_outdir
: > results.txt
for v in $SPEEDS; do
  name="v${v}"
  dustagg_run_result "$name" "$HERE/in.impact_rbd" -var vimp "$v" -var L "$L" -var H "$H" -var Rs "$RS" \
       -var out "$name"
done
"$PY" "$HERE/plot.py" "$OUT" --speeds "$SPEEDS" ${PNG:+--png "$PNG"} ${ROWS:+--rows "$ROWS"}
echo "run.sh: results in $OUT (impact.csv, impact_summary.csv, impact.png, *.dat, log.*.lammps)"
