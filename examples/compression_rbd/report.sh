#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
# Validation entry point: runs the default-size compression (run.sh) and writes OUTDIR/rows.csv
# (experiment,quantity,measured,reference,tolerance,source,pass) and OUTDIR/compression.png.
#   LMP=/path/to/lmp PLUGIN=/path/to/dustaggplugin.so bash report.sh OUTDIR
# DUSTAGG_FULL=1: publication size, L = 60 (about 8000 monomers), slower walls 0.1 0.3 1 m/s, MPI with DUSTAGG_NP
# ranks; DUSTAGG_DRY_RUN=1: print the runs (lmp commands and sizes) and run nothing.
set -euo pipefail
[ $# -eq 1 ] || { echo "usage: LMP=... PLUGIN=... bash report.sh OUTDIR" >&2; exit 2; }
HERE=$(cd "$(dirname "$0")" && pwd)
. "$HERE/../common/report_preamble.sh"
if [ "${DUSTAGG_FULL:-0}" = 1 ]; then
  export L=60 SPEEDS="0.1 0.3 1" LMP="$(dustagg_mpi_lmp)"
fi
if [ "${DUSTAGG_DRY_RUN:-0}" = 1 ]; then
  DRY_RUN=1 PLUGIN=${PLUGIN:-unset} LMP=${LMP:-lmp} bash "$HERE/run.sh"; exit 0
fi
dustagg_report_run_sh "$1" compression
cat > "$D/notes.md" <<NOTE
examples/compression_rbd/run.sh: an RBD cake of silicate_seizinger2012 (r0 = 0.6 um, viscoelastic damping), edge
L = ${L:-20} r0, the layer within 20 r0 of the deposition floor and the loose top cut away; compressed uni
(floor + lid, periodic in x, y), omni (6 walls) and periodic (isotropic: the periodic box shrinks in x, y, the lid
in z; no side walls) at wall speeds ${SPEEDS:-0.1 0.5 2} m/s; the floor's pressure tells how far from quasi-static
each run is; dt = dt_recommended = T_shortest/50 of compute dust/scales.
NOTE
