"""The largest scene solved: the Cornell box at SUBDIVISIONS through the radiosity filter
at default properties, with its wall time, peak memory (this process's maximum resident
set) and the solver's own report. Not a test: minutes of work.

usage: ./run python Testing/Benchmark/largest_scene.py [SUBDIVISIONS]"""
import resource
import sys
import time

import shaftradiosity

subdivisions = int(sys.argv[1]) if len(sys.argv) > 1 else 16
box = shaftradiosity.vtkCornellBoxSource()
box.SetSubdivisions(subdivisions)
box.Update()
before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
solve = shaftradiosity.vtkShaftRadiosityFilter()
solve.SetInputConnection(box.GetOutputPort())
start = time.time()
solve.Update()
seconds = time.time() - start
peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
out = solve.GetOutput()
field = out.GetFieldData()


def value(name):
    array = field.GetArray(name)
    return array.GetValue(0) if array is not None else float("nan")


print("Cornell box, subdivisions %d: %d cells, %.1f s, peak resident memory %.0f MiB "
      "(%.0f MiB before the solve); solver %s, %d iterations, ErrorEstimate %.3g"
      % (subdivisions, out.GetNumberOfCells(), seconds, peak, before,
         {0: "progressive", 1: "gathering"}.get(int(value("SolverUsed")), "?"),
         value("Iterations"), value("ErrorEstimate")))
