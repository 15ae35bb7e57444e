#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
# Unidirectional compression at several wall speeds; writes compression.csv and compression.png (phi vs pressure,
# with the static-compression fit of Guettler et al. 2009 / Geretshauser et al. 2010 for orientation).
#   LMP=/path/to/lmp [PLUGIN=/path/to/dustaggplugin.so] [SPEEDS="1 2 4"] [NSITE=10] [OUT=./out] bash run.sh
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
. "$HERE/../common/preamble.sh"    # LMP, OUT, PY and the dustagg_* functions
dustagg_compression_sweep
