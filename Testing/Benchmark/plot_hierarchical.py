"""Plots out/bench/hierarchical.csv (ShaftRadiosityHierarchicalBench): wall seconds against
patches, log-log, one panel per scene family, gathering and hierarchical side by side;
filled markers measured, hollow ones the bench's estimates for the sizes it skipped, with
each curve's fitted exponent (measured sizes only) in its label.
Usage: plot_hierarchical.py CSV PNG"""
import csv
import math
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def slope(points):
    """Least-squares slope of log seconds against log patches; None under 2 points."""
    if len(points) < 2:
        return None
    xs = [math.log(n) for n, _ in points]
    ys = [math.log(t) for _, t in points]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    d = sum((x - mx) ** 2 for x in xs)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / d if d > 0 else None


rows = list(csv.DictReader(open(sys.argv[1])))
families = list(dict.fromkeys(r["family"] for r in rows))
fig, axes = plt.subplots(1, len(families), figsize=(4.2 * len(families), 4), squeeze=False)
for ax, family in zip(axes[0], families):
    for k, solver in enumerate(("gathering", "hierarchical")):
        measured, estimated = [], []
        for r in rows:
            if r["family"] != family or r["solver"] != solver:
                continue
            if r["status"] == "ran":
                measured.append((int(r["patches"]), float(r["seconds"])))
            elif float(r["estimated_s"]) > 0:
                estimated.append((int(r["patches"]), float(r["estimated_s"])))
        p = slope(measured)
        label = solver + ("" if p is None else ", p = %.2f" % p)
        color = "C%d" % k
        if measured:
            ax.loglog(*zip(*sorted(measured)), "o-", color=color, label=label)
        if estimated:
            ax.loglog(*zip(*sorted(estimated)), "o", mfc="none", color=color,
                      label=solver + ", estimated (skipped)")
    ax.set_title(family, fontsize=9)
    ax.set_xlabel("patches")
    ax.set_ylabel("wall seconds (2 threads)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=90)
print("wrote", sys.argv[2])
