# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
# What the examples' report.sh (sources of validation/report.py) share, sourced after here/HERE is set:
#   here=$(cd "$(dirname "$0")" && pwd); . "$here/../common/report_preamble.sh"

# dustagg_report_dirs OUTDIR: out (OUTDIR, created, absolute), py (PYTHON, default /usr/bin/python3) and work (a
# scratch folder, removed on exit).
dustagg_report_dirs() {
  out=${1:?usage: report.sh OUTDIR}
  py=${PYTHON:-/usr/bin/python3}
  mkdir -p "$out"; out=$(cd "$out" && pwd)
  work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
}

# dustagg_mpi_lmp: the command of LMP (default lmp) through mpirun on DUSTAGG_NP ranks (default 4), with
# --allow-run-as-root --oversubscribe as root.
dustagg_mpi_lmp() {
  local root=""
  [ "$(id -u)" = 0 ] && root="--allow-run-as-root --oversubscribe "
  echo "mpirun $root-np ${DUSTAGG_NP:-4} ${LMP:-lmp}"
}

# dustagg_report_run_sh OUTDIR NAME: the example's run.sh (in HERE) with OUT=OUTDIR/NAME_run, its report rows in
# OUTDIR/rows.csv and its PNG in OUTDIR; sets D (OUTDIR, absolute).
dustagg_report_run_sh() {
  mkdir -p "$1"; D=$(cd "$1" && pwd)
  OUT="$D/$2_run" ROWS="$D/rows.csv" PNG="$D" bash "$HERE/run.sh"
}

# dustagg_report_dry NAME: prints the run.sh command line of a dry run (LMP and the sizes set in the environment).
dustagg_report_dry() {
  local sizes="${CASES:+CASES=\"$CASES\" }${SPEEDS:+SPEEDS=\"$SPEEDS\" }${H:+H=$H }${RS:+RS=$RS }"
  echo "$1: LMP=\"${LMP:-lmp}\" L=${L:-default} ${sizes}bash $HERE/run.sh"
}
