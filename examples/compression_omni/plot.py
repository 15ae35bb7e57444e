#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
"""Filling factor against the mean pressure of the six walls, one curve per wall speed (compression_omni).

The plot and compression.csv: compression_plot() of examples/common/dustagg_examples.py (every interval, the
impact transient in grey, a symmetric-log axis).

No literature curve is drawn: the static-compression fit of Guettler et al. 2009 / Geretshauser et al. 2010 that
compression_uni shows was measured by pressing RBD cakes with a piston, not for a sample confined on all sides, and
no omnidirectional fit for this material and sample is at hand (README: what not to read into it).
Usage: plot.py OUTDIR SPEED..."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import dustagg_examples as dx  # noqa: E402


def main():
    out, speeds = sys.argv[1], sys.argv[2:]
    reference = None    # no omnidirectional fit (see above)
    dx.compression_plot(out, speeds, ["p_mean", "p_x", "p_y", "p_z"], "p_mean", "walls",
                        "mean pressure of the six walls",
                        "omnidirectional compression, SiO2 0.6 µm (Seizinger set), each interval's mean", reference)


if __name__ == "__main__":
    main()
