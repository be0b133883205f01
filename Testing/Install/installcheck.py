"""Checks shared by the install tests (Testing/Install): that a lit Cornell box is
what it should be, and that the code running came from the install prefix and not
from the build tree (the build's RUNPATHs or PYTHONPATH would hide a broken install).
"""
import math
import os


def fail(message):
    raise SystemExit("FAIL: " + message)


def check_lit_cornell_box(mesh, expected_cells):
    """mesh: vtkPolyData from the radiosity filter. Cell count, a finite 3-component
    cell array Radiosity, light on the walls, and every emitting cell brighter than
    every other (the light is the brightest thing in the box)."""
    if mesh.GetNumberOfCells() != expected_cells or expected_cells == 0:
        fail("%d cells, expected %d" % (mesh.GetNumberOfCells(), expected_cells))
    cells = mesh.GetCellData()
    radiosity, emission = cells.GetArray("Radiosity"), cells.GetArray("Emission")
    if radiosity is None or radiosity.GetNumberOfComponents() != 3:
        fail("no 3-component cell array Radiosity")
    if emission is None:
        fail("no cell array Emission")
    emitters, others = [], []
    for i in range(mesh.GetNumberOfCells()):
        b = sum(radiosity.GetTuple(i))
        if not math.isfinite(b) or b < 0:
            fail("cell %d: radiosity %r" % (i, radiosity.GetTuple(i)))
        (emitters if sum(emission.GetTuple(i)) > 0 else others).append(b)
    if not emitters or not others:
        fail("%d emitting and %d other cells" % (len(emitters), len(others)))
    if not max(others) > 0:
        fail("no light reaches the walls")
    if not min(emitters) > max(others):
        fail("an emitter (%g) is not brighter than the brightest wall (%g)"
             % (min(emitters), max(others)))
    return min(emitters), max(others)


def mapped_files():
    """The files this process has mapped (its shared libraries and modules)."""
    with open("/proc/self/maps") as maps:
        return {line.split(None, 5)[5].strip() for line in maps
                if len(line.split(None, 5)) == 6 and "/" in line}


def check_loaded_from(prefix, build, names):
    """Each library in names is mapped from inside prefix, and nothing is mapped
    from the build tree."""
    prefix, build = os.path.realpath(prefix), os.path.realpath(build)
    files = mapped_files()
    for name in names:
        hits = [f for f in files if os.path.basename(f) == name]
        if not hits:
            fail("%s is not loaded" % name)
        outside = [f for f in hits if not os.path.realpath(f).startswith(prefix + "/")]
        if outside:
            fail("%s loaded from outside the install: %s" % (name, outside))
    from_build = [f for f in files if os.path.realpath(f).startswith(build + "/")
                  and not os.path.realpath(f).startswith(prefix + "/")]
    if from_build:
        fail("loaded from the build tree: %s" % sorted(from_build))
