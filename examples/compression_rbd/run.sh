#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
# Uni- and omnidirectional compression of an RBD dust cake at several wall speeds (in.compress_rbd); writes
# compression.csv and compression.png (pressure against filling factor, against Guettler et al. 2009 /
# Geretshauser et al. 2010 and Tatsuuma et al. 2023) with plot.py.
#   LMP=/path/to/lmp PLUGIN=/path/to/dustaggplugin.so [MODES="uni omni periodic"] [SPEEDS="0.1 0.5 2"] [L=20]
#   [PHIEND=0.45] [BASE=20] [DIAG=2:0.01] [NICE=10] [OUT=./out] [PYTHON=/usr/bin/python3] [ROWS=rows.csv] [PNG=DIR]
#   [DRY_RUN=1] bash run.sh
# DRY_RUN=1 prints the lmp commands (with the sizes) and runs nothing.
# DIAG=SPEED:WALLSLIDE adds one omni run with the monomer-wall sliding stiffness scaled by WALLSLIDE (DIAG=none: off)
# The plugin is loaded from LAMMPS_PLUGIN_PATH (set here to the folder of PLUGIN), the material file from
# LAMMPS_POTENTIALS (the folder holding dustagg.materials). LMP may be "mpirun -np 4 lmp".
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
. "$HERE/../common/preamble.sh"    # LMP, OUT, PY and the dustagg_* functions
: "${PLUGIN:?set PLUGIN to the path of dustaggplugin.so}"
NICE=${NICE:-10}
MODES=${MODES:-"uni omni periodic"}; SPEEDS=${SPEEDS:-"0.1 0.5 2"}; L=${L:-20}; PHIEND=${PHIEND:-0.45}
BASE=${BASE:-20}
DIAG=${DIAG:-"2:0.01"}    # SPEED:WALLSLIDE, or "none"
lmp() {    # name, then -var pairs
  local name=$1; shift
  if [ "${DRY_RUN:-0}" = 1 ]; then
    echo "compression_rbd: nice -n $NICE $LMP -in $HERE/in.compress_rbd -var L $L -var base $BASE" \
         "-var phiend $PHIEND $*"
    return
  fi
  dustagg_run_result "$name" "$HERE/in.compress_rbd" -var L "$L" -var base "$BASE" -var phiend "$PHIEND" \
       -var out "$name" "$@"
}
if [ "${DRY_RUN:-0}" = 1 ]; then
  echo "compression_rbd: cake L = $L r0 (about $(( 300 * L * L * L / 8000 )) monomers: 300 (L/20)^3)," \
       "modes $MODES, wall speeds $SPEEDS m/s, diagnostic $DIAG, LMP=$LMP"
  for m in $MODES; do for v in $SPEEDS; do lmp "${m}_v${v}" -var mode "$m" -var vwall "$v"; done; done
  [ "$DIAG" = none ] || lmp diag -var mode omni -var vwall "${DIAG%%:*}" -var wallslide "${DIAG##*:}"
  exit 0
fi
dustagg_plugin_path
dustagg_outdir
: > results.txt
for m in $MODES; do
  for v in $SPEEDS; do lmp "${m}_v${v}" -var mode "$m" -var vwall "$v"; done
done
# diagnostic: omni at one speed with the monomer-wall sliding stiffness scaled (the friction of the side walls)
if [ "$DIAG" != none ] && [[ " $MODES " == *" omni "* ]]; then
  v=${DIAG%%:*}; ws=${DIAG##*:}
  lmp "omni_v${v}_ws${ws}" -var mode omni -var vwall "$v" -var wallslide "$ws"
fi
"$PY" "$HERE/plot.py" "$OUT" --modes "$MODES" --speeds "$SPEEDS" --diag "$DIAG" ${PNG:+--png "$PNG"} ${ROWS:+--rows "$ROWS"}
echo "run.sh: results in $OUT (compression.csv, compression.png, *.dat, log.*.lammps)"
