#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
# DUSTAGG example: a 3x3x3 simple cubic ice cluster at JKR equilibrium stays bound (100000 steps).
#
# Usage:  LMP=/path/to/lmp [PLUGIN=/path/to/dustaggplugin.so] [OUT=./out] [PYTHON=/usr/bin/python3] ./run.sh
#   LMP     LAMMPS executable (may be a command with arguments, e.g. "mpirun -np 1 lmp"); set LD_LIBRARY_PATH
#           yourself if it needs one
#   LAMMPS_PLUGIN_PATH / PLUGIN, LAMMPS_POTENTIALS: see below
#   NSTEPS  time steps per run (default 100000)
#   OUT     scratch output directory (default ./out): logs, time series, outcome.txt, cluster.png, cluster.csv
#   PYTHON  a python3 with matplotlib (default /usr/bin/python3)
# Runs the cluster at rest (expect: all 54 contacts kept, energy drift at round-off) and, as a dynamic check, with
# a breathing-mode kick of 0.5 m/s per spacing (expect: contacts kept, drift bounded at O(dt^2)).
set -euo pipefail

HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
. "$HERE/../common/preamble.sh"    # LMP, OUT, PY and the dustagg_* functions
NSTEPS=${NSTEPS:-100000}
NAMES=(rest breathing)
VBREATH=(0.0 0.5)

dustagg_plugin_var
dustagg_outdir
rm -f outcome.txt

series=()
for k in "${!NAMES[@]}"; do
  name=${NAMES[$k]}
  ts="cluster_${name}.dat"
  rm -f "$ts"
  cmd=($LMP -in "$HERE/in.cluster" -log "log.${name}.lammps" "${plugvar[@]}" -var nsteps "$NSTEPS"
       -var vbreath "${VBREATH[$k]}" -var tsfile "$ts")
  dustagg_run_outcome "run $name" "log.${name}.lammps" "${cmd[@]}"
  echo "[$name, vbreath ${VBREATH[$k]} m/s] $OUTCOME_LINE" >> outcome.txt
  series+=("$name=$ts")
done

dustagg_show_outcome
"$PY" "$HERE/plot.py" --png cluster.png --csv cluster.csv "${series[@]}"
echo "run.sh: results in $OUT (outcome.txt, cluster.png, cluster.csv, log.*.lammps, cluster_*.dat)"
