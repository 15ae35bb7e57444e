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
