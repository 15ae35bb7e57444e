#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
# Validation entry point: runs the default-size impact (run.sh) and writes OUTDIR/rows.csv
# (experiment,quantity,measured,reference,tolerance,source,pass) and OUTDIR/impact.png.
#   LMP=/path/to/lmp PLUGIN=/path/to/dustaggplugin.so bash report.sh OUTDIR
# DUSTAGG_FULL=1: publication size, L = 160, H = 80, R_s = 25 r0, four speeds (README), MPI with DUSTAGG_NP ranks; DUSTAGG_DRY_RUN=1: print the run and run nothing.
set -euo pipefail
[ $# -eq 1 ] || { echo "usage: LMP=... PLUGIN=... bash report.sh OUTDIR" >&2; exit 2; }
HERE=$(cd "$(dirname "$0")" && pwd)
. "$HERE/../common/report_preamble.sh"
if [ "${DUSTAGG_FULL:-0}" = 1 ]; then
  export L=160 H=80 RS=25 SPEEDS="0.1 0.3 1 3" LMP="$(dustagg_mpi_lmp)"
fi
if [ "${DUSTAGG_DRY_RUN:-0}" = 1 ]; then
  dustagg_report_dry impact_rbd
  exit 0
fi
dustagg_report_run_sh "$1" impact
