"""The Cornell box lit under MPI, its cells spread over the ranks as after a partitioned
reader:

    mpirun -np 2 pvbatch --sym Examples/mpi_cornell_box.py [SUBDIVISIONS] [OUT.pvtp]
    pvbatch Examples/mpi_cornell_box.py [SUBDIVISIONS]          # the same, serial

(with PV_PLUGIN_PATH=build/lib/paraview-5.11/plugins/ShaftRadiosity, or `./run` sets it;
as root OpenMPI also wants --allow-run-as-root). Rank 0 prints how long the filter took
and every rank its piece and its peak memory; OUT.pvtp, when given, is written by every
rank (one .vtp piece each).
"""
import resource
import sys
import time

import paraview.simple as simple
from vtkmodules.vtkParallelCore import vtkMultiProcessController

controller = vtkMultiProcessController.GetGlobalController()
rank = controller.GetLocalProcessId() if controller else 0
ranks = controller.GetNumberOfProcesses() if controller else 1
make = lambda name: getattr(simple, name, None) or globals()[name]
subdivisions = int(sys.argv[1]) if len(sys.argv) > 1 else 8

box = make("CornellBox")(Subdivisions=subdivisions)  # runs on rank 0 only
# Spread the cells over the ranks. RedistributeDataSet numbers the cells it moves
# (GlobalCellIds, the order it got them in), which the filter uses to solve the pieces
# in their serial order.
scene = simple.ExtractSurface(Input=simple.RedistributeDataSet(Input=box))
scene.UpdatePipeline()
lit = make("ShaftRadiosity")(Input=scene)
if controller:
    controller.Barrier()
start = time.perf_counter()
lit.UpdatePipeline()
seconds = time.perf_counter() - start
piece = lit.GetClientSideObject().GetOutputDataObject(0)
peak_mib = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
print("rank %d/%d: %d of the cells, peak memory %.0f MiB" % (
    rank, ranks, piece.GetNumberOfCells(), peak_mib), flush=True)
if rank == 0:
    patches = piece.GetFieldData().GetArray("Patches")
    print("Shaft Radiosity on %d rank(s): %.2f s for %d patches" % (
        ranks, seconds, patches.GetValue(0) if patches else 0), flush=True)
if len(sys.argv) > 2:
    simple.SaveData(sys.argv[2], proxy=lit)
