"""Run by pvbatch (serial) or `mpirun -np N pvbatch --sym` (one copy per rank) from
RunMpiTest.py: lights the Cornell box and writes what this rank outputs, for the driver
to compare with an independent serial run.

    pvbatch MpiPieces.py PLUGIN OUTDIR MODE

MODE:
  serial        one process, the plain pipeline (the reference)
  whole-on-0    Cornell Box -> Shaft Radiosity under MPI: the source runs on rank 0
                only (it does not split itself), so every other rank's piece is empty
  redistribute  ids on rank 0 (cell and point index, as the global ids of a
                partitioned reader), then RedistributeDataSet and ExtractSurface spread
                the cells over every rank, then Shaft Radiosity
  redistribute-plain  the same without the ids (the plain pipeline): the cells
                carry only RedistributeDataSet's vtkOriginalCellIds
  no-emitter    redistribute-plain with the emission zeroed: an error, judged globally
  empty         an empty scene on every rank: an error, judged globally
  two-components  redistribute-plain, then a 2-component Emission on rank 1's piece
                only: refused there

Writes OUTDIR/radiosity_<rank>.vtp (this rank's piece of the Shaft Radiosity output),
OUTDIR/shaft_<rank>.vtp (Shaft Geometry, port 0), OUTDIR/occupancy_<rank>.vtp (the
Occupancy Grid's surface) and OUTDIR/done_<rank> last.
"""
import os
import sys

import paraview.simple as simple
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
from vtkmodules.vtkParallelCore import vtkMultiProcessController

plugin, outdir, mode = sys.argv[1:4]
simple.LoadPlugin(plugin, remote=False, ns=globals())
controller = vtkMultiProcessController.GetGlobalController()
rank = controller.GetLocalProcessId() if controller else 0
ranks = controller.GetNumberOfProcesses() if controller else 1
make = lambda name: getattr(simple, name, None) or globals()[name]

# Small enough for a test (subdivisions 4: the two blocks and the light, 178 patches),
# large enough for shadows across the ranks' pieces.
box = make("CornellBox")(Subdivisions=4)
scene = box
if mode == "redistribute":
    # Global ids as a partitioned reader gives them: the serial cell and point index.
    # On rank 0 only, where the source ran; the other ranks' pieces are empty here.
    ids = simple.ProgrammableFilter(Input=box)
    ids.Script = """
from vtkmodules.vtkCommonCore import vtkIdTypeArray
inp = self.GetPolyDataInput()
out = self.GetPolyDataOutput()
out.ShallowCopy(inp)
for count, attributes, name in ((inp.GetNumberOfCells(), out.GetCellData(), "SerialCellId"),
                                (inp.GetNumberOfPoints(), out.GetPointData(), "SerialPointId")):
    a = vtkIdTypeArray()
    a.SetName(name)
    a.SetNumberOfTuples(count)
    for i in range(count):
        a.SetValue(i, i)
    attributes.SetGlobalIds(a)
"""
    redistributed = simple.RedistributeDataSet(Input=ids)
    scene = simple.ExtractSurface(Input=redistributed)
elif mode in ("redistribute-plain", "no-emitter", "two-components"):
    if mode == "no-emitter":
        box = simple.ProgrammableFilter(Input=box)
        box.Script = """
out = self.GetPolyDataOutput()
out.ShallowCopy(self.GetPolyDataInput())
e = out.GetCellData().GetArray("Emission")
if e is not None:
    e = e.NewInstance(); e.DeepCopy(out.GetCellData().GetArray("Emission")); e.Fill(0.0)
    out.GetCellData().AddArray(e)
"""
    scene = simple.ExtractSurface(Input=simple.RedistributeDataSet(Input=box))
    if mode == "two-components":
        scene = simple.ProgrammableFilter(Input=scene)
        scene.Script = """
from vtkmodules.vtkCommonCore import vtkDoubleArray
from vtkmodules.vtkParallelCore import vtkMultiProcessController
out = self.GetPolyDataOutput()
out.ShallowCopy(self.GetPolyDataInput())
if vtkMultiProcessController.GetGlobalController().GetLocalProcessId() == 1:
    e = vtkDoubleArray(); e.SetName("Emission"); e.SetNumberOfComponents(2)
    e.SetNumberOfTuples(out.GetNumberOfCells()); e.Fill(1.0)
    out.GetCellData().AddArray(e)
"""
elif mode == "empty":
    box = scene = simple.ProgrammableFilter(Input=box)
    box.Script = "self.GetPolyDataOutput().Initialize()"
elif mode not in ("serial", "whole-on-0"):
    sys.exit("unknown mode " + mode)

lit = make("ShaftRadiosity")(Input=scene)
if os.environ.get("SR_MPI_SOLVER"):
    lit.Solver = os.environ["SR_MPI_SOLVER"]
# The light (cells 80..83 of this box) against a floor patch: the shaft of one pair.
shaft = make("ShaftGeometry")(Input=scene, EmitterId=81, ReceiverId=5)
grid = make("OccupancyGridOpenVDB")(Input=scene)


def write(proxy, name):
    proxy.UpdatePipeline()
    data = proxy.GetClientSideObject().GetOutputDataObject(0)
    if data.GetNumberOfPoints() == 0:
        data = vtkPolyData()  # written with an empty Points element: read back quietly
        data.SetPoints(vtkPoints())
    writer = vtkXMLPolyDataWriter()
    writer.SetInputData(data)
    writer.SetDataModeToBinary()  # doubles exactly, not as printed text
    writer.SetFileName(os.path.join(outdir, "%s_%d.vtp" % (name, rank)))
    if not writer.Write():
        sys.exit("cannot write " + name)
    print("rank %d/%d %s: %d cells, %d points" % (
        rank, ranks, name, data.GetNumberOfCells(), data.GetNumberOfPoints()), flush=True)


write(scene, "input")
write(lit, "radiosity")
if mode not in ("no-emitter", "empty", "two-components"):
    write(shaft, "shaft")
    write(grid, "occupancy")
open(os.path.join(outdir, "done_%d" % rank), "w").close()
