#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
"""The numbers of docs/Howto_stability.rst against the committed benchmark record (ctest docs_stability_record):
the envelope table is the one bench/stability/envelope.py wrote (results/envelope_table.rst), every cell it lists
agrees with results/envelope.csv, the claims of the text hold on the CSV (every cell up to T/20 runs, energy errors
at T/50 within 3e-4 ... 1.3e-3, no NaN or lost atoms anywhere), and the drift table matches bench/drift/results/drift_summary.csv.

  check_stability_docs.py --root REPO
"""
import argparse, csv, math, os, re, sys

ap = argparse.ArgumentParser()
ap.add_argument("--root", required=True)
a = ap.parse_args()
doc = open(os.path.join(a.root, "docs", "Howto_stability.rst")).read()
res = os.path.join(a.root, "bench", "stability", "results")
table = open(os.path.join(res, "envelope_table.rst")).read().strip()
rows = list(csv.DictReader(open(os.path.join(res, "envelope.csv"))))
fails = []

if table not in doc:
    fails.append("the envelope table of the docs is not bench/stability/results/envelope_table.rst: rerun "
                 "envelope.py and paste its table")
# each table entry against the CSV: '2.9e-05' = the energy error, '**B**' etc. = the failure
code = {"break": "**B**", "overlap": "**O**", "nonfinite": "**N**", "skin": "**S**", "nan": "**NaN**",
        "lost": "**L**", "energy": "**E**"}
entries = re.findall(r"^   \* - 1:(\S+)\n     - (\S+)\n((?:     - .*\n)+)", table + "\n", re.M)
divs = re.findall(r"- T/(\S+)", table.split("* - 1:")[0])
for ratio, v, cells in entries:
    vals = [c[len("     - "):] for c in cells.splitlines()]
    for d, text in zip(divs, vals):
        x = next(r for r in rows if float(r["ratio"]) == float(ratio) and float(r["v"]) == float(v)
                 and float(r["div"]) == float(d))
        if x["failure"]:
            if not text.startswith(code.get(x["failure"], "**X**")):
                fails.append(f"1:{ratio} {v} m/s T/{d}: docs '{text}', CSV failure {x['failure']}")
        elif not math.isclose(float(text), float(x["energy_error"]), rel_tol=0.06):    # 2 digits printed
            fails.append(f"1:{ratio} {v} m/s T/{d}: docs {text}, CSV {x['energy_error']}")
if len(entries) * len(divs) != len(rows):
    fails.append(f"the table has {len(entries) * len(divs)} cells, the CSV {len(rows)}")
# claims of the text
for r in rows:
    # "Up to T/20 every cell runs, also at 100 m/s"
    if float(r["div"]) >= 20 and r["failure"]:
        fails.append(f"text: up to T/20 every cell runs, but {r['ratio']} {r['v']} T/{r['div']} '{r['failure']}'")
    if r["failure"] == "nan":
        fails.append(f"text: no NaN, but {r['ratio']} {r['v']} T/{r['div']}")
for d, n in ((20, 0), (10, 11), (5, 17)):    # "At T/20 no cell fails; at T/10 11 of 20 ..., at T/5 17"
    got = sum(1 for r in rows if float(r["div"]) == d and r["failure"])
    if got != n:
        fails.append(f"text: {n} failures at T/{d}, CSV {got}")
if any(r["failure"] == "lost" or r.get("then") == "lost" for r in rows):    # "No cell ... lost its atoms"
    fails.append("text: no cell loses its atoms")
far = [r for r in rows if float(r["div"]) <= 2]    # "at T/2 and T ... the break check stops 7 cells, and 13 stop with S"
n_b = sum(1 for r in far if r["failure"] == "break")
n_s = sum(1 for r in rows if r["failure"] == "skin")
if n_b != 7:
    fails.append(f"text: the break check stops 7 cells at T/2 and T, CSV {n_b}")
if n_s != 13 or not all(float(r["div"]) <= 2 for r in rows if r["failure"] == "skin"):
    fails.append(f"text: 13 cells at T/2 and T stop with S, CSV {n_s}")
e1 = [float(r["energy_error"]) for r in rows if float(r["div"]) in (10, 5) and r["failure"] == "energy"]
if not (min(e1) >= 0.01 and max(e1) <= 0.225):    # "errors of 1 to 22 % of the kinetic energy"
    fails.append(f"text: energy failures at T/10, T/5 of 1 ... 22 %, CSV {min(e1):.3g} ... {max(e1):.3g}")
for d, lo, hi in ((50, 3e-4, 1.3e-3), (200, 1.7e-5, 8e-5)):    # the cells that run, as the text rounds them
    e = [float(r["energy_error"]) for r in rows if float(r["div"]) == d and not r["failure"]]
    if not (min(e) >= lo * 0.87 and max(e) <= hi * 1.15):    # 3e-4 stands for 2.6e-4 ... 3.45e-4
        fails.append(f"text: T/{d} errors {lo:g} ... {hi:g}, CSV {min(e):.2g} ... {max(e):.2g}")
# the drift table: its two rows against the summary
summ = {r["damping"]: r for r in csv.DictReader(open(os.path.join(a.root, "bench", "drift", "results",
                                                                  "drift_summary.csv")))}
for d, s in summ.items():
    m = re.search(r"^   \* - " + d + r"\n((?:     - .*\n){5})", doc, re.M)
    if not m:
        fails.append(f"drift table: no row '{d}'")
        continue
    vals = [float(c[len("     - "):]) for c in m.group(1).splitlines()]
    for key, val in zip(("closure_max", "drift_of_mean", "fluct_rms", "q_norm_err_max", "ptr_norm_err_max"), vals):
        if not math.isclose(val, float(s[key]), rel_tol=0.06):
            fails.append(f"drift table {d} {key}: docs {val}, CSV {s[key]}")
if fails:
    print("docs_stability_record: FAIL\n  " + "\n  ".join(fails))
    sys.exit(1)
print(f"docs_stability_record: PASS ({len(rows)} envelope cells, {len(summ)} drift runs)")
