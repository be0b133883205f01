"""Plots out/bench/scaling.csv (ShaftRadiosityScalingBench): left, seconds per emitter row
of shadow-ray queries (the solver's rays replayed) against patches, one curve per method,
for the scaling rooms; right, whole-pair seconds per row at 1 and 2 threads (the
1000-box room), from THREADS_CSV when given (a run of its own on an idle machine:
`ShaftRadiosityScalingBench --only "1000 boxes" --csv ...`).
Usage: plot_scaling.py CSV PNG [THREADS_CSV]"""
import csv
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

rows = list(csv.DictReader(open(sys.argv[1])))
fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.3))

curves = defaultdict(list)
for r in rows:
    if r["estimator"] == "replay" and r["scene"].startswith("scaling room"):
        per_row = float(r["visibility_s"]) / int(r["rows"])
        curves[r["mode"]].append((int(r["patches"]), per_row))
for k, (method, points) in enumerate(curves.items()):
    points.sort()
    left.loglog([p for p, _ in points], [s for _, s in points], "o-", color="C%d" % k, label=method)
left.set_xlabel("patches (scaling room: 200, 1000, 5000 boxes)")
left.set_ylabel("seconds per emitter row, shadow queries only (1 thread)")
left.set_title("Per query, the solver's own rays (Sampled estimator)", fontsize=9)
left.grid(True, which="both", alpha=0.3)
left.legend(fontsize=7)

bars = defaultdict(dict)
thread_rows = list(csv.DictReader(open(sys.argv[3]))) if len(sys.argv) > 3 else rows
for r in thread_rows:
    if r["scene"] == "scaling room, 1000 boxes" and r["estimator"] in ("Sampled", "Exact"):
        key = "%s, %s" % (r["mode"], r["estimator"])
        bars[key][int(r["threads"])] = float(r["total_s"]) / int(r["rows"])
labels = [k for k in bars if 1 in bars[k] and 2 in bars[k]]
x = range(len(labels))
right.bar([i - 0.2 for i in x], [bars[k][1] for k in labels], 0.4, label="1 thread")
right.bar([i + 0.2 for i in x], [bars[k][2] for k in labels], 0.4, label="2 threads")
for i, k in enumerate(labels):
    right.text(i, max(bars[k][1], bars[k][2]), "%.2fx" % (bars[k][1] / bars[k][2]),
               ha="center", va="bottom", fontsize=7)
right.set_xticks(list(x))
right.set_xticklabels(labels, rotation=20, ha="right", fontsize=7)
right.set_ylabel("wall seconds per emitter row (whole pairs)")
right.set_title("1000-box room (6 868 patches): 1 thread against 2", fontsize=9)
right.legend(fontsize=7)
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=90)
print("wrote", sys.argv[2])
