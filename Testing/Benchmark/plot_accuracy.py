"""Plots out/bench/accuracy.csv (ShaftRadiosityAccuracyBench): true error against seconds,
log-log, one panel per scene, one curve per settings family; hollow markers are the
error the solver reported for the same run; a dashed line is the reference's own
standard error where it has one (Monte Carlo): true errors below it are the reference's
noise, not the solver's. Usage: plot_accuracy.py CSV PNG"""
import csv
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

rows = list(csv.DictReader(open(sys.argv[1])))
scenes = list(dict.fromkeys(r["scene"] for r in rows))
# One colour per family in every panel (a family only some scenes run, such as the
# 200-box room's default solve, would otherwise take another family's colour).
colours = {f: "C%d" % (k % 10) for k, f in enumerate(dict.fromkeys(r["family"] for r in rows))}
columns = 3
panels = (len(scenes) + columns - 1) // columns
fig, axes = plt.subplots(panels, columns, figsize=(5.2 * columns, 4.4 * panels), squeeze=False)
for ax in axes.flat[len(scenes):]:
    ax.axis("off")
for ax, scene in zip(axes.flat, scenes):
    families = defaultdict(list)
    for r in rows:
        if r["scene"] == scene:
            families[r["family"]].append(r)
    for family, runs in families.items():
        colour = colours[family]
        t = [max(float(r["seconds"]), 1e-6) for r in runs]
        e = [max(float(r["true_error"]), 1e-16) for r in runs]
        rep = [max(float(r["reported_error"]), 1e-16) for r in runs]
        ax.loglog(t, e, "o-", color=colour, label=family)
        ax.loglog(t, rep, "o", color=colour, mfc="none", alpha=0.6)
    noise = float(runs[0].get("reference_error") or 0)
    if noise > 0:
        ax.axhline(noise, color="k", ls="--", lw=0.8, label="reference's standard error")
    ax.set_title("%s (reference: %s)" % (scene, runs[0]["reference"]), fontsize=9)
    ax.set_xlabel("seconds (1 thread)")
    ax.set_ylabel("true relative error (filled), reported (hollow)")
    ax.grid(True, which="both", alpha=0.3)
handles = {}
for ax in axes.flat:
    for h, l in zip(*ax.get_legend_handles_labels()):
        handles.setdefault(l, h)
axes.flat[0].legend(list(handles.values()), list(handles.keys()), fontsize=7)
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=90)
print("wrote", sys.argv[2])

# The cheapest run reaching each accuracy, per scene (a Markdown table: ./run bench-accuracy
# writes it to docs/benchmarks/).
print("\n| scene | target | cheapest settings reaching it | seconds | true error | reported |")
print("|---|---|---|---|---|---|")
for scene in scenes:
    runs = [r for r in rows if r["scene"] == scene]
    noise = float(runs[0].get("reference_error") or 0)
    for target in (1e-2, 1e-3, 1e-4):
        if 2 * noise > target:
            print("| %s | %g | below what the reference resolves (standard error %.1g) | | | |"
                  % (scene, target, noise))
            continue
        ok = [r for r in runs if float(r["true_error"]) <= target]
        if not ok:
            print("| %s | %g | none of the settings swept | | | |" % (scene, target))
            continue
        best = min(ok, key=lambda r: float(r["seconds"]))
        print("| %s | %g | %s (%s) | %.3g | %.2g | %.2g |" % (
            scene, target, best["setting"], best["family"], float(best["seconds"]),
            float(best["true_error"]), float(best["reported_error"])))

# How the reported error compares with the true one, judged only where the reference is
# good enough to tell: its own uncertainty under a third of the true error (a closed form
# has none). A judged run is covered when its reported error is at least the true error
# and above the reference's noise; the targets are at most 1 in 20 short, and every
# estimate within 10 times the true error.
def noise(r):
    return float(r.get("reference_error") or 0)


judged = [r for r in rows if float(r["true_error"]) > 0 and noise(r) < float(r["true_error"]) / 3]
covered = [r for r in judged
           if float(r["reported_error"]) >= float(r["true_error"]) and float(r["reported_error"]) > noise(r)]
# An infinite estimate (the Disk kernel claims none) covers, but says nothing of its ratio.
ratios = sorted(float(r["reported_error"]) / float(r["true_error"]) for r in judged
                if float(r["reported_error"]) < float("inf"))
print("\nruns judged (the reference's uncertainty under a third of the true error): %d of %d"
      % (len(judged), len(rows)))
print("reported error covers the true error (and lies above the reference's noise): "
      "%d of %d judged runs" % (len(covered), len(judged)))
if ratios:
    within = sum(1 for x in ratios if 1 <= x <= 10)
    print("reported / true error: median %.3g, from %.3g to %.3g; within 1 to 10 times: %d of %d"
          % (ratios[len(ratios) // 2], ratios[0], ratios[-1], within, len(ratios)))
for r in judged:
    if r not in covered:
        print("  not covered: %s, %s, %s: true %.3g, reported %.3g"
              % (r["scene"], r["family"], r["setting"], float(r["true_error"]),
                 float(r["reported_error"])))
