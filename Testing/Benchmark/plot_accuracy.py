"""Plots out/bench/accuracy.csv (ShaftRadiosityAccuracyBench): true error against seconds,
log-log, one panel per scene, one curve per settings family; hollow markers are the
error the solver reported for the same run. Usage: plot_accuracy.py CSV PNG"""
import csv
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

rows = list(csv.DictReader(open(sys.argv[1])))
scenes = list(dict.fromkeys(r["scene"] for r in rows))
fig, axes = plt.subplots(1, len(scenes), figsize=(5 * len(scenes), 4.2), squeeze=False)
for ax, scene in zip(axes[0], scenes):
    families = defaultdict(list)
    for r in rows:
        if r["scene"] == scene:
            families[r["family"]].append(r)
    for k, (family, runs) in enumerate(families.items()):
        colour = "C%d" % k
        t = [max(float(r["seconds"]), 1e-6) for r in runs]
        e = [max(float(r["true_error"]), 1e-16) for r in runs]
        rep = [max(float(r["reported_error"]), 1e-16) for r in runs]
        ax.loglog(t, e, "o-", color=colour, label=family)
        ax.loglog(t, rep, "o", color=colour, mfc="none", alpha=0.6)
    ax.set_title("%s (reference: %s)" % (scene, runs[0]["reference"]), fontsize=9)
    ax.set_xlabel("seconds (1 thread)")
    ax.set_ylabel("true relative error (filled), reported (hollow)")
    ax.grid(True, which="both", alpha=0.3)
axes[0][0].legend(fontsize=7)
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=90)
print("wrote", sys.argv[2])

# The cheapest run reaching each accuracy, per scene (a markdown table for the README).
print("\n| scene | target | cheapest settings reaching it | seconds | true error | reported |")
print("|---|---|---|---|---|---|")
for scene in scenes:
    runs = [r for r in rows if r["scene"] == scene]
    for target in (1e-2, 1e-3, 1e-4):
        ok = [r for r in runs if float(r["true_error"]) <= target]
        if not ok:
            print("| %s | %g | none of the settings swept | | | |" % (scene, target))
            continue
        best = min(ok, key=lambda r: float(r["seconds"]))
        print("| %s | %g | %s (%s) | %.3g | %.2g | %.2g |" % (
            scene, target, best["setting"], best["family"], float(best["seconds"]),
            float(best["true_error"]), float(best["reported_error"])))
