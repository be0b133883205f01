"""ParaView.MPI: the filters under `mpirun -np N pvbatch --sym` against an independent
serial pvbatch run of the same pipeline (MpiPieces.py writes what each rank outputs).

    RunMpiTest.py PVBATCH MPIEXEC PLUGIN WORKDIR

Runs, each in its own folder: serial; 2 ranks with the whole scene on rank 0 (rank 1's
piece empty); 2 and 3 ranks with the cells redistributed, with global ids and (2 ranks)
without, as RedistributeDataSet leaves them; serial, 2 and 3 ranks redistributed under
the hierarchical solver. Then checks, per run:
- no rank printed an error (an empty piece must not say "Empty input", a piece without
  the light must not say "No emitter"),
- Shaft Radiosity: every serial cell comes back exactly once over the ranks, each rank
  outputs its own piece only, and every cell array (Radiosity, Irradiance,
  RadiosityError, FormFactorRowSum) and the point data Radiosity (also on points that
  several ranks' pieces share) equal serial bit for bit; the field data too;
  without global point ids the points that pieces share by position are left out and
  the filter must have warned about them,
- Shaft Geometry and Occupancy Grid: rank 0 outputs what serial does (the shaft only
  where cell ids are serial ones: whole scene on rank 0), every other rank nothing,
- bad input judged on the whole scene: no emitter anywhere (the light zeroed, pieces
  spread), an empty scene on every rank: the error said once (by rank 0), every output
  empty, the run itself fine; a 2-component Emission on rank 1's piece: refused
  there, rank 0 says rank 1 refused, every output empty.
"""
import os
import shutil
import subprocess
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

pvbatch, mpiexec, plugin, workdir = sys.argv[1:5]
script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "MpiPieces.py")
RTOL = 0.0  # bit for bit: the solve is the serial one, and the doubles travel as bytes
CELL_ARRAYS = ("Radiosity", "Irradiance", "RadiosityError", "FormFactorRowSum")
TIMINGS = ("SolveSeconds", "VisibilitySeconds")  # differ from run to run
failures = []


def fail(message):
    print("FAIL", message, flush=True)
    failures.append(message)


def run(mode, ranks, expect_errors=None, solver=None):
    folder = os.path.join(workdir, "%s_%d%s" % (mode, ranks, "_" + solver if solver else ""))
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder)
    command = [pvbatch, "--force-offscreen-rendering", script, plugin, folder, mode]
    if ranks > 1:
        launcher = [mpiexec, "--oversubscribe", "-np", str(ranks)]
        if os.getuid() == 0:
            launcher.append("--allow-run-as-root")
        command = launcher + [pvbatch, "--sym"] + command[1:]
    env = dict(os.environ, PV_PLUGIN_PATH="", SR_MPI_SOLVER=solver or "",
               OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_rmaps_base_oversubscribe="1")
    done = subprocess.run(command, capture_output=True, text=True, env=env, timeout=400)
    sys.stdout.write(done.stdout[-3000:])
    log = done.stdout + done.stderr
    if done.returncode != 0:
        fail("%s on %d ranks exited %d:\n%s" % (mode, ranks, done.returncode, done.stderr[-3000:]))
    for message, times in (expect_errors or {}).items():
        if log.count(message) != times:
            fail("%s on %d ranks printed %r %d times, expected %d:\n%s" % (
                mode, ranks, message, log.count(message), times, log[-3000:]))
    markers = ("ERR|", "ERROR", "Empty input", "No emitter", "Traceback")
    if expect_errors:
        markers = ("Traceback",) + (() if "refused" in "".join(expect_errors) else ("refused",))
    for marker in markers:
        if marker in log:
            fail("%s on %d ranks printed %r:\n%s" % (mode, ranks, marker, log[-3000:]))
    for r in range(ranks):
        if not os.path.exists(os.path.join(folder, "done_%d" % r)):
            fail("%s: rank %d did not finish" % (mode, r))
    return folder, log


def read(folder, name, rank):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(folder, "%s_%d.vtp" % (name, rank)))
    reader.Update()
    return reader.GetOutput()


def array(attributes, name):
    a = attributes.GetArray(name)
    if a is None:
        return None
    values = vtk_to_numpy(a).astype(float)
    return values.reshape(a.GetNumberOfTuples(), a.GetNumberOfComponents())


def close(got, want):
    """Value by value, to RTOL relative (exact zeros must stay zero)."""
    return got.shape == want.shape and bool(
        np.all(np.abs(got - want) <= RTOL * np.maximum(np.abs(got), np.abs(want))))


def field_values(data):
    fd = data.GetFieldData()
    out = {}
    for i in range(fd.GetNumberOfArrays()):
        a = fd.GetArray(i)
        if a is not None and a.GetName() not in TIMINGS:
            out[a.GetName()] = vtk_to_numpy(a).astype(float)
    return out


def check_radiosity(serial, folder, mode, ranks):
    ref = read(serial, "radiosity", 0)
    n = ref.GetNumberOfCells()
    ref_fields = field_values(ref)
    boundary_positions[0] = 0
    seen = np.zeros(n, dtype=int)
    points_seen = {}  # serial point -> ranks holding a copy
    nonempty = 0
    for r in range(ranks):
        piece = read(folder, "radiosity", r)
        given = read(folder, "input", r)
        tag = "%s/%d ranks, rank %d" % (mode, ranks, r)
        if piece.GetNumberOfCells() != given.GetNumberOfCells() or \
                piece.GetNumberOfPoints() != given.GetNumberOfPoints():
            fail("%s: output has %d cells, %d points; its piece %d, %d" % (
                tag, piece.GetNumberOfCells(), piece.GetNumberOfPoints(),
                given.GetNumberOfCells(), given.GetNumberOfPoints()))
            continue
        if piece.GetNumberOfCells() == 0:
            continue
        nonempty += 1
        if mode == "redistribute":
            cells = array(piece.GetCellData(), "SerialCellId")
            points = array(piece.GetPointData(), "SerialPointId")
            if cells is None or points is None:
                fail("%s: the serial ids did not come through" % tag)
                continue
            cells = cells[:, 0].astype(int)
            points = points[:, 0].astype(int)
        elif mode == "redistribute-plain":
            # Cells by vtkOriginalCellIds (the box was whole on rank 0), points through
            # the cells: vertex j of a cell is vertex j of its serial cell.
            cells = array(piece.GetCellData(), "vtkOriginalCellIds")[:, 0].astype(int)
            points = np.full(piece.GetNumberOfPoints(), -1)
            for i, s in enumerate(cells):
                mine, theirs = piece.GetCell(i).GetPointIds(), ref.GetCell(s).GetPointIds()
                for j in range(mine.GetNumberOfIds()):
                    points[mine.GetId(j)] = theirs.GetId(j)
        else:
            cells = np.arange(piece.GetNumberOfCells())
            points = np.arange(piece.GetNumberOfPoints())
        np.add.at(seen, cells, 1)
        # The solve's arrays in serial order (a script may pick them by index): those the
        # serial output has, among the piece's own.
        for what, mine_arrays, serial_arrays in (
                ("cell", piece.GetCellData(), ref.GetCellData()),
                ("point", piece.GetPointData(), ref.GetPointData()),
                ("field", piece.GetFieldData(), ref.GetFieldData())):
            names = lambda data: [data.GetArrayName(i) for i in range(data.GetNumberOfArrays())]
            theirs = names(serial_arrays)
            ours = [n for n in names(mine_arrays) if n in theirs]
            if ours != [n for n in theirs if n in ours]:
                fail("%s: %s arrays in another order than serial: %s" % (tag, what, ours))
        for p in points:
            points_seen.setdefault(p, set()).add(r)
        for name in CELL_ARRAYS:
            got, want = array(piece.GetCellData(), name), array(ref.GetCellData(), name)
            if got is None or not close(got, want[cells]):
                fail("%s: cell %s differs from serial" % (tag, name))
        got, want = array(piece.GetPointData(), "Radiosity"), array(ref.GetPointData(), "Radiosity")
        if mode == "redistribute-plain":
            # Positions in other ranks' pieces: the documented difference, left out.
            xyz = vtk_to_numpy(piece.GetPoints().GetData())
            others = set()
            for o in range(ranks):
                if o != r:
                    other = read(folder, "input", o)
                    if other.GetNumberOfPoints():
                        others |= set(map(tuple, vtk_to_numpy(other.GetPoints().GetData()).tolist()))
            keep = np.array([tuple(x) not in others for x in xyz.tolist()]) & (points >= 0)
            boundary_positions[0] += int((~keep).sum())
            got, points = (None if got is None else got[keep]), points[keep]
        if got is None or not close(got, want[points]):
            fail("%s: point Radiosity differs from serial" % tag)
        fields = field_values(piece)
        for name, want in ref_fields.items():
            if name not in fields or not close(fields[name], want):
                fail("%s: field %s = %s, serial %s" % (tag, name, fields.get(name), want))
    if not np.all(seen == 1):
        fail("%s/%d ranks: serial cells seen %s times" % (mode, ranks, sorted(set(seen.tolist()))))
    shared = sum(1 for owners in points_seen.values() if len(owners) > 1)
    if mode == "redistribute-plain":
        shared = boundary_positions[0]
    print("%s/%d ranks: %d ranks with cells, %d points on piece boundaries" % (
        mode, ranks, nonempty, shared), flush=True)
    # The runs must test what they say they test.
    if mode.startswith("redistribute") and (nonempty != ranks or shared == 0):
        fail("%s/%d ranks: the cells were not spread over every rank" % (mode, ranks))
    if mode == "whole-on-0" and nonempty != 1:
        fail("whole-on-0: %d ranks had cells" % nonempty)


def check_rank_zero_output(serial, folder, mode, ranks, name, compare_geometry):
    ref = read(serial, name, 0)
    for r in range(ranks):
        got = read(folder, name, r)
        tag = "%s/%d ranks, rank %d, %s" % (mode, ranks, r, name)
        if r > 0:
            if got.GetNumberOfCells() != 0:
                fail("%s: %d cells, expected none (rank 0 outputs it)" % (tag, got.GetNumberOfCells()))
            continue
        if not compare_geometry:
            # The pieces were gathered in rank order, so the filter's cell ids name other
            # cells than in serial (say, another receiver for the shaft): its output can
            # only be required to exist, on rank 0.
            if got.GetNumberOfCells() == 0:
                fail("%s: rank 0 output nothing" % tag)
        elif got.GetNumberOfCells() != ref.GetNumberOfCells():
            fail("%s: %d cells, serial %d" % (tag, got.GetNumberOfCells(), ref.GetNumberOfCells()))
        else:
            if not close(vtk_to_numpy(got.GetPoints().GetData()).astype(float),
                         vtk_to_numpy(ref.GetPoints().GetData()).astype(float)):
                fail("%s: points differ from serial" % tag)
            for field, want in field_values(ref).items():
                have = field_values(got).get(field)
                if have is None or not close(have, want):
                    fail("%s: field %s = %s, serial %s" % (tag, field, have, want))


# The comparison itself must see a difference in the last bit.
a = np.array([[1.0, 2.0]])
if close(np.nextafter(a, 3.0), a) or not close(a, a.copy()):
    fail("the comparison does not discriminate")

boundary_positions = [0]
serial, _ = run("serial", 1)
for mode, ranks in (("whole-on-0", 2), ("redistribute", 2), ("redistribute", 3),
                    ("redistribute-plain", 2)):
    folder, log = run(mode, ranks)
    if failures:
        break
    check_radiosity(serial, folder, mode, ranks)
    check_rank_zero_output(serial, folder, mode, ranks, "shaft", mode == "whole-on-0")
    check_rank_zero_output(serial, folder, mode, ranks, "occupancy", True)
    warned = "no global point ids" in log
    if warned != (mode == "redistribute-plain"):
        fail("%s/%d ranks: the warning about global point ids %s" % (
            mode, ranks, "missing" if not warned else "given where ids exist"))

# The hierarchical solver: the ranks share its pair integrals and link estimates.
serial_hierarchical, _ = run("serial", 1, solver="Hierarchical")
for ranks in (2, 3):
    if failures:
        break
    folder, _ = run("redistribute", ranks, solver="Hierarchical")
    check_radiosity(serial_hierarchical, folder, "redistribute", ranks)
if not failures and field_values(read(serial_hierarchical, "radiosity", 0)).get("SolverUsed")[0] != 3:
    fail("the hierarchical runs did not use the hierarchical solver")

# Bad input, judged on the whole scene.
for mode, expected in (("no-emitter", {"No emitter": 1}), ("empty", {"Empty input": 1}),
                       ("two-components", {"has 2 components": 1, "Rank 1 refused": 1})):
    folder, _ = run(mode, 2, expect_errors=expected)
    for r in range(2):
        if read(folder, "radiosity", r).GetNumberOfCells() != 0:
            fail("%s: rank %d output is not empty" % (mode, r))
    if mode == "no-emitter" and read(folder, "input", 1).GetNumberOfCells() == 0:
        fail("no-emitter: rank 1 had no cells, so the error was not judged over pieces")

if failures:
    sys.exit("%d failures" % len(failures))
print("OK")
