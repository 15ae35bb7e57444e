# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
"""Helpers the bench drivers share: the default lmp binary (the LAMMPS that scripts/get_lammps.sh builds) and a
CSV writer for rows of dicts with the union of their keys (in first-seen order) as the header.  The drivers put
bench/ on sys.path and import this module."""
import csv, glob, os


def default_lmp():
    c = sorted(glob.glob(os.path.expanduser("~/.cache/dustagg/lammps-20250204*/bin/lmp")))
    return c[0] if c else "lmp"


def write_rows(path, rows):
    keys = []
    for row in rows:
        keys += [k for k in row if k not in keys]
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        w.writerows(rows)
