#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
# DUSTAGG example: two ice monomers colliding head-on below and above the sticking velocity v_s.
#
# Usage:  LMP=/path/to/lmp [OUT=./out] [PYTHON=/usr/bin/python3] ./run.sh      (copy it anywhere with ../common)
#   LMP                LAMMPS executable (may be a command with arguments, e.g. "mpirun -np 1 lmp"); set
#                      LD_LIBRARY_PATH yourself if it needs one
#   LAMMPS_PLUGIN_PATH folder holding dustaggplugin.so (LAMMPS loads it at start-up); or PLUGIN=/path/to/it
#   LAMMPS_POTENTIALS  folder holding dustagg.materials (pair dust/jkr looks there, as LAMMPS does for potentials)
#   OUT     scratch output directory (default ./out): logs, time series, outcome.txt, energy.png, energy.csv,
#           outcomes.csv
#   PYTHON  a python3 with matplotlib (default /usr/bin/python3)
#   NPERIOD, NDIV  run length in normal periods and steps per period (defaults of the deck: 30 and 2000)
# Runs vfactor = 0.97 (expect: stuck), 1.03 and 2.0 (expect: separated, e = sqrt(1 - 1/vfactor^2)).
set -euo pipefail

HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
. "$HERE/../common/preamble.sh"    # LMP, OUT, PY and the dustagg_* functions
VFACTORS=(0.97 1.03 2.0)
NPERIOD=${NPERIOD:-30}; NDIV=${NDIV:-2000}

dustagg_plugin_var
dustagg_outdir
rm -f outcome.txt

series=()
for vf in "${VFACTORS[@]}"; do
  ts="energy_vf${vf}.dat"
  rm -f "$ts"
  cmd=($LMP -in "$HERE/in.two_monomers" -log "log.vf${vf}.lammps" "${plugvar[@]}" -var vfactor "$vf" -var nperiod "$NPERIOD" -var ndiv "$NDIV" -var tsfile "$ts")
  dustagg_run_outcome "vfactor $vf" "log.vf${vf}.lammps" "${cmd[@]}"
  echo "$OUTCOME_LINE" >> outcome.txt
  series+=("$ts")
done

dustagg_show_outcome
"$PY" "$HERE/plot.py" --outcome outcome.txt --png energy.png --csv energy.csv --summary outcomes.csv "${series[@]}"
echo "run.sh: results in $OUT (outcome.txt, energy.png, energy.csv, outcomes.csv, log.vf*.lammps, energy_vf*.dat)"
