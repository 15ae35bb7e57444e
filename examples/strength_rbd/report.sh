#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
# Validation entry point: runs the default-size strength (run.sh) and writes OUTDIR/rows.csv
# (experiment,quantity,measured,reference,tolerance,source,pass) and OUTDIR/strength.png.
#   LMP=/path/to/lmp PLUGIN=/path/to/dustaggplugin.so bash report.sh OUTDIR
# DUSTAGG_FULL=1: publication size, L = 80 and six cases (README), MPI with DUSTAGG_NP ranks; DUSTAGG_DRY_RUN=1: print the run and run nothing.
set -euo pipefail
[ $# -eq 1 ] || { echo "usage: LMP=... PLUGIN=... bash report.sh OUTDIR" >&2; exit 2; }
HERE=$(cd "$(dirname "$0")" && pwd)
. "$HERE/../common/report_preamble.sh"
if [ "${DUSTAGG_FULL:-0}" = 1 ]; then
  export L=80 CASES="tensile:0 tensile:0.25 tensile:0.3 tensile:0.4 shear:0 shear:0.3" LMP="$(dustagg_mpi_lmp)"
fi
if [ "${DUSTAGG_DRY_RUN:-0}" = 1 ]; then
  dustagg_report_dry strength_rbd
  exit 0
fi
dustagg_report_run_sh "$1" strength
