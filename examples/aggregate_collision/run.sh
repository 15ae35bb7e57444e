#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
# Two aggregates colliding at several speeds; classifies each outcome, writes outcome.csv and one PNG per run.
#   LMP=/path/to/lmp [PLUGIN=/path/to/dustaggplugin.so] [METHOD=bam1] [N=500] [SPEEDS="2 5"] [B=0.0] [TCROSS=1.5] [OUT=./out]
#   [NP=2 (MPI ranks)] [PYTHON=/usr/bin/python3] bash run.sh
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
. "$HERE/../common/preamble.sh"    # LMP, OUT, PY and the dustagg_* functions
METHOD=${METHOD:-bam1}; N=${N:-500}; SPEEDS=${SPEEDS:-"2.0 5.0"}; TCROSS=${TCROSS:-1.5}; B=${B:-0.0}; NP=${NP:-1}
dustagg_plugin_var
run=($LMP)
[ "$NP" -gt 1 ] && run=(mpirun --oversubscribe $( [ "$(id -u)" = 0 ] && echo --allow-run-as-root ) -np "$NP" $LMP)
dustagg_outdir
rm -f outcome.csv
for v in $SPEEDS; do
  p="${METHOD}_N${N}_v${v}_b${B}"
  "${run[@]}" -in "$HERE/in.aggregate_collision" -log "log.$p.lammps" "${plugvar[@]}" -var method "$METHOD" \
       -var N "$N" -var vimp "$v" -var b "$B" -var tcross "$TCROSS" -var out "$p"
  grep '^OUTCOME' "log.$p.lammps" | tail -1
  "$PY" "$HERE/plot.py" --prefix "$p" --png "$p.png" --csv outcome.csv --label "$p"
done
echo "run.sh: results in $OUT (outcome.csv, *.png, *.dat, *.dump, log.*.lammps)"
