"""View3D's four example inputs, as they are, against references that share no code with
either program (Testing/Python/viewfactor_references.py): our factors (vtkView3DReader and
vtkShaftRadiosityFilter's FormFactorFileName, as a user runs them) and View3D's own
output, with the time of each. Prints Markdown for docs/benchmarks/view3d-examples.md.

    view3d_examples.py [--source DIR] [--view3d PROGRAM] [--out DIR] [--repeats N]

--source (default $VIEW3D_SOURCE): View3D's source, a checkout or a bare git repository,
whose examples/ folder holds the inputs; without it the examples are skipped, saying so.
--view3d (default $VIEW3D): a View3D program built by the user; without it View3D's
columns say that it was not run. Nothing of View3D is part of this project: its files
are read from where the user keeps them and copied to --out only to run it.
"""
import argparse
import os
import statistics
import subprocess
import sys
import time

import numpy as np
import scipy.io

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "Python"))
import viewfactor_references as ref  # noqa: E402

EXAMPLES = [
    ("cube.vs3", "the unit cube", lambda: ref.unit_cube()[0]),
    ("square-obstruction.vs3", "two squares, a quarter square between", lambda: ref.square_obstruction()[0]),
    ("pinney-bean-test-4.vs3", "Pinney & Bean test 4, F 3", lambda: ref.pinney_bean()[0]),
    ("pinney-bean-test-4-f3a.vs3", "Pinney & Bean test 4, F 3a", lambda: ref.pinney_bean()[0]),
]
TARGETS = (1e-3, 1e-6)  # the default TargetError, and a tight one


def worst_row(true, reported):
    """The row whose true error is the largest share of its reported one: a row reported
    0 with any true error is the worst; a row whose error is unknown (negative) is left out."""
    known = reported >= 0
    share = np.where(reported > 0, true / np.where(reported > 0, reported, 1.0),
                     np.where(true > 0, np.inf, 0.0))
    return int(np.argmax(np.where(known, share, -1.0)))


def example_text(source, name):
    """The example's text from a checkout (examples/NAME) or a git repository (HEAD)."""
    path = os.path.join(source, "examples", name)
    if os.path.isfile(path):
        with open(path) as f:
            return f.read()
    try:
        return subprocess.run(["git", "--git-dir", source, "show", "HEAD:examples/" + name],
                              check=True, capture_output=True, text=True).stdout
    except (OSError, subprocess.CalledProcessError):
        return None


def ours(path, out, target, repeats):
    """Median seconds of read + solve + export, the matrix, and the reported row errors."""
    import shaftradiosity
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        reader = shaftradiosity.vtkView3DReader()
        reader.SetFileName(path)
        lit = shaftradiosity.vtkShaftRadiosityFilter()
        lit.SetInputConnection(reader.GetOutputPort())
        lit.SetTargetError(target)
        lit.SetFormFactorFileName(out)
        lit.Update()
        times.append(time.perf_counter() - start)
    with open(out + ".rows.csv") as f:
        reported = np.array([float(line.split(",")[6]) for line in f.readlines()[1:]])
    return statistics.median(times), scipy.io.mmread(out).toarray(), reported


def view3d(program, folder, name, repeats):
    """Median wall seconds of the View3D process (start to exit), its output matrix, its
    emissivities and whether it wrote Hottel's script-F (emit=1); None where it failed."""
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        run = subprocess.run([program, name, name + ".out"], cwd=folder, capture_output=True)
        times.append(time.perf_counter() - start)
        if run.returncode != 0:
            return None
    with open(os.path.join(folder, name + ".out")) as f:
        header = f.readline().split()
        n = int(header[5])
        f.readline()  # areas
        rows = [[float(v) for v in f.readline().split()] for _ in range(n)]
        emissivity = [float(v) for v in f.readline().split()]
    return statistics.median(times), np.array(rows), np.array(emissivity), header[4] == "1"


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--source", default=os.environ.get("VIEW3D_SOURCE", ""))
    parser.add_argument("--view3d", default=os.environ.get("VIEW3D", ""))
    parser.add_argument("--out", default="out/bench/view3d-examples")
    parser.add_argument("--repeats", type=int, default=5)
    a = parser.parse_args()
    os.makedirs(a.out, exist_ok=True)

    print("View3D's example inputs (its `examples/` folder), read as they are, against "
          "independent references; max abs diff is the largest |F - F_ref| over the matrix.")
    print()
    if not a.source:
        print("View3D's source not given (VIEW3D_SOURCE=DIR, a checkout or a bare git "
              "repository): the examples were skipped.")
        return 0
    print("View3D's examples from: `%s`; View3D: %s" % (
        a.source, "`%s` (the user's build, outside this project)" % a.view3d if a.view3d
        else "not given (VIEW3D=PROGRAM): its columns are empty"))
    print()
    check = ref.self_check()
    print("References (`Testing/Python/viewfactor_references.py`): closed forms for the cube "
          "and every wholly visible pair; the pairs the blocker or the L's re-entrant edge "
          "hides partly, by Gauss-Legendre split at the kinks. Self-check: orders 24 and 48 "
          "agree to %.1g (the room) and %.1g (the squares), the room's rows sum to 1 within "
          "%.1g, the published cube values within %.1g." % (
              check["pinney-bean orders 24 and 48"], check["square obstruction orders 24 and 48"],
              check["pinney-bean row sums"], check["published cube"]))
    print()
    print("| example | surfaces | ours, TargetError 1e-3: max abs diff | worst row: true / reported "
          "error | seconds | ours, 1e-6: max abs diff | worst row | seconds | View3D: max abs diff | "
          "View3D seconds |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    notes = []
    for name, title, reference in EXAMPLES:
        text = example_text(a.source, name)
        if text is None:
            print("| %s | not found in %s: skipped | | | | | | | | |" % (name, a.source))
            continue
        path = os.path.join(a.out, name)
        with open(path, "w") as f:
            f.write(text)
        F = reference()
        cells = []
        for target in TARGETS:
            seconds, got, reported = ours(path, os.path.join(a.out, "%s.%g.mtx" % (name, target)),
                                          target, a.repeats)
            true = abs(got - F)
            row = worst_row(true.sum(axis=1), reported)
            cells += ["%.1e" % true.max(), "%.1e / %.1e" % (true[row].sum(), reported[row]), "%.4f" % seconds]
        v = view3d(a.view3d, a.out, name, a.repeats) if a.view3d else None
        if v is None:
            cells += ["not run" if not a.view3d else "View3D failed", ""]
        else:
            seconds, got, emissivity, emit = v
            want = ref.script_f(F, emissivity) if emit else F
            cells += ["%.1e%s" % (abs(got - want).max(), " (script-F)" if emit else ""), "%.4f" % seconds]
            if emit:
                notes.append("%s asks for `emit=1`: View3D writes Hottel's script-F, compared with "
                             "the reference's, eps_i [F (I - (1 - eps) F)^-1]_ij eps_j over the "
                             "combined surfaces; ours are the geometric factors." % name)
        print("| %s (%s) | %d | %s |" % (name, title, len(F), " | ".join(cells)))
    print()
    print("The worst row is the one whose true error (the sum over the row of |F - F_ref|) is the "
          "largest share of the error the solver reports for it (the row table's row_sum_error): "
          "beyond 1 the estimate fell short.")
    print()
    print("Ours: the median of %d runs of reader, solve and export in one Python process; "
          "View3D's: the median of %d runs of its process, start to exit (it writes 6 "
          "decimals, so its differences below 5e-7 are its output's rounding). The eps of "
          "each file (View3D's convergence criterion) is the file's own; ours ignores it "
          "and takes TargetError." % (a.repeats, a.repeats))
    for note in notes:
        print()
        print(note)
    return 0


if __name__ == "__main__":
    sys.exit(main())
