"""How soon an abort is seen: solves the Cornell box at SUBDIVISIONS (24: about 3500
patches, minutes of work), sets AbortExecute after SECONDS from a progress observer (as
ParaView's abort button does), and reports the gaps between progress callbacks: an abort
set at any moment is seen at the next one.

usage: ./run python Testing/Benchmark/abort_latency.py [SUBDIVISIONS] [SECONDS]"""
import sys
import time

import shaftradiosity

subdivisions = int(sys.argv[1]) if len(sys.argv) > 1 else 24
after = float(sys.argv[2]) if len(sys.argv) > 2 else 20.0
box = shaftradiosity.vtkCornellBoxSource()
box.SetSubdivisions(subdivisions)
solve = shaftradiosity.vtkShaftRadiosityFilter()
solve.SetInputConnection(box.GetOutputPort())
stamps = []


def on_progress(obj, _event):
    stamps.append(time.time())
    if stamps[-1] - stamps[0] > after:
        obj.SetAbortExecute(1)


solve.AddObserver("ProgressEvent", on_progress)
start = time.time()
solve.Update()
seconds = time.time() - start
gaps = sorted(b - a for a, b in zip(stamps, stamps[1:]))
print("%d input cells, aborted after %.1f s: %d output cells, %d progress callbacks, "
      "largest gap %.3f s, median %.3f s"
      % (box.GetOutput().GetNumberOfCells(), seconds, solve.GetOutput().GetNumberOfCells(),
         len(stamps), gaps[-1] if gaps else 0.0, gaps[len(gaps) // 2] if gaps else 0.0))
