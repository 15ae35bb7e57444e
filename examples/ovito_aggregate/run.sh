#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
# An aggregate hitting a wall, written for OVITO: per-atom orientations and per-contact bonds (see README.md).
#   LMP=/path/to/lmp [PLUGIN=/path/to/dustaggplugin.so] [N=300] [VIMP=2.0] [NSTEPS=6000] [EVERY=300] [OUT=./out]
#   [OVITO_PYTHON=python3 with the ovito module] bash run.sh
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
. "$HERE/../common/preamble.sh"    # LMP, OUT, PY and the dustagg_* functions
N=${N:-300}; VIMP=${VIMP:-2.0}; NSTEPS=${NSTEPS:-6000}; EVERY=${EVERY:-300}
dustagg_plugin_var
dustagg_outdir
$LMP -in "$HERE/in.ovito" -log log.ovito.lammps "${plugvar[@]}" -var N "$N" -var vimp "$VIMP" -var nsteps "$NSTEPS" \
     -var every "$EVERY" -var out ovito
if [ -n "${OVITO_PYTHON:-}" ]; then
  "$OVITO_PYTHON" "$HERE/load_in_ovito.py" ovito.atoms.dump ovito.contacts.dump
fi
echo "run.sh: results in $OUT (ovito.atoms.dump, ovito.contacts.dump, ovito.frames.txt, log.ovito.lammps)"
