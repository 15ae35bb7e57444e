# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
# The shared start of the examples' run.sh, sourced after HERE is set:
#   HERE=$(cd "$(dirname "$0")" && pwd); . "$HERE/../common/preamble.sh"
# (an example copied elsewhere needs this folder, examples/common, copied next to it).
# Requires LMP; sets OUT (default ./out) and PY (PYTHON, default /usr/bin/python3); defines the functions below.
: "${LMP:?set LMP to the LAMMPS executable}"
OUT=${OUT:-./out}
PY=${PYTHON:-/usr/bin/python3}

# LAMMPS_POTENTIALS: the folder holding dustagg.materials (pair dust/jkr looks there).
dustagg_potentials() {
  [ -f "${LAMMPS_POTENTIALS:-}/dustagg.materials" ] || {
    echo "run.sh: set LAMMPS_POTENTIALS to the folder holding dustagg.materials (potentials/ of DUSTAGG)" >&2; exit 1; }
}

# The plugin: LAMMPS_PLUGIN_PATH (LAMMPS loads dustaggplugin.so from there at start-up), or PLUGIN=/path/to/it,
# passed to the deck as -var plugin (absolute): sets the array plugvar for the lmp command line.
dustagg_plugin_var() {
  plugvar=()
  if [ -n "${PLUGIN:-}" ]; then
    [ -f "$PLUGIN" ] || { echo "run.sh: plugin $PLUGIN not found" >&2; exit 1; }
    plugvar=(-var plugin "$(cd "$(dirname "$PLUGIN")" && pwd)/$(basename "$PLUGIN")")
  else
    [ -n "${LAMMPS_PLUGIN_PATH:-}" ] || {
      echo "run.sh: set LAMMPS_PLUGIN_PATH to the folder holding dustaggplugin.so (or PLUGIN to its path)" >&2; exit 1; }
  fi
  dustagg_potentials
}

# The plugin from PLUGIN (required): LAMMPS_PLUGIN_PATH exported as its folder (decks without 'plugin load').
dustagg_plugin_path() {
  : "${PLUGIN:?set PLUGIN to the path of dustaggplugin.so}"
  dustagg_potentials
  [ -f "$PLUGIN" ] || { echo "run.sh: plugin $PLUGIN not found" >&2; exit 1; }
  LAMMPS_PLUGIN_PATH=$(cd "$(dirname "$PLUGIN")" && pwd)
  export LAMMPS_PLUGIN_PATH
}

# OUT created and made absolute; the working directory from here on.
dustagg_outdir() {
  mkdir -p "$OUT"
  OUT=$(cd "$OUT" && pwd)
  cd "$OUT"
}

# dustagg_run_outcome LABEL LOG CMD...: shows and runs CMD (on failure: the tail of LOG, exit 1), prints how long it
# took and sets OUTCOME_LINE to the last 'OUTCOME:' line of LOG (none: exit 1).
dustagg_run_outcome() {
  local label=$1 log=$2 t0 t1
  shift 2
  echo "run.sh: (cd $OUT && $*)"
  t0=$(date +%s.%N)
  if ! "$@"; then
    echo "run.sh: LAMMPS failed for $label; see $OUT/$log" >&2
    tail -n 20 "$log" >&2 || true
    exit 1
  fi
  t1=$(date +%s.%N)
  OUTCOME_LINE=$(grep -h '^OUTCOME:' "$log" | tail -n 1)
  [ -n "$OUTCOME_LINE" ] || { echo "run.sh: no OUTCOME line in $log" >&2; exit 1; }
  awk -v n="$label" -v a="$t0" -v b="$t1" 'BEGIN { printf "run.sh: %s done in %.2f s\n", n, b - a }'
}

# dustagg_show_outcome: prints outcome.txt of OUT between rulers.
dustagg_show_outcome() {
  echo "---- $OUT/outcome.txt ----"
  cat outcome.txt
  echo "--------------------------"
}

# The wall-speed sweep of compression_uni and compression_omni: in.compress of the example (HERE) at each of SPEEDS
# (default 1 2 4 m/s) with NSITE (default 10), the OUTCOME lines in outcome.txt, then the example's plot.py.
dustagg_compression_sweep() {
  SPEEDS=${SPEEDS:-"1.0 2.0 4.0"}
  NSITE=${NSITE:-10}
  dustagg_plugin_var
  dustagg_outdir
  : > outcome.txt
  for v in $SPEEDS; do
    $LMP -in "$HERE/in.compress" -log "log.v$v.lammps" "${plugvar[@]}" -var nsite "$NSITE" -var vwall "$v" \
         -var outfile "compress_v$v.dat"
    grep '^OUTCOME' "log.v$v.lammps" | tail -1 | tee -a outcome.txt
  done
  "$PY" "$HERE/plot.py" "$OUT" $SPEEDS
  echo "run.sh: results in $OUT (outcome.txt, compression.csv, compression.png)"
}

# dustagg_run_result NAME DECK ARGS...: nice -n NICE (default 10) $LMP -in DECK -log log.NAME.lammps -nocite ARGS,
# then the deck's RESULT lines, each prefixed with NAME, shown and appended to results.txt.
dustagg_run_result() {
  local name=$1 deck=$2
  shift 2
  nice -n "${NICE:-10}" $LMP -in "$deck" -log "log.$name.lammps" -nocite "$@"
  grep '^RESULT' "log.$name.lammps" | sed "s/^/$name /" | tee -a results.txt
}
