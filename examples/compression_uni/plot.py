#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
"""Filling factor against the pressure on the moving wall, one curve per wall speed (compression_uni).

The plot and compression.csv: compression_plot() of examples/common/dustagg_examples.py (every interval, the
impact transient in grey, a symmetric-log axis).

For orientation only, the static-compression fit of Guettler et al. 2009 (ApJ 701, 130) as used by Geretshauser et al.
2010 (A&A 513, A58): Sigma(phi) = p_m [(phi2 - phi1)/(phi2 - phi) - 1]^(Delta ln 10), p_m = 13 kPa, Delta = 0.58,
phi1 = 0.12, phi2 = 0.58, measured on RBD SiO2 cakes (r = 0.76 um) pressed slowly by a piston; the sample here is a
small lattice-derived block compressed at m/s (see README: what not to read into it).
Usage: plot.py OUTDIR SPEED..."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import dustagg_examples as dx  # noqa: E402


def main():
    out, speeds = sys.argv[1], sys.argv[2:]
    phis = [0.13 + 0.0025 * k for k in range(int((0.56 - 0.13) / 0.0025))]
    reference = (phis, [dx.guettler(p) for p in phis], "static fit, RBD cakes (Güttler 2009 / Geretshauser 2010)")
    dx.compression_plot(out, speeds, ["p_top", "p_bottom"], "p_top", "wall", "pressure on the moving wall",
                        "unidirectional compression, SiO2 0.6 µm (Seizinger set), each interval's mean", reference)


if __name__ == "__main__":
    main()
